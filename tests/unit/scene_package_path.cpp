// package:// names in scene files (object meshes and octrees, the URDF field) and the recursive package search:
// packages found by their package.xml below a search-path entry, the search order of the file's and the tool's
// lists, the bounds of the walk, and errors that name the object, the field, the URI and the directories.
#include <gtest/gtest.h>

#include "cube_stl.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/robot/PackagePath.h"
#include "gitstar/planner/scene/SceneLoader.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    namespace fs = std::filesystem;
    using namespace gitstar;

    void writeFile(const fs::path &path, const std::string &text)
    {
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << text;
    }

    std::string manifest(const std::string &name)
    {
        return "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>" + name +
               "</name>\n  <version>0.1.0</version>\n</package>\n";
    }

    using gitstar_test::cubeStl;

    /** A fresh tree under the test temp dir:
        ws/src/vendor_repo/description/            package shelf_description, two levels below ws/src
            package.xml, meshes/cube.stl (side 1), maps/pile.bt
        overlay/shelf_description/meshes/cube.stl   (side 2; an entry holding the package by name)
        task/                                       where the scene files go */
    struct Workspace
    {
        fs::path root = fs::path(testing::TempDir()) / ("gitstar_scene_packages_" + std::to_string(::getpid()) + "_" +
                                                        testing::UnitTest::GetInstance()->current_test_info()->name());

        Workspace()
        {
            fs::remove_all(root);
            writeFile(root / "ws/src/vendor_repo/description/package.xml", manifest("shelf_description"));
            writeFile(root / "ws/src/vendor_repo/description/meshes/cube.stl", cubeStl(1.0));
            fs::create_directories(root / "ws/src/vendor_repo/description/maps");
            fs::copy_file(std::string(GITSTAR_TEST_DATA_DIR) + "/scene/pile.bt",
                          root / "ws/src/vendor_repo/description/maps/pile.bt");
            writeFile(root / "overlay/shelf_description/meshes/cube.stl", cubeStl(2.0));
            fs::create_directories(root / "task");
        }
        ~Workspace() { fs::remove_all(root); }

        std::string dir(const std::string &relative) const { return (root / relative).string(); }

        /** Writes task/<name> and returns its path. */
        std::string scene(const std::string &name, const std::string &yaml) const
        {
            writeFile(root / "task" / name, yaml);
            return (root / "task" / name).string();
        }
    };

    /** A point-robot scene (the robot needs no files) with one object whose shape is given. */
    std::string objectScene(const std::string &shape, const std::string &topLevel = "")
    {
        return topLevel + "robot: {type: point, lower: [0, 0], upper: [1, 1]}\nstart: [0.1, 0.1]\ngoal: [0.9, 0.9]\n" +
               "objects:\n  - name: crate\n    shapes:\n      - " + shape + "\n";
    }

    std::string loadError(const std::string &path, const std::vector<std::string> &toolPath = {})
    {
        try
        {
            scene::loadSceneFile(path, toolPath);
        }
        catch (const scene::SceneLoadError &error)
        {
            return error.what();
        }
        return "(no error)";
    }

    double extent(const scene::Mesh &mesh)
    {
        double largest = 0.0;
        for (const auto &v : mesh.vertices)
        {
            largest = std::max(largest, v.cwiseAbs().maxCoeff());
        }
        return 2.0 * largest;
    }

    const scene::Mesh &firstMesh(const scene::SceneFile &file)
    {
        return std::get<scene::Mesh>(file.scene->objects().at(0).shapes.at(0).geometry);
    }

    TEST(ScenePackagePath, ObjectMeshFromANestedPackage)
    {
        Workspace ws;
        const std::string path =
            ws.scene("scene.yaml", objectScene("{type: mesh, file: package://shelf_description/meshes/cube.stl}",
                                               "package_path: [../ws/src]\n"));
        const scene::SceneFile file = scene::loadSceneFile(path);
        EXPECT_EQ(firstMesh(file).triangles.size(), 12u);
        EXPECT_NEAR(extent(firstMesh(file)), 1.0, 1e-6);

        // The snapshot holds the geometry, not the name: the same file named by its path hashes the same.
        const std::string byPath = ws.scene(
            "by_path.yaml", objectScene("{type: mesh, file: ../ws/src/vendor_repo/description/meshes/cube.stl}"));
        EXPECT_EQ(scene::loadSceneFile(byPath).scene->hash(), file.scene->hash());
        const std::string byFileUri =
            ws.scene("by_uri.yaml", objectScene("{type: mesh, file: 'file://" +
                                                ws.dir("ws/src/vendor_repo/description/meshes/cube.stl") + "'}"));
        EXPECT_EQ(scene::loadSceneFile(byFileUri).scene->hash(), file.scene->hash());
    }

    TEST(ScenePackagePath, ObjectOctreeFromAPackage)
    {
        Workspace ws;
        const std::string path =
            ws.scene("scene.yaml", objectScene("{type: octree, file: package://shelf_description/maps/pile.bt}"));
        const scene::SceneFile file = scene::loadSceneFile(path, {ws.dir("ws/src")});
        const auto &octree = std::get<scene::Octree>(file.scene->objects().at(0).shapes.at(0).geometry);
        EXPECT_FALSE(octree.occupiedCentres.empty());
        const std::string byPath = ws.scene(
            "by_path.yaml", objectScene("{type: octree, file: ../ws/src/vendor_repo/description/maps/pile.bt}"));
        EXPECT_EQ(scene::loadSceneFile(byPath).scene->hash(), file.scene->hash());
    }

    TEST(ScenePackagePath, UrdfMeshFromANestedPackage)
    {
        Workspace ws;
        const std::string urdf = R"(<robot name="slider">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="cube"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="cube"><collision><geometry>
    <mesh filename="package://shelf_description/meshes/cube.stl"/></geometry></collision></link>
</robot>
)";
        robot::ChainOptions options;
        options.packagePath = {ws.dir("ws/src")};
        const auto chain = robot::KinematicChain::fromUrdf(urdf, options);
        ASSERT_EQ(chain->shapes().size(), 1u);
        EXPECT_NEAR(extent(std::get<scene::Mesh>(chain->shapes()[0].geometry)), 1.0, 1e-6);

        // The URDF itself may be a package:// name in the scene file; its meshes use the robot's package_path.
        writeFile(ws.root / "ws/src/vendor_repo/description/urdf/slider.urdf", urdf);
        const std::string path =
            ws.scene("scene.yaml",
                     "robot: {type: chain, urdf: 'package://shelf_description/urdf/slider.urdf', self_collision: false,"
                     " package_path: [../ws/src]}\nstart: [0]\ngoal: [0.5]\n");
        const auto problem = scene::makeSceneProblem(path);
        EXPECT_EQ(problem->dimension(), 1u);
    }

    TEST(ScenePackagePath, TopLevelThenRobotThenToolPath)
    {
        Workspace ws;
        const std::string shape = "{type: mesh, file: package://shelf_description/meshes/cube.stl}";
        const std::string robot = "robot: {type: chain, urdf: builtin:panda7, package_path: [../overlay]}\n";
        auto withRobot = [&](const std::string &topLevel)
        {
            return topLevel + robot + "start: [0, 0, 0, 0, 0, 0, 0]\ngoal: [0, 0, 0, 0, 0, 0, 0]\n" +
                   "objects:\n  - name: crate\n    shapes:\n      - " + shape + "\n";
        };
        // The tool's path comes last.
        EXPECT_NEAR(
            extent(firstMesh(scene::loadSceneFile(ws.scene("tool.yaml", objectScene(shape)), {ws.dir("overlay")}))),
            2.0, 1e-6);
        EXPECT_NEAR(extent(firstMesh(scene::loadSceneFile(
                        ws.scene("top.yaml", objectScene(shape, "package_path: [../ws/src]\n")), {ws.dir("overlay")}))),
                    1.0, 1e-6);
        // The robot's list applies to the objects too, after the top-level list.
        EXPECT_NEAR(extent(firstMesh(scene::loadSceneFile(ws.scene("robot.yaml", withRobot("")), {ws.dir("ws/src")}))),
                    2.0, 1e-6);
        EXPECT_NEAR(
            extent(firstMesh(scene::loadSceneFile(ws.scene("both.yaml", withRobot("package_path: [../ws/src]\n"))))),
            1.0, 1e-6);
        // The tool path reaches the loader through makeSceneProblem, as gitstar-bench calls it.
        const std::string tool = ws.scene("tool_problem.yaml", objectScene(shape));
        EXPECT_THROW(scene::makeSceneProblem(tool), scene::SceneLoadError);
        EXPECT_EQ(scene::makeSceneProblem(tool, {ws.dir("ws/src")})->dimension(), 2u);
    }

    TEST(ScenePackagePath, MissingPackageNamesObjectFieldUriAndDirectories)
    {
        Workspace ws;
        const std::string path = ws.scene(
            "scene.yaml",
            objectScene("{type: mesh, file: package://missing_pkg/meshes/cube.stl}", "package_path: [../ws/src]\n"));
        EXPECT_EQ(loadError(path, {ws.dir("overlay"), ws.dir("no_such_dir")}),
                  "object 'crate': field 'shapes[0].file': mesh 'package://missing_pkg/meshes/cube.stl': package "
                  "'missing_pkg' not found (searched '" +
                      ws.dir("task/../ws/src") + "', '" + ws.dir("overlay") + "', '" + ws.dir("no_such_dir") +
                      "'; set package_path in the scene file, GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH)");
        EXPECT_EQ(
            loadError(ws.scene("empty.yaml", objectScene("{type: octree, file: package://missing_pkg/maps/pile.bt}"))),
            "object 'crate': field 'shapes[0].file': octree 'package://missing_pkg/maps/pile.bt': package "
            "'missing_pkg' not found (the package search path is empty; set package_path in the scene file, "
            "GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH)");
        // Found package, missing file: the loader names the resolved path.
        EXPECT_EQ(loadError(ws.scene("no_file.yaml",
                                     objectScene("{type: mesh, file: package://shelf_description/meshes/none.stl}")),
                            {ws.dir("ws/src")}),
                  "object 'crate': field 'shapes[0].file': mesh file '" +
                      ws.dir("ws/src/vendor_repo/description/meshes/none.stl") + "' not found");
        EXPECT_EQ(
            loadError(ws.scene("bad_dir.yaml", objectScene("{type: sphere, radius: 1}", "package_path: [nowhere]\n"))),
            "field 'package_path[0]': directory '" + ws.dir("task/nowhere") + "' not found");
        EXPECT_EQ(loadError(ws.scene("not_list.yaml", objectScene("{type: sphere, radius: 1}", "package_path: ..\n"))),
                  "field 'package_path': expected a list of directories, got '..'");
    }

    TEST(ScenePackagePath, DotDotMayNotLeaveThePackage)
    {
        Workspace ws;
        writeFile(ws.root / "ws/src/vendor_repo/secret.stl", cubeStl(1.0));
        const std::string escaping =
            ws.scene("scene.yaml", objectScene("{type: mesh, file: package://shelf_description/../secret.stl}"));
        EXPECT_EQ(loadError(escaping, {ws.dir("ws/src")}),
                  "object 'crate': field 'shapes[0].file': mesh 'package://shelf_description/../secret.stl': the "
                  "path must stay inside package 'shelf_description'");
        const std::string inside = ws.scene(
            "inside.yaml", objectScene("{type: mesh, file: package://shelf_description/maps/../meshes/cube.stl}"));
        EXPECT_NO_THROW(scene::loadSceneFile(inside, {ws.dir("ws/src")}));
        EXPECT_EQ(loadError(ws.scene("urdf.yaml",
                                     "robot: {type: chain, urdf: 'package://shelf_description/../x'}\n"
                                     "start: [0]\ngoal: [0]\n"),
                            {ws.dir("ws/src")}),
                  "field 'robot.urdf': URDF 'package://shelf_description/../x': the path must stay inside package "
                  "'shelf_description'");
    }

    /** package.xml for package name at root/<depth nested directories>/, returning the package directory. */
    fs::path nestedPackage(const fs::path &root, std::size_t depth, const std::string &name)
    {
        fs::path directory = root;
        for (std::size_t i = 1; i <= depth; ++i)
        {
            directory /= "level" + std::to_string(i);
        }
        writeFile(directory / "package.xml", manifest(name));
        return directory;
    }

    std::string resolveError(robot::PackageResolver &resolver, const std::string &uri)
    {
        try
        {
            resolver.resolve(uri);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "(no error)";
    }

    TEST(ScenePackagePath, RecursiveSearchStopsAtTheDepthBound)
    {
        Workspace ws;
        const fs::path eight = nestedPackage(ws.root / "deep", 8, "at_eight");
        nestedPackage(ws.root / "deeper", 9, "at_nine");
        robot::PackageResolver resolver({ws.dir("deep"), ws.dir("deeper")});
        EXPECT_EQ(resolver.resolve("package://at_eight/m.stl"), (eight / "m.stl").string());
        EXPECT_EQ(resolveError(resolver, "package://at_nine/m.stl"),
                  "'package://at_nine/m.stl': package 'at_nine' not found (searched '" + ws.dir("deep") + "', '" +
                      ws.dir("deeper") + "'; below '" + ws.dir("deeper") +
                      "' directories deeper than 8 levels were not searched; set package_path in the scene file's "
                      "robot, GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH)");
        robot::PackageResolver deeperAllowed({ws.dir("deeper")}, "set it", robot::PackageSearchLimits{9, 10000});
        EXPECT_NO_THROW(deeperAllowed.resolve("package://at_nine/m.stl"));
    }

    TEST(ScenePackagePath, RecursiveSearchStopsAtTheDirectoryBound)
    {
        Workspace ws;
        for (int i = 0; i < 5; ++i)
        {
            fs::create_directories(ws.root / "wide" / ("a" + std::to_string(i)));
        }
        writeFile(ws.root / "wide/z_last/package.xml", manifest("last_pkg"));
        robot::PackageResolver few({ws.dir("wide")}, "set it", robot::PackageSearchLimits{8, 3});
        EXPECT_EQ(resolveError(few, "package://last_pkg/m.stl"),
                  "'package://last_pkg/m.stl': package 'last_pkg' not found (searched '" + ws.dir("wide") +
                      "'; below '" + ws.dir("wide") + "' the search stopped after 3 directories; set it)");
        robot::PackageResolver enough({ws.dir("wide")}, "set it", robot::PackageSearchLimits{8, 6});
        EXPECT_EQ(enough.resolve("package://last_pkg/m.stl"), (ws.root / "wide/z_last/m.stl").string());
    }

    TEST(ScenePackagePath, WhatTheWalkSkips)
    {
        Workspace ws;
        // A package's subtree is not searched, nor are hidden or ignored directories.
        writeFile(ws.root / "skip/outer/package.xml", manifest("outer"));
        writeFile(ws.root / "skip/outer/vendored/package.xml", manifest("inner"));
        writeFile(ws.root / "skip/.hidden/package.xml", manifest("hidden"));
        writeFile(ws.root / "skip/build/CATKIN_IGNORE", "");
        writeFile(ws.root / "skip/build/copy/package.xml", manifest("built"));
        writeFile(ws.root / "skip/log/COLCON_IGNORE", "");
        writeFile(ws.root / "skip/log/x/package.xml", manifest("logged"));
        robot::PackageResolver resolver({ws.dir("skip")});
        EXPECT_EQ(resolver.resolve("package://outer/m.stl"), (ws.root / "skip/outer/m.stl").string());
        for (const std::string name : {"inner", "hidden", "built", "logged"})
        {
            EXPECT_NE(resolveError(resolver, "package://" + name + "/m.stl").find("not found"), std::string::npos)
                << name;
        }
        // An entry that is a package is not searched below either.
        robot::PackageResolver atPackage({ws.dir("skip/outer")});
        EXPECT_NE(resolveError(atPackage, "package://inner/m.stl").find("not found"), std::string::npos);
    }

    TEST(ScenePackagePath, DirectRulesComeFirstAndTheShallowestPackageWins)
    {
        Workspace ws;
        // ws/src/shelf_description/ (by name) beats the manifest two levels down.
        fs::create_directories(ws.root / "ws/src/shelf_description");
        robot::PackageResolver resolver({ws.dir("ws/src")});
        EXPECT_EQ(resolver.resolve("package://shelf_description/meshes/cube.stl"),
                  (ws.root / "ws/src/shelf_description/meshes/cube.stl").string());
        // Two manifests of one name: the shallower one, then the first in name order.
        writeFile(ws.root / "twins/b/deep/package.xml", manifest("twin"));
        writeFile(ws.root / "twins/c/package.xml", manifest("twin"));
        writeFile(ws.root / "twins/d/package.xml", manifest("twin"));
        robot::PackageResolver twins({ws.dir("twins")});
        EXPECT_EQ(twins.resolve("package://twin/m.stl"), (ws.root / "twins/c/m.stl").string());
        // The first entry holding the package decides, even when it only holds it below.
        // (Below ws/ the empty ws/src/shelf_description/ has no manifest, so the walk finds the real package.)
        robot::PackageResolver overlayLast({ws.dir("ws"), ws.dir("overlay")});
        EXPECT_EQ(overlayLast.resolve("package://shelf_description/meshes/cube.stl"),
                  (ws.root / "ws/src/vendor_repo/description/meshes/cube.stl").string());
    }

    TEST(ScenePackagePath, SymbolicLinksAreFollowedWithoutLooping)
    {
        Workspace ws;
        fs::create_directories(ws.root / "links");
        fs::create_directory_symlink(ws.root / "links", ws.root / "links/loop");
        fs::create_directory_symlink(ws.root / "ws/src/vendor_repo", ws.root / "links/vendor");
        robot::PackageResolver resolver({ws.dir("links")});
        EXPECT_EQ(resolver.resolve("package://shelf_description/meshes/cube.stl"),
                  (ws.root / "links/vendor/description/meshes/cube.stl").string());
        EXPECT_NE(resolveError(resolver, "package://nowhere/m.stl").find("not found"), std::string::npos);
    }

    TEST(ScenePackagePath, EachResolverWalksOnceAndOnlyForItself)
    {
        Workspace ws;
        robot::PackageResolver first({ws.dir("ws")});
        EXPECT_NE(resolveError(first, "package://late_pkg/m.stl").find("not found"), std::string::npos);
        writeFile(ws.root / "ws/src/late/package.xml", manifest("late_pkg"));
        // The first resolver remembers its walk; a new one (a new load) sees the new package.
        EXPECT_NE(resolveError(first, "package://late_pkg/m.stl").find("not found"), std::string::npos);
        robot::PackageResolver second({ws.dir("ws")});
        EXPECT_EQ(second.resolve("package://late_pkg/m.stl"), (ws.root / "ws/src/late/m.stl").string());
    }
}  // namespace
