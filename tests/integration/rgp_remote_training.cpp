// gitstar-train --servers against real gitstar-server processes on loopback: a tiny training over two servers
// completes and writes a heuristic GIT* loads; a server killed in the middle of a training, one that is not
// there at all, and one that refuses calls with RESOURCE_EXHAUSTED never cost an evaluation; a fleet with TLS and
// a bearer token is reached with the CLI's --tls-ca and --token-file, and without the token the training stops
// with the server's answer instead of inventing a fitness.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "gitstar/planner/GITstar.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/heuristic/HeuristicLoader.h"
#include "service_test_support.h"
#include "tls_test_support.h"

namespace
{
    namespace fs = std::filesystem;
    using namespace gitstar::servicetest;

    std::string readFile(const fs::path &path)
    {
        std::ifstream file(path);
        std::stringstream text;
        text << file.rdbuf();
        return text.str();
    }

    bool plannersAvailable()
    {
        return gitstar::PlannerFactory::isKnown("eitstar") && gitstar::PlannerFactory::isKnown("gitstar:paper");
    }

    /** Evaluate calls a server answered OK so far, from its /metrics. */
    double evaluationsServed(const ServerProcess &server)
    {
        const std::string scrape = runCommand("curl -s --max-time 5 http://" + server.metricsAddress() + "/metrics");
        const std::string series = "\ngitstar_evaluations_total{code=\"OK\"} ";
        const auto at = scrape.find(series);
        return at == std::string::npos ? 0.0 : std::stod(scrape.substr(at + series.size()));
    }

    /** A fresh output directory for one training, removed when the test passed. */
    class OutputDirectory
    {
    public:
        explicit OutputDirectory(const std::string &name)
            : path_(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid())))
        {
            fs::remove_all(path_);
        }
        ~OutputDirectory()
        {
            if (!::testing::Test::HasFailure())
            {
                fs::remove_all(path_);
            }
        }
        const fs::path &path() const { return path_; }

    private:
        fs::path path_;
    };

    std::vector<std::string> trainCommand(const fs::path &out, const std::string &servers, const std::string &runs,
                                          const std::string &budget)
    {
        return {(fs::path(GITSTAR_BINARY_DIR) / "bin" / "gitstar-train").string(),
                "--out",
                out.string(),
                "--population",
                "8",
                "--generations",
                "2",
                "--runs",
                runs,
                "--seed",
                "5",
                "--servers",
                servers,
                "--problems",
                "DW-R4@" + budget + ",GE-R4@" + budget,
                "--validation",
                "DW-R8@" + budget,
                "--finalists",
                "2",
                "--finalist-runs",
                "2",
                "--validation-count",
                "1",
                "--servers-wait",
                "60"};
    }

    /** Every generation of the CSV evaluated something and no evaluation failed. */
    void expectCompleteTraining(const fs::path &out)
    {
        for (const char *name : {"best.heuristic", "fitness.csv", "hall_of_fame.json", "training.log",
                                 "checkpoints/generation_000.json", "checkpoints/generation_001.json"})
        {
            EXPECT_TRUE(fs::exists(out / name)) << name;
        }
        std::istringstream csv(readFile(out / "fitness.csv"));
        std::string line;
        std::getline(csv, line);
        std::size_t generations = 0u;
        while (std::getline(csv, line))
        {
            ++generations;
            std::vector<std::string> fields;
            std::stringstream row(line);
            std::string field;
            while (std::getline(row, field, ','))
            {
                fields.push_back(field);
            }
            ASSERT_GE(fields.size(), 11u) << line;
            EXPECT_GT(std::stoul(fields[8]), 0u) << "evaluated: " << line;
            EXPECT_EQ(fields[10], "0") << "failed evaluations: " << line;
        }
        EXPECT_EQ(generations, 2u);
        const auto best = gitstar::heuristic::loadHeuristic((out / "best.heuristic").string());
        EXPECT_GE(best.nodeCount(), 1u);
        EXPECT_NO_THROW(gitstar::GITstar::resolveHeuristic((out / "best.heuristic").string()));
        EXPECT_NE(readFile(out / "training.log").find("# evaluator: remote, 2 servers"), std::string::npos);
    }

    TEST(RgpRemoteTraining, TwoServersTrainALoadableHeuristic)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess first({"--workers", "1"});
        ServerProcess second({"--workers", "1"});
        ASSERT_TRUE(first.started() && second.started());
        OutputDirectory out("rgp_remote_two");
        ChildProcess train(trainCommand(out.path(), first.address() + "," + second.address(), "1", "0.02"),
                           out.path().string() + ".log");
        ASSERT_EQ(train.wait(110.0), 0) << readFile(out.path().string() + ".log");
        expectCompleteTraining(out.path());
        // Both servers did a share of the work.
        EXPECT_GT(evaluationsServed(first), 0.0);
        EXPECT_GT(evaluationsServed(second), 0.0);
    }

    TEST(RgpRemoteTraining, AServerKilledMidTrainingLosesNoEvaluation)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess survivor({"--workers", "1"});
        ServerProcess victim({"--workers", "1"});
        ASSERT_TRUE(survivor.started() && victim.started());
        OutputDirectory out("rgp_remote_kill");
        const std::string log = out.path().string() + ".log";
        ChildProcess train(trainCommand(out.path(), survivor.address() + "," + victim.address(), "2", "0.05"), log);

        // Kill the second server once it has answered a few jobs, while the first generation is running.
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (evaluationsServed(victim) < 3.0 && train.running() && std::chrono::steady_clock::now() < until)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        ASSERT_TRUE(train.running()) << "the training ended before the server could be killed: " << readFile(log);
        victim.process().kill(SIGKILL);
        ASSERT_GE(victim.process().wait(10.0), 0);

        ASSERT_EQ(train.wait(110.0), 0) << readFile(log);
        expectCompleteTraining(out.path());
        EXPECT_GT(evaluationsServed(survivor), 0.0);
        const std::string messages = readFile(log);
        EXPECT_NE(messages.find("retrying"), std::string::npos) << messages;
        EXPECT_NE(messages.find("server " + victim.address() + " is down"), std::string::npos) << messages;
    }

    TEST(RgpRemoteTraining, AnAbsentServerAndAFullOneDoNotStopTheTraining)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        // One worker, no queue, but two calls in flight from the trainer: the second is refused with
        // RESOURCE_EXHAUSTED and must be retried. The other address has nothing listening.
        ServerProcess full({"--workers", "1", "--queue-depth", "0"});
        ASSERT_TRUE(full.started());
        const std::string absent = "127.0.0.1:" + std::to_string(freeLoopbackPort());
        OutputDirectory out("rgp_remote_absent");
        std::vector<std::string> command = trainCommand(out.path(), full.address() + "," + absent, "1", "0.02");
        command.insert(command.end(), {"--server-slots", "2"});
        ChildProcess train(command, out.path().string() + ".log");
        ASSERT_EQ(train.wait(110.0), 0) << readFile(out.path().string() + ".log");
        expectCompleteTraining(out.path());
        const std::string scrape = runCommand("curl -s --max-time 5 http://" + full.metricsAddress() + "/metrics");
        EXPECT_NE(scrape.find("gitstar_evaluations_total{code=\"RESOURCE_EXHAUSTED\"}"), std::string::npos)
            << "the full server never refused a call, so the retry was not exercised";
    }
    TEST(RgpRemoteTraining, TrainsOnAServerThatRequiresTlsAndAToken)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        gitstar::tlstest::TestCertificates certificates;
        ASSERT_TRUE(certificates.ok());
        std::vector<std::string> flags = gitstar::tlstest::tlsFlags(certificates);
        flags.insert(flags.end(), {"--token-file", certificates.path("token")});
        gitstar::tlstest::Server first(flags);
        gitstar::tlstest::Server second(flags);
        ASSERT_TRUE(first.started() && second.started());
        const std::string servers = first.address() + "," + second.address();

        OutputDirectory out("rgp_remote_tls");
        std::vector<std::string> command = trainCommand(out.path(), servers, "1", "0.02");
        command.insert(command.end(),
                       {"--tls-ca", certificates.path("ca.crt"), "--token-file", certificates.path("token")});
        ChildProcess train(command, out.path().string() + ".log");
        ASSERT_EQ(train.wait(110.0), 0) << readFile(out.path().string() + ".log");
        expectCompleteTraining(out.path());

        // Without the token every server refuses every job: a clear error, no fitness.
        OutputDirectory refused("rgp_remote_no_token");
        command = trainCommand(refused.path(), servers, "1", "0.02");
        command.insert(command.end(), {"--tls-ca", certificates.path("ca.crt")});
        ChildProcess untrusted(command, refused.path().string() + ".log");
        EXPECT_EQ(untrusted.wait(110.0), 1);
        const std::string messages = readFile(refused.path().string() + ".log");
        EXPECT_NE(messages.find("every server refused"), std::string::npos) << messages;
        EXPECT_NE(messages.find("UNAUTHENTICATED"), std::string::npos) << messages;
        EXPECT_FALSE(fs::exists(refused.path() / "checkpoints" / "generation_000.json"));
    }
}  // namespace
