// package:// mesh names in URDFs: both search-path layouts (an entry holding <package>/, an entry that is the
// package), the first entry winning, ".." kept inside the package, the error naming link, mesh and directories,
// and the path coming from a scene file's package_path or from GITSTAR_PACKAGE_PATH / ROS_PACKAGE_PATH.
#include <gtest/gtest.h>

#include "cube_stl.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gitstar/planner/problems/Problem.h"
#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/robot/PackagePath.h"
#include "gitstar/planner/scene/SceneLoader.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    namespace fs = std::filesystem;
    using namespace gitstar;
    using robot::KinematicChain;

    void writeFile(const fs::path &path, const std::string &text)
    {
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << text;
    }

    using gitstar_test::cubeStl;

    std::string urdfWithMesh(const std::string &meshName)
    {
        return R"(<robot name="slider">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="cube"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="cube"><collision><geometry><mesh filename=")" +
               meshName + R"("/></geometry></collision></link>
</robot>
)";
    }

    /** A fresh directory tree under the test temp dir:
        workspace/src/cube_pkg/meshes/cube.stl               (an entry that holds the package)
        overlay/cube_pkg/meshes/cube.stl (side 2)            (a second entry holding the same package)
        checkout/package.xml naming gripper_description,
        checkout/meshes/cube.stl                             (an entry that is the package, other basename)
        plain/tool_pkg/meshes/cube.stl, no package.xml       (an entry that is the package by its basename) */
    struct PackageTree
    {
        fs::path root = fs::path(testing::TempDir()) / ("gitstar_package_path_" + std::to_string(::getpid()) + "_" +
                                                        testing::UnitTest::GetInstance()->current_test_info()->name());

        PackageTree()
        {
            fs::remove_all(root);
            writeFile(root / "workspace/src/cube_pkg/package.xml", "<package><name>cube_pkg</name></package>");
            writeFile(root / "workspace/src/cube_pkg/meshes/cube.stl", cubeStl(1.0));
            writeFile(root / "overlay/cube_pkg/meshes/cube.stl", cubeStl(2.0));
            writeFile(root / "checkout/package.xml",
                      "<?xml version=\"1.0\"?>\n<!-- <name>template_name</name> -->\n<package format=\"3\">\n"
                      "  <name> gripper_description </name>\n  <version>1.0.0</version>\n</package>\n");
            writeFile(root / "checkout/meshes/cube.stl", cubeStl(1.0));
            writeFile(root / "plain/tool_pkg/meshes/cube.stl", cubeStl(1.0));
            writeFile(root / "secret.stl", cubeStl(1.0));
        }
        ~PackageTree() { fs::remove_all(root); }

        std::string dir(const std::string &relative) const { return (root / relative).string(); }
    };

    double meshExtent(const KinematicChain &chain)
    {
        const auto &mesh = std::get<scene::Mesh>(chain.shapes().at(0).geometry);
        double extent = 0.0;
        for (const auto &v : mesh.vertices)
        {
            extent = std::max(extent, v.cwiseAbs().maxCoeff());
        }
        return 2.0 * extent;
    }

    TEST(PackagePath, EntryHoldingThePackageDirectory)
    {
        PackageTree tree;
        robot::ChainOptions options;
        options.packagePath = {tree.dir("workspace/src")};
        const auto chain = KinematicChain::fromUrdf(urdfWithMesh("package://cube_pkg/meshes/cube.stl"), options);
        ASSERT_EQ(chain->shapes().size(), 1u);
        const auto &mesh = std::get<scene::Mesh>(chain->shapes()[0].geometry);
        EXPECT_EQ(mesh.triangles.size(), 12u);
        EXPECT_NEAR(meshExtent(*chain), 1.0, 1e-6);
    }

    TEST(PackagePath, EntryThatIsThePackageByManifestOrBasename)
    {
        PackageTree tree;
        EXPECT_EQ(robot::resolvePackageUri("package://gripper_description/meshes/cube.stl", {tree.dir("checkout")}),
                  (tree.root / "checkout/meshes/cube.stl").string());
        EXPECT_EQ(robot::resolvePackageUri("package://tool_pkg/meshes/cube.stl", {tree.dir("plain/tool_pkg/")}),
                  (tree.root / "plain/tool_pkg/meshes/cube.stl").string());
        // A manifest naming another package overrules the basename; a commented-out name does not count.
        writeFile(tree.root / "plain/tool_pkg/package.xml", "<package><name>not_the_tool</name></package>");
        EXPECT_THROW(robot::resolvePackageUri("package://tool_pkg/meshes/cube.stl", {tree.dir("plain/tool_pkg")}),
                     std::invalid_argument);
        EXPECT_THROW(robot::resolvePackageUri("package://template_name/meshes/cube.stl", {tree.dir("checkout")}),
                     std::invalid_argument);

        robot::ChainOptions options;
        options.packagePath = {tree.dir("workspace/src"), tree.dir("checkout")};
        const auto chain =
            KinematicChain::fromUrdf(urdfWithMesh("package://gripper_description/meshes/cube.stl"), options);
        EXPECT_NEAR(meshExtent(*chain), 1.0, 1e-6);
    }

    TEST(PackagePath, FirstEntryHoldingThePackageWins)
    {
        PackageTree tree;
        robot::ChainOptions options;
        options.packagePath = {tree.dir("no_such_dir"), tree.dir("overlay"), tree.dir("workspace/src")};
        EXPECT_NEAR(meshExtent(*KinematicChain::fromUrdf(urdfWithMesh("package://cube_pkg/meshes/cube.stl"), options)),
                    2.0, 1e-6);
        options.packagePath = {tree.dir("workspace/src"), tree.dir("overlay")};
        EXPECT_NEAR(meshExtent(*KinematicChain::fromUrdf(urdfWithMesh("package://cube_pkg/meshes/cube.stl"), options)),
                    1.0, 1e-6);
    }

    TEST(PackagePath, PathsStayInsideThePackage)
    {
        PackageTree tree;
        const std::vector<std::string> path = {tree.dir("workspace/src")};
        EXPECT_EQ(robot::resolvePackageUri("package://cube_pkg/meshes/../meshes/cube.stl", path),
                  (tree.root / "workspace/src/cube_pkg/meshes/cube.stl").string());
        for (const std::string uri : {"package://cube_pkg/../../../secret.stl", "package://cube_pkg/meshes/../../x.stl",
                                      "package://cube_pkg//etc/passwd", "package://cube_pkg", "package://",
                                      "package:///meshes/cube.stl", "package://../workspace/x.stl"})
        {
            EXPECT_THROW(robot::resolvePackageUri(uri, path), std::invalid_argument) << uri;
        }
        try
        {
            robot::resolvePackageUri("package://cube_pkg/../../../secret.stl", path);
        }
        catch (const std::invalid_argument &error)
        {
            EXPECT_EQ(std::string(error.what()),
                      "mesh 'package://cube_pkg/../../../secret.stl': the path must stay inside package 'cube_pkg'");
        }
    }

    std::string fromUrdfError(const std::string &urdf, const robot::ChainOptions &options)
    {
        try
        {
            KinematicChain::fromUrdf(urdf, options);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "no error";
    }

    TEST(PackagePath, UnresolvedPackageNamesLinkMeshAndDirectories)
    {
        PackageTree tree;
        robot::ChainOptions options;
        options.packagePath = {tree.dir("workspace/src"), tree.dir("checkout")};
        EXPECT_EQ(fromUrdfError(urdfWithMesh("package://missing_pkg/meshes/cube.stl"), options),
                  "link 'cube': mesh 'package://missing_pkg/meshes/cube.stl': package 'missing_pkg' not found "
                  "(searched '" +
                      tree.dir("workspace/src") + "', '" + tree.dir("checkout") +
                      "'; set package_path in the scene file's robot, GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH)");
        EXPECT_EQ(fromUrdfError(urdfWithMesh("package://missing_pkg/meshes/cube.stl"), robot::ChainOptions{}),
                  "link 'cube': mesh 'package://missing_pkg/meshes/cube.stl': package 'missing_pkg' not found (the "
                  "package search path is empty; set package_path in the scene file's robot, GITSTAR_PACKAGE_PATH "
                  "or ROS_PACKAGE_PATH)");
        // The package is found but the file is not in it.
        EXPECT_EQ(fromUrdfError(urdfWithMesh("package://cube_pkg/meshes/sphere.stl"), options),
                  "link 'cube': mesh 'package://cube_pkg/meshes/sphere.stl': mesh file '" +
                      tree.dir("workspace/src/cube_pkg/meshes/sphere.stl") + "' not found");
    }

    TEST(PackagePath, SplitsColonSeparatedLists)
    {
        EXPECT_EQ(robot::splitPackagePath("/a:/b/c::d/"), (std::vector<std::string>{"/a", "/b/c", "d/"}));
        EXPECT_TRUE(robot::splitPackagePath("").empty());
        EXPECT_TRUE(robot::splitPackagePath(":").empty());
    }

    /** Sets or unsets an environment variable for one test and restores it after. */
    class ScopedVariable
    {
    public:
        ScopedVariable(const char *name, const char *value) : name_(name)
        {
            if (const char *old = std::getenv(name))
            {
                old_ = old;
                hadValue_ = true;
            }
            if (value != nullptr)
            {
                ::setenv(name, value, 1);
            }
            else
            {
                ::unsetenv(name);
            }
        }
        ~ScopedVariable()
        {
            if (hadValue_)
            {
                ::setenv(name_, old_.c_str(), 1);
            }
            else
            {
                ::unsetenv(name_);
            }
        }

    private:
        const char *name_;
        std::string old_;
        bool hadValue_{false};
    };

    /** A scene file next to a URDF whose link mesh is a package:// name; extra robot fields appended. A post
        on the face of the overlay's cube (side 2) is 0.4 clear of the unit cube, so the start's validity tells
        which package was found. */
    std::string writeScene(const PackageTree &tree, const std::string &robotFields)
    {
        writeFile(tree.root / "task/robot.urdf", urdfWithMesh("package://cube_pkg/meshes/cube.stl"));
        const fs::path scene = tree.root / "task/scene.yaml";
        writeFile(scene, "robot: {type: chain, urdf: robot.urdf, self_collision: false" + robotFields +
                             "}\nstart: [0]\ngoal: [0.5]\nobjects:\n  - name: post\n    pose: {position: [0, 1.0, 0]}\n"
                             "    shapes: [{type: sphere, radius: 0.1}]\n");
        return scene.string();
    }

    bool startIsValid(const problems::Problem &problem)
    {
        const auto setup = problem.makeSetup();
        return setup->getSpaceInformation()->isValid(setup->getProblemDefinition()->getStartState(0));
    }

    TEST(PackagePath, EnvironmentVariablesGiveTheSearchPathInOrder)
    {
        PackageTree tree;
        const ScopedVariable gitstar("GITSTAR_PACKAGE_PATH", (tree.dir("overlay") + ":" + tree.dir("x")).c_str());
        const ScopedVariable ros("ROS_PACKAGE_PATH", tree.dir("workspace/src").c_str());
        EXPECT_EQ(robot::packagePathFromEnvironment(),
                  (std::vector<std::string>{tree.dir("overlay"), tree.dir("x"), tree.dir("workspace/src")}));

        const std::string scene = writeScene(tree, "");
        // The library reads no environment: without the tool's path the package is unknown.
        EXPECT_THROW(scene::makeSceneProblem(scene), std::invalid_argument);
        const auto problem = scene::makeSceneProblem(scene, robot::packagePathFromEnvironment());
        EXPECT_EQ(problem->dimension(), 1u);
        EXPECT_FALSE(startIsValid(*problem)) << "GITSTAR_PACKAGE_PATH's overlay comes first";

        // ROS_PACKAGE_PATH alone, through the problem spec the tools fill.
        const ScopedVariable noGitstar("GITSTAR_PACKAGE_PATH", nullptr);
        problems::ProblemSpec spec;
        spec.name = scene;
        spec.packagePath = robot::packagePathFromEnvironment();
        EXPECT_EQ(spec.packagePath, (std::vector<std::string>{tree.dir("workspace/src")}));
        EXPECT_TRUE(startIsValid(*problems::makeProblem(spec)));
    }

    TEST(PackagePath, SceneFilePackagePathIsRelativeToTheFileAndSearchedFirst)
    {
        PackageTree tree;
        const std::string scene = writeScene(tree, ", package_path: [../overlay]");
        const scene::SceneFile file = scene::loadSceneFile(scene);
        EXPECT_EQ(file.robot.packagePath, (std::vector<std::string>{tree.dir("task/../overlay")}));
        EXPECT_FALSE(startIsValid(*scene::makeSceneProblem(scene, {tree.dir("workspace/src")})));
        EXPECT_TRUE(startIsValid(*scene::makeSceneProblem(writeScene(tree, ""), {tree.dir("workspace/src")})));

        EXPECT_THROW(
            {
                try
                {
                    scene::loadSceneFile(writeScene(tree, ", package_path: [no_such_dir]"));
                }
                catch (const scene::SceneLoadError &error)
                {
                    EXPECT_EQ(std::string(error.what()), "field 'robot.package_path[0]': directory '" +
                                                             tree.dir("task/no_such_dir") + "' not found");
                    throw;
                }
            },
            scene::SceneLoadError);
        EXPECT_THROW(scene::loadSceneFile(writeScene(tree, ", package_path: ../overlay")), scene::SceneLoadError);
    }
}  // namespace
