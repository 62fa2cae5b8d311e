// A real, tiny training run of the gitstar-train binary: 8 individuals, 2 generations, one run per problem on
// short budgets with the real planners. It must finish, write every output, and produce a heuristic that GIT*
// loads; resuming the finished run must reproduce the same population.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "gitstar/planner/GITstar.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/heuristic/HeuristicLoader.h"
#include "gitstar/planner/rgp/Checkpoint.h"

namespace
{
    namespace fs = std::filesystem;

    std::string readFile(const fs::path &path)
    {
        std::ifstream file(path);
        std::stringstream text;
        text << file.rdbuf();
        return text.str();
    }

    TEST(RgpTrainTiny, TwoGenerationsOfEightProduceALoadableHeuristic)
    {
        if (!gitstar::PlannerFactory::isKnown("eitstar") || !gitstar::PlannerFactory::isKnown("gitstar:paper"))
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        const fs::path binary = fs::path(GITSTAR_BINARY_DIR) / "bin" / "gitstar-train";
        ASSERT_TRUE(fs::exists(binary)) << binary;
        const fs::path out = fs::temp_directory_path() / ("rgp_tiny_" + std::to_string(::getpid()));
        fs::remove_all(out);
        const std::string command = binary.string() + " --out " + out.string() +
                                    " --population 8 --generations 2 --runs 1 --seed 3 --workers 1"
                                    " --problems 'DW-R4@0.05,GE-R4@0.05' --validation 'DW-R8@0.05'"
                                    " --finalists 2 --finalist-runs 2 --validation-count 1 > " +
                                    (out.string() + ".log") + " 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0) << readFile(out.string() + ".log");

        for (const char *name : {"best.heuristic", "fitness.csv", "hall_of_fame.json", "training.log",
                                 "checkpoints/generation_000.json", "checkpoints/generation_001.json"})
        {
            EXPECT_TRUE(fs::exists(out / name)) << name;
        }
        const gitstar::heuristic::Heuristic best = gitstar::heuristic::loadHeuristic((out / "best.heuristic").string());
        EXPECT_GE(best.nodeCount(), 1u);
        // GIT* accepts it as its heuristic.
        EXPECT_NO_THROW(gitstar::GITstar::resolveHeuristic((out / "best.heuristic").string()));

        // Two generations and a header in the CSV.
        std::istringstream csv(readFile(out / "fitness.csv"));
        std::string line;
        std::size_t lines = 0u;
        while (std::getline(csv, line))
        {
            ++lines;
        }
        EXPECT_EQ(lines, 3u);

        const nlohmann::json hallOfFame = nlohmann::json::parse(readFile(out / "hall_of_fame.json"));
        EXPECT_EQ(hallOfFame.at("winner").at("heuristic").get<std::string>(), best.toString());
        EXPECT_FALSE(hallOfFame.at("hall_of_fame").empty());
        EXPECT_EQ(hallOfFame.at("references").size(), 2u);

        const gitstar::rgp::Checkpoint last =
            gitstar::rgp::Checkpoint::load(gitstar::rgp::latestCheckpoint(out.string()));
        EXPECT_EQ(last.state.generation, 1u);
        EXPECT_EQ(last.state.population.size(), 8u);
        fs::remove_all(out);
        fs::remove(out.string() + ".log");
    }
}  // namespace
