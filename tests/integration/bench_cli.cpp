// gitstar-bench end to end: JSON output, exit code 2 with the argument's name for bad arguments, the OMPL log
// that ompl_benchmark_statistics accepts, and the PNG plot.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace
{
    const std::string binary = GITSTAR_BINARY_DIR "/bin/gitstar-bench";

    struct Outcome
    {
        int exitCode;
        std::string out;
        std::string err;
    };

    std::string slurp(const std::filesystem::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    class BenchCli : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            directory_ = std::filesystem::temp_directory_path() /
                         ("gitstar-bench-cli-" + std::to_string(::getpid()) + "-" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
            std::filesystem::create_directories(directory_);
        }

        void TearDown() override
        {
            std::error_code ignored;
            std::filesystem::remove_all(directory_, ignored);
        }

        Outcome run(const std::string &arguments) const
        {
            const std::filesystem::path out = directory_ / "stdout";
            const std::filesystem::path err = directory_ / "stderr";
            const std::string command =
                binary + " " + arguments + " >" + out.string() + " 2>" + err.string() + " </dev/null";
            const int status = std::system(command.c_str());
            return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
        }

        std::filesystem::path directory_;
    };
}  // namespace

TEST_F(BenchCli, JsonForTwoShortRuns)
{
    const Outcome outcome =
        run("--problem dividing_walls --dim 4 --planners rrtconnect,aitstar --runs 2 --time 0.5 --format json");
    ASSERT_EQ(outcome.exitCode, 0) << outcome.err;
    const nlohmann::json json = nlohmann::json::parse(outcome.out);
    EXPECT_EQ(json["problem"], "dividing_walls");
    EXPECT_EQ(json["dim"], 4);
    EXPECT_DOUBLE_EQ(json["time"].get<double>(), 0.5);
    EXPECT_EQ(json["runs"], 2);
    EXPECT_DOUBLE_EQ(json["resolution"].get<double>(), 5e-6);
    EXPECT_EQ(json["seed"], 1);
    ASSERT_EQ(json["results"].size(), 2u);
    for (const auto &result : json["results"])
    {
        for (const std::string key : {"t_init", "c_init", "c_final"})
        {
            ASSERT_TRUE(result.contains(key)) << key;
            for (const std::string q : {"min", "median", "max"})
            {
                EXPECT_TRUE(result[key][q].is_null() || result[key][q].is_number()) << key << " " << q;
            }
        }
        EXPECT_GE(result["success"].get<double>(), 0.0);
        EXPECT_LE(result["success"].get<double>(), 1.0);
        EXPECT_GT(result["collision_checks"].get<double>(), 0.0);
    }
    EXPECT_EQ(json["results"][0]["planner"], "rrtconnect");
    EXPECT_DOUBLE_EQ(json["results"][0]["success"].get<double>(), 1.0);
    // Progress goes to stderr, one line per planner when stderr is not a terminal.
    EXPECT_NE(outcome.err.find("[aitstar 2/2]"), std::string::npos) << outcome.err;
}

TEST_F(BenchCli, BadArgumentsExitWithTwoAndNameTheArgument)
{
    const std::pair<std::string, std::string> cases[] = {
        {"--dim 1", "--dim"},
        {"--runs 0", "--runs"},
        {"--time -1", "--time"},
        {"--time 0", "--time"},
        {"--planners rrtconnect,nonesuch", "--planners"},
        {"--planners bitstar:paper", "--planners"},
        {"--problem nonesuch", "--problem"},
        {"--resolution 0", "--resolution"},
        {"--instance 0 --problem random_rectangles", "--instance"},
        {"--format yaml", "--format"},
        {"--dim four", "--dim"},
        {"--frobnicate", "frobnicate"},
    };
    for (const auto &[arguments, name] : cases)
    {
        const Outcome outcome = run(arguments + " --runs 1 --time 0.01");
        EXPECT_EQ(outcome.exitCode, 2) << arguments << ": " << outcome.err;
        EXPECT_NE(outcome.err.find(name), std::string::npos) << arguments << ": " << outcome.err;
        EXPECT_EQ(std::count(outcome.err.begin(), outcome.err.end(), '\n'), 1) << arguments << ": " << outcome.err;
        EXPECT_TRUE(outcome.out.empty()) << arguments;
    }
}

TEST_F(BenchCli, TableAndCsvShowInfinityAsInf)
{
    // Goal Enclosure Wide in R^8 within 10 ms: nobody solves it, so every median is infinite.
    const Outcome table = run("--problem goal_enclosure_wide --dim 8 --planners rrtconnect --runs 1 --time 0.01");
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_NE(table.out.find("inf"), std::string::npos) << table.out;
    const Outcome csv =
        run("--problem goal_enclosure_wide --dim 8 --planners rrtconnect --runs 1 --time 0.01 --format csv");
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_NE(csv.out.find(",inf,"), std::string::npos) << csv.out;
}

TEST_F(BenchCli, OmplLogIsAcceptedByOmplBenchmarkStatistics)
{
    const std::filesystem::path log = directory_ / "bench.log";
    const Outcome outcome =
        run("--planners rrtconnect,bitstar --runs 2 --time 0.3 --format csv --ompl-log " + log.string());
    ASSERT_EQ(outcome.exitCode, 0) << outcome.err;
    const std::string text = slurp(log);
    EXPECT_NE(text.find("2 planners"), std::string::npos);
    EXPECT_NE(text.find("rrtconnect"), std::string::npos);
    EXPECT_NE(text.find("best cost REAL"), std::string::npos);

    if (std::system("command -v ompl_benchmark_statistics >/dev/null 2>&1") != 0)
    {
        GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
    }
    const std::filesystem::path database = directory_ / "bench.db";
    const std::string command = "ompl_benchmark_statistics " + log.string() + " -d " + database.string() + " >" +
                                (directory_ / "stats.out").string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << slurp(directory_ / "stats.out");
    EXPECT_TRUE(std::filesystem::exists(database));
    EXPECT_GT(std::filesystem::file_size(database), 0u);
}

TEST_F(BenchCli, PlotWritesAPng)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    const std::filesystem::path png = directory_ / "plot.png";
    const Outcome outcome = run("--planners rrtconnect,aitstar --runs 2 --time 0.3 --plot " + png.string());
    ASSERT_EQ(outcome.exitCode, 0) << outcome.err;
    const std::string bytes = slurp(png);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(1u, 3u), "PNG");
}

TEST_F(BenchCli, SceneMeshesFindTheirPackagesThroughTheEnvironment)
{
    // A scene whose URDF names its link mesh package://cube_pkg/...; the package lives in a workspace that only
    // ROS_PACKAGE_PATH or GITSTAR_PACKAGE_PATH names.
    const std::filesystem::path meshes = directory_ / "ws/src/cube_pkg/meshes";
    std::filesystem::create_directories(meshes);
    std::filesystem::create_directories(directory_ / "task");
    {
        std::ofstream stl(meshes / "cube.stl");
        stl << "solid c\n";
        const int triangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        for (const auto &t : triangles)
        {
            stl << "facet normal 0 0 0\nouter loop\n";
            for (int k = 0; k < 3; ++k)
            {
                stl << "vertex " << ((t[k] & 1) ? 0.05 : -0.05) << " " << ((t[k] & 2) ? 0.05 : -0.05) << " "
                    << ((t[k] & 4) ? 0.05 : -0.05) << "\n";
            }
            stl << "endloop\nendfacet\n";
        }
        stl << "endsolid c\n";
    }
    std::ofstream(directory_ / "task/robot.urdf")
        << "<robot name=\"slider\"><link name=\"base\"/>"
           "<joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"cube\"/>"
           "<axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
           "<link name=\"cube\"><collision><geometry><mesh filename=\"package://cube_pkg/meshes/cube.stl\"/>"
           "</geometry></collision></link></robot>\n";
    const std::filesystem::path scene = directory_ / "task/scene.yaml";
    std::ofstream(scene) << "robot: {type: chain, urdf: robot.urdf}\nstart: [-0.5]\ngoal: [0.5]\n";
    const std::string arguments = "--problem " + scene.string() + " --planners rrtconnect --runs 1 --time 0.2";

    const std::string gitstarPath = std::getenv("GITSTAR_PACKAGE_PATH") ? std::getenv("GITSTAR_PACKAGE_PATH") : "";
    const std::string rosPath = std::getenv("ROS_PACKAGE_PATH") ? std::getenv("ROS_PACKAGE_PATH") : "";
    ::unsetenv("GITSTAR_PACKAGE_PATH");
    ::unsetenv("ROS_PACKAGE_PATH");
    const Outcome missing = run(arguments);
    ::setenv("ROS_PACKAGE_PATH", (directory_ / "ws/src").c_str(), 1);
    const Outcome viaRos = run(arguments);
    ::unsetenv("ROS_PACKAGE_PATH");
    ::setenv("GITSTAR_PACKAGE_PATH", ("/nonexistent:" + (directory_ / "ws/src").string()).c_str(), 1);
    const Outcome viaGitstar = run(arguments);
    for (const auto &[name, value] :
         {std::make_pair("GITSTAR_PACKAGE_PATH", gitstarPath), std::make_pair("ROS_PACKAGE_PATH", rosPath)})
    {
        value.empty() ? ::unsetenv(name) : ::setenv(name, value.c_str(), 1);
    }

    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("link 'cube': mesh 'package://cube_pkg/meshes/cube.stl': package 'cube_pkg' not found"),
              std::string::npos)
        << missing.err;
    EXPECT_EQ(viaRos.exitCode, 0) << viaRos.err;
    EXPECT_EQ(viaGitstar.exitCode, 0) << viaGitstar.err;
    EXPECT_NE(viaGitstar.out.find("rrtconnect"), std::string::npos) << viaGitstar.out;
}

TEST_F(BenchCli, SceneObjectMeshesFindNestedPackagesThroughTheEnvironment)
{
    // An obstacle mesh named package://crate_description/..., a package two levels below the workspace's src/
    // (found by its package.xml) that only ROS_PACKAGE_PATH names.
    const std::filesystem::path package = directory_ / "ws/src/vendor/crate_description";
    std::filesystem::create_directories(package / "meshes");
    std::filesystem::create_directories(directory_ / "task");
    std::ofstream(package / "package.xml") << "<package format=\"3\"><name>crate_description</name></package>\n";
    std::ofstream(package / "meshes/tetra.stl")
        << "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
           "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 1 0 0\nendloop\nendfacet\n"
           "endsolid t\n";
    const std::filesystem::path scene = directory_ / "task/scene.yaml";
    std::ofstream(scene) << "robot: {type: point, lower: [0, 0], upper: [1, 1]}\nstart: [0.1, 0.1]\ngoal: [0.9, 0.9]\n"
                            "objects:\n  - name: crate\n    pose: {position: [5, 5, 5]}\n"
                            "    shapes: [{type: mesh, file: 'package://crate_description/meshes/tetra.stl'}]\n";
    const std::string arguments = "--problem " + scene.string() + " --planners rrtconnect --runs 1 --time 0.2";

    const std::string gitstarPath = std::getenv("GITSTAR_PACKAGE_PATH") ? std::getenv("GITSTAR_PACKAGE_PATH") : "";
    const std::string rosPath = std::getenv("ROS_PACKAGE_PATH") ? std::getenv("ROS_PACKAGE_PATH") : "";
    ::unsetenv("GITSTAR_PACKAGE_PATH");
    ::unsetenv("ROS_PACKAGE_PATH");
    const Outcome missing = run(arguments);
    ::setenv("ROS_PACKAGE_PATH", (directory_ / "ws/src").c_str(), 1);
    const Outcome viaRos = run(arguments);
    for (const auto &[name, value] :
         {std::make_pair("GITSTAR_PACKAGE_PATH", gitstarPath), std::make_pair("ROS_PACKAGE_PATH", rosPath)})
    {
        value.empty() ? ::unsetenv(name) : ::setenv(name, value.c_str(), 1);
    }

    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("object 'crate': field 'shapes[0].file': mesh "
                               "'package://crate_description/meshes/tetra.stl': package 'crate_description' not found"),
              std::string::npos)
        << missing.err;
    EXPECT_EQ(viaRos.exitCode, 0) << viaRos.err;
    EXPECT_NE(viaRos.out.find("rrtconnect"), std::string::npos) << viaRos.out;
}
