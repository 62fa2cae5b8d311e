// The YAML loader: valid files load (meshes, octrees, URDF paths relative to the file), and every kind of bad
// field is an error that names the object and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gitstar/planner/scene/SceneLoader.h"

namespace
{
    using namespace gitstar::scene;
    using ::testing::HasSubstr;

    const std::string dataDir = std::string(GITSTAR_TEST_DATA_DIR) + "/scene";

    /** A valid scene with one object whose first shape is given. */
    std::string withShape(const std::string &shape, const std::string &pose = "")
    {
        return "start: [0, 0, 0, 0, 0, 0, 0]\n"
               "goal: [0, 0, 0, 0, 0, 0, 0]\n"
               "objects:\n"
               "  - name: thing\n" +
               (pose.empty() ? "" : "    pose: " + pose + "\n") +
               "    shapes:\n"
               "      - " +
               shape + "\n";
    }

    std::string errorOf(const std::string &yaml)
    {
        try
        {
            parseSceneYaml(yaml, dataDir);
        }
        catch (const SceneLoadError &error)
        {
            return error.what();
        }
        return "(no error)";
    }

    TEST(SceneLoader, LoadsEveryPrimitive)
    {
        const std::string yaml = R"(
name: primitives
budget: 2.5
resolution: 0.001
robot: {type: chain, urdf: builtin:panda7, padding: 0.01, self_collision: false,
        allowed_collisions: [[panda_link0, panda_link2]]}
start: [0, 0, 0, -1, 0, 1, 0]
goal: [1, 0, 0, -1, 0, 1, 0]
objects:
  - name: b
    pose: {position: [1, 2, 3], rpy: [0, 0, 1.5707963267948966]}
    shapes:
      - {type: box, size: [1, 2, 3]}
      - {type: sphere, radius: 0.5, pose: {position: [0, 0, 1]}}
      - {type: cylinder, radius: 0.1, length: 1}
      - {type: capsule, radius: 0.1, length: 1}
      - {type: cone, radius: 0.1, length: 1}
      - {type: plane, normal: [0, 0, 1], offset: 0.5}
      - {type: halfspace, normal: [1, 0, 0]}
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}
      - {type: octree, resolution: 0.1, points: [[0, 0, 0], [0.01, 0.01, 0.01], [1, 1, 1]]}
)";
        const SceneFile file = parseSceneYaml(yaml, dataDir);
        EXPECT_EQ(file.name, "primitives");
        EXPECT_DOUBLE_EQ(file.budget, 2.5);
        EXPECT_DOUBLE_EQ(file.resolution, 0.001);
        EXPECT_DOUBLE_EQ(file.robot.padding, 0.01);
        EXPECT_FALSE(file.robot.selfCollision);
        ASSERT_EQ(file.robot.allowedCollisions.size(), 1u);
        EXPECT_EQ(file.goal[0], 1.0);
        ASSERT_EQ(file.scene->objects().size(), 1u);
        const auto &object = file.scene->objects()[0];
        ASSERT_EQ(object.shapes.size(), 9u);
        EXPECT_NEAR(object.pose.orientation.angularDistance(
                        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
                    0.0, 1e-12);
        EXPECT_EQ(shapeTypeName(object.shapes[8].geometry), "octree");
        // Two of the three points share a 0.1 m voxel.
        EXPECT_EQ(std::get<Octree>(object.shapes[8].geometry).occupiedCentres.size(), 2u);
        EXPECT_DOUBLE_EQ(object.shapes[1].pose.position.z(), 1.0);
    }

    TEST(SceneLoader, LoadsMeshFilesOctreeFilesAndRelativeUrdf)
    {
        const SceneFile file = loadSceneFile(dataDir + "/meshes_and_octree.yaml");
        EXPECT_EQ(file.robot.urdfSource, "tree_robot.urdf");
        EXPECT_THAT(file.robot.urdfXml, HasSubstr("tree_robot"));
        const auto &objects = file.scene->objects();  // sorted: cube, pile, tetra
        ASSERT_EQ(objects.size(), 3u);
        const auto &cube = std::get<Mesh>(objects[0].shapes[0].geometry);
        EXPECT_EQ(cube.triangles.size(), 12u);
        double maxCoordinate = 0.0;
        for (const auto &v : cube.vertices)
        {
            maxCoordinate = std::max(maxCoordinate, v.cwiseAbs().maxCoeff());
        }
        EXPECT_NEAR(maxCoordinate, 0.2, 1e-6);  // 0.1 scaled by 2 (assimp reads floats)
        EXPECT_EQ(std::get<Octree>(objects[1].shapes[0].geometry).occupiedCentres.size(), 40u);
        EXPECT_DOUBLE_EQ(std::get<Octree>(objects[1].shapes[0].geometry).resolution, 0.05);
        EXPECT_EQ(std::get<Mesh>(objects[2].shapes[0].geometry).triangles.size(), 4u);
    }

    TEST(SceneLoader, ErrorsNameTheObjectAndField)
    {
        struct Case
        {
            std::string yaml, expected;
        };
        const std::vector<Case> cases = {
            {withShape("{type: box, size: [1, -2, 3]}"), "object 'thing': field 'shapes[0].size[1]': must be positive"},
            {withShape("{type: box, size: [1, .nan, 3]}"),
             "object 'thing': field 'shapes[0].size[1]': must be a finite"},
            {withShape("{type: sphere, radius: big}"), "object 'thing': field 'shapes[0].radius': expected a number"},
            {withShape("{type: sphere, radius: [1]}"), "object 'thing': field 'shapes[0].radius': expected a number"},
            {withShape("{type: sphere, radius: 0}"), "field 'shapes[0].radius': must be positive"},
            {withShape("{type: torus, radius: 1}"), "object 'thing': field 'shapes[0].type': unknown shape 'torus'"},
            {withShape("{type: sphere, radius: 1}", "{orientation: {w: 1, x: 1, y: 0, z: 0}}"),
             "object 'thing': field 'pose.orientation': must be a unit quaternion"},
            {withShape("{type: sphere, radius: 1}", "{position: [0, 0]}"),
             "object 'thing': field 'pose.position': expected 3 numbers, got 2"},
            {withShape("{type: mesh, file: no_such_mesh.stl}"),
             "object 'thing': field 'shapes[0].file': mesh file '" + dataDir + "/no_such_mesh.stl' not found"},
            {withShape("{type: octree, file: no_such.bt}"), "object 'thing': field 'shapes[0].file': octree file"},
            {withShape("{type: mesh, vertices: [[0, 0, 0]], triangles: [[0, 1, 2]]}"),
             "object 'thing': field 'shapes[0].triangles[0][1]': must be a vertex index"},
            {withShape("{type: sphere, radius: 1, colour: red}"),
             "object 'thing': field 'shapes[0].colour': unknown field"},
            {withShape("{type: plane, normal: [0, 0, 2]}"), "field 'shapes[0].normal': must be a unit vector"},
            {withShape("{radius: 1}"), "field 'shapes[0].type': missing"},
            {"start: [0]\ngoal: [0]\nobjects: [{name: a, shapes: []}]\n",
             "object 'a': field 'shapes': expected a non-empty"},
            {"start: [0]\ngoal: [0]\nobjects: [{shapes: []}]\n", "field 'objects[0].name': missing"},
            {"start: [0]\ngoal: [0, 1]\n", "field 'goal': must have as many values as start"},
            {"goal: [0]\n", "field 'start': missing"},
            {"start: [0]\ngoal: [0]\nbudget: -1\n", "field 'budget': must be positive"},
            {"start: [0]\ngoal: [0]\nrobot: {type: chain, padding: -0.1}\n",
             "field 'robot.padding': must not be negative"},
            {"start: [0]\ngoal: [0]\nrobot: {type: hovercraft}\n", "field 'robot.type': unknown robot type"},
            {"start: [0]\ngoal: [0]\nrobot: {urdf: missing.urdf}\n", "field 'robot.urdf': file"},
            {"start: [0]\ngoal: [0]\nobjects:\n  - {name: a, shapes: [{type: sphere, radius: 1}]}\n"
             "  - {name: a, shapes: [{type: sphere, radius: 1}]}\n",
             "object 'a' is defined twice"},
            {"start: [0\n", "not valid YAML"},
            {"- just\n- a list\n", "field '(top level)': expected a map"},
            {std::string(100, '[') + std::string(100, ']'), "nested deeper"},
        };
        for (const auto &c : cases)
        {
            EXPECT_THAT(errorOf(c.yaml), HasSubstr(c.expected)) << c.yaml;
        }
    }

    TEST(SceneLoader, MissingFileIsAnError)
    {
        EXPECT_THROW(loadSceneFile(dataDir + "/does_not_exist.yaml"), SceneLoadError);
    }

    TEST(SceneLoader, GarbageNeverEscapesAsAnotherException)
    {
        // A few hand-picked hostile inputs; the fuzz target in tests/fuzz explores many more.
        const std::vector<std::string> inputs = {"",
                                                 "~",
                                                 "*a",
                                                 "&a [*a]",
                                                 "{",
                                                 "]",
                                                 "start: !!binary AAA=",
                                                 "objects: 5\nstart: [1]\ngoal: [1]",
                                                 "objects: [[[]]]\nstart: [1]\ngoal: [1]",
                                                 "start: [1e999]\ngoal: [1]",
                                                 "start: [0x10]\ngoal: [1]\nrobot: 3",
                                                 std::string("start: [1]\0goal", 15)};
        for (const auto &input : inputs)
        {
            try
            {
                parseSceneYaml(input, dataDir);
            }
            catch (const SceneLoadError &)
            {
            }
        }
        SUCCEED();
    }
}  // namespace
