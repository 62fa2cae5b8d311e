// The Evaluate RPC of a real gitstar-server: every bad field gets its status code and names the field, a good job
// returns its runs and the ten reward metrics exactly as the trainer's local evaluator computes them, deadlines
// and a full queue are honoured, and the RemoteEvaluator fails loudly instead of returning a wrong fitness.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <string>
#include <thread>

#include <ompl/util/Console.h>

#include "gitstar/client/RemoteEvaluator.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/rgp/LocalEvaluator.h"
#include "gitstar/planner/rgp/TrainingSet.h"
#include "service_test_support.h"

namespace
{
    using namespace gitstar;
    using namespace gitstar::servicetest;

    bool plannersAvailable()
    {
        return PlannerFactory::isKnown("eitstar") && PlannerFactory::isKnown("gitstar:paper");
    }

    v1::EvaluateRequest goodRequest()
    {
        v1::EvaluateRequest request;
        request.set_planner("gitstar");
        request.set_heuristic("h_s + c_st");
        request.mutable_problem()->set_name("dividing_walls");
        request.mutable_problem()->set_dimension(4);
        request.mutable_problem()->set_label("DW-R4");
        request.set_budget_seconds(0.05);
        request.add_seeds(1);
        request.add_seeds(2);
        return request;
    }

    /** The value of a counter line such as `gitstar_evaluations_total{code="OK"} 3` in a /metrics scrape. */
    double counterValue(const std::string &scrape, const std::string &series)
    {
        const auto at = scrape.find("\n" + series + " ");
        if (at == std::string::npos)
        {
            return 0.0;
        }
        return std::stod(scrape.substr(at + series.size() + 2u));
    }

    TEST(RgpRemoteEvaluate, ServerListsAreParsedStrictly)
    {
        using Evaluator = rgp::RemoteEvaluator;
        EXPECT_EQ(Evaluator::parseServers("a:1, b:2 ,dns:///c:3"),
                  (std::vector<std::string>{"a:1", "b:2", "dns:///c:3"}));
        EXPECT_THROW(Evaluator::parseServers(""), std::invalid_argument);
        EXPECT_THROW(Evaluator::parseServers("a:1,,b:2"), std::invalid_argument);
        EXPECT_THROW(Evaluator::parseServers("a:1, "), std::invalid_argument);
        EXPECT_THROW(Evaluator(Evaluator::Options{}), std::invalid_argument);
    }

    TEST(RgpRemoteEvaluate, BadRequestsGetTheirCodeAndNameTheField)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess server({"--workers", "1", "--max-budget", "5", "--max-evaluation-runs", "4"});
        ASSERT_TRUE(server.started());

        struct Case
        {
            std::string what;
            std::function<void(v1::EvaluateRequest &)> change;
            grpc::StatusCode code;
            std::string fieldPrefix;
        };
        const std::vector<Case> cases{
            {"no planner", [](auto &r) { r.clear_planner(); }, grpc::StatusCode::INVALID_ARGUMENT, "planner:"},
            {"unknown planner", [](auto &r) { r.set_planner("no_such_planner"); }, grpc::StatusCode::NOT_FOUND,
             "planner:"},
            {"heuristic for EIT*", [](auto &r) { r.set_planner("eitstar"); }, grpc::StatusCode::INVALID_ARGUMENT,
             "heuristic:"},
            {"bad heuristic text", [](auto &r) { r.set_heuristic("h_s + + c_st"); }, grpc::StatusCode::INVALID_ARGUMENT,
             "heuristic:"},
            {"heuristic that names a file", [](auto &r) { r.set_heuristic("/etc/passwd"); },
             grpc::StatusCode::INVALID_ARGUMENT, "heuristic:"},
            {"no problem", [](auto &r) { r.clear_problem(); }, grpc::StatusCode::INVALID_ARGUMENT, "problem.name:"},
            {"unknown problem", [](auto &r) { r.mutable_problem()->set_name("no_such_problem"); },
             grpc::StatusCode::NOT_FOUND, "problem.name:"},
            {"dimension 1", [](auto &r) { r.mutable_problem()->set_dimension(1); }, grpc::StatusCode::INVALID_ARGUMENT,
             "problem.dimension:"},
            {"dimension 1000", [](auto &r) { r.mutable_problem()->set_dimension(1000); },
             grpc::StatusCode::INVALID_ARGUMENT, "problem.dimension:"},
            {"NaN resolution", [](auto &r) { r.mutable_problem()->set_resolution(std::nan("")); },
             grpc::StatusCode::INVALID_ARGUMENT, "problem.resolution:"},
            {"zero budget", [](auto &r) { r.set_budget_seconds(0.0); }, grpc::StatusCode::INVALID_ARGUMENT,
             "budget_seconds:"},
            {"negative budget", [](auto &r) { r.set_budget_seconds(-1.0); }, grpc::StatusCode::INVALID_ARGUMENT,
             "budget_seconds:"},
            {"infinite budget", [](auto &r) { r.set_budget_seconds(INFINITY); }, grpc::StatusCode::INVALID_ARGUMENT,
             "budget_seconds:"},
            {"budget over --max-budget", [](auto &r) { r.set_budget_seconds(6.0); }, grpc::StatusCode::INVALID_ARGUMENT,
             "budget_seconds:"},
            {"no seeds", [](auto &r) { r.clear_seeds(); }, grpc::StatusCode::INVALID_ARGUMENT, "seeds:"},
            {"more seeds than --max-evaluation-runs",
             [](auto &r)
             {
                 for (int i = 0; i < 3; ++i)
                 {
                     r.add_seeds(10 + i);
                 }
             },
             grpc::StatusCode::INVALID_ARGUMENT, "seeds:"},
            {"huge request id", [](auto &r) { r.set_request_id(std::string(1000, 'x')); },
             grpc::StatusCode::INVALID_ARGUMENT, "request_id:"},
            {"unknown clock", [](auto &r) { r.set_clock(static_cast<v1::EvaluationClock>(7)); },
             grpc::StatusCode::INVALID_ARGUMENT, "clock:"},
        };
        for (const Case &bad : cases)
        {
            v1::EvaluateRequest request = goodRequest();
            bad.change(request);
            v1::EvaluateResponse response;
            const grpc::Status status = server.client().evaluate(request, response, 30.0);
            EXPECT_EQ(status.error_code(), bad.code) << bad.what << ": " << status.error_message();
            EXPECT_EQ(status.error_message().rfind(bad.fieldPrefix, 0), 0u)
                << bad.what << ": '" << status.error_message() << "' does not start with " << bad.fieldPrefix;
        }
        // The parser's position reaches the client.
        v1::EvaluateRequest request = goodRequest();
        request.set_heuristic("h_s + + c_st");
        v1::EvaluateResponse response;
        const grpc::Status status = server.client().evaluate(request, response, 30.0);
        EXPECT_NE(status.error_message().find("column"), std::string::npos) << status.error_message();

        // The server is still fine and counts what it refused.
        ASSERT_TRUE(server.client().evaluate(goodRequest(), response, 60.0).ok());
        const std::string scrape = runCommand("curl -s --max-time 10 http://" + server.metricsAddress() + "/metrics");
        EXPECT_EQ(counterValue(scrape, "gitstar_evaluations_total{code=\"OK\"}"), 1.0) << scrape;
        EXPECT_GE(counterValue(scrape, "gitstar_evaluations_total{code=\"INVALID_ARGUMENT\"}"), 10.0);
        EXPECT_EQ(counterValue(scrape, "gitstar_evaluations_total{code=\"NOT_FOUND\"}"), 2.0);
        EXPECT_EQ(counterValue(scrape, "gitstar_evaluation_runs_total"), 2.0);
    }

    TEST(RgpRemoteEvaluate, AJobGivesTheLocalEvaluatorsMetrics)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess server({"--workers", "1"});
        ASSERT_TRUE(server.started());

        // EIT*'s first solution is a function of the seed (it samples from its own generator, seeded with the
        // run's seed; only how far it gets in the budget depends on time), so the initial costs and the success
        // rate must agree between the server and the trainer's local evaluator, here with two threads. Only to within
        // the 6 digits of the planner's "best cost" property: the runner sees a solution first through that text or
        // through the exact solution callback, whichever comes first.
        const rgp::EvaluationJob job{"eitstar", "", rgp::problemFromLabel("DW-R4@0.5"), {1u, 2u, 3u}};
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        rgp::RemoteEvaluator::Options remoteOptions;
        remoteOptions.servers = {server.address()};
        rgp::RemoteEvaluator remote(remoteOptions);
        EXPECT_EQ(remote.statistics().front().slots, 1u);
        const std::vector<rgp::EvaluationOutcome> remoteOutcomes = remote.evaluate({job});
        rgp::LocalEvaluator::Options localOptions;
        localOptions.workers = 2u;
        rgp::LocalEvaluator local(localOptions);
        const std::vector<rgp::EvaluationOutcome> localOutcomes = local.evaluate({job});
        ASSERT_EQ(remoteOutcomes.size(), 1u);
        ASSERT_TRUE(remoteOutcomes[0].ok) << remoteOutcomes[0].error;
        ASSERT_TRUE(localOutcomes[0].ok) << localOutcomes[0].error;
        const rgp::PerformanceMetrics &r = remoteOutcomes[0].metrics;
        const rgp::PerformanceMetrics &l = localOutcomes[0].metrics;
        EXPECT_EQ(r.runs, 3u);
        EXPECT_EQ(r[rgp::Metric::SuccessRate], l[rgp::Metric::SuccessRate]);
        for (const rgp::Metric metric :
             {rgp::Metric::InitialCostMin, rgp::Metric::InitialCostMedian, rgp::Metric::InitialCostMax})
        {
            if (std::isinf(l[metric]) || std::isinf(r[metric]))
            {
                EXPECT_EQ(r[metric], l[metric]) << rgp::metricName(metric);
            }
            else
            {
                EXPECT_NEAR(r[metric], l[metric], 1e-5 * std::max(1.0, std::abs(l[metric]))) << rgp::metricName(metric);
            }
        }

        // A job on the planner's CPU clock runs on the server too, and each run's time stays within its budget
        // on that clock.
        {
            v1::EvaluateResponse cpuResponse;
            v1::EvaluateRequest cpuRequest = goodRequest();
            cpuRequest.set_clock(v1::EVALUATION_CLOCK_PLANNER_CPU);
            ASSERT_TRUE(server.client().evaluate(cpuRequest, cpuResponse, 60.0).ok());
            ASSERT_TRUE(cpuResponse.ok()) << cpuResponse.error();
            ASSERT_EQ(cpuResponse.runs_size(), 2);
            for (const v1::EvaluationRun &run : cpuResponse.runs())
            {
                if (run.success())
                {
                    EXPECT_LE(run.initial_time(), 0.05);
                }
            }
            EXPECT_GE(cpuResponse.seconds(), 2 * 0.05);
        }

        // The response's own metrics are the summary of its runs, in the trainer's column order.
        v1::EvaluateResponse response;
        v1::EvaluateRequest request = goodRequest();
        ASSERT_TRUE(server.client().evaluate(request, response, 60.0).ok());
        ASSERT_TRUE(response.ok()) << response.error();
        ASSERT_EQ(response.runs_size(), 2);
        EXPECT_EQ(response.runs(0).seed(), 1u);
        EXPECT_EQ(response.runs(1).seed(), 2u);
        std::vector<bench::RunResult> runs(2);
        for (int i = 0; i < 2; ++i)
        {
            runs[i].success = response.runs(i).success();
            runs[i].initialTime = response.runs(i).initial_time();
            runs[i].initialCost = response.runs(i).initial_cost();
            runs[i].finalCost = response.runs(i).final_cost();
        }
        const rgp::PerformanceMetrics summary = rgp::PerformanceMetrics::fromRuns(runs);
        ASSERT_EQ(response.metrics_size(), static_cast<int>(rgp::kMetricCount));
        for (const rgp::Metric metric : rgp::kAllMetrics)
        {
            const auto i = static_cast<int>(metric);
            EXPECT_EQ(response.metric_names(i), rgp::metricName(metric));
            EXPECT_EQ(response.metrics(i), summary[metric]) << rgp::metricName(metric);
        }
    }

    TEST(RgpRemoteEvaluate, DeadlineAndFullQueue)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess server({"--workers", "1", "--queue-depth", "0"});
        ASSERT_TRUE(server.started());

        // A client deadline far shorter than the job ends the call at the deadline, not after 3 x 2 s.
        v1::EvaluateRequest slow = goodRequest();
        slow.set_budget_seconds(2.0);
        slow.add_seeds(3);
        v1::EvaluateResponse response;
        const auto started = std::chrono::steady_clock::now();
        const grpc::Status late = server.client().evaluate(slow, response, 0.3);
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(late.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << late.error_message();
        EXPECT_LT(took, 3.0);

        // The cancelled job frees its worker: one long job fills the only worker, and with no queue the next
        // call is refused at once, so that the trainer can send it elsewhere.
        auto busy = std::async(std::launch::async,
                               [&]
                               {
                                   v1::EvaluateResponse answer;
                                   v1::EvaluateRequest request = slow;
                                   request.set_budget_seconds(1.0);
                                   // The worker may still be ending the cancelled job, or running a probe below.
                                   grpc::Status status;
                                   const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
                                   do
                                   {
                                       status = server.client().evaluate(request, answer, 60.0);
                                   } while (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED &&
                                            std::chrono::steady_clock::now() < until);
                                   return status;
                               });
        grpc::Status refused;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        do
        {
            refused = server.client().evaluate(goodRequest(), response, 30.0);
        } while (refused.ok() && std::chrono::steady_clock::now() < until);
        EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << refused.error_message();
        const grpc::Status busyStatus = busy.get();
        EXPECT_TRUE(busyStatus.ok()) << statusCodeName(busyStatus.error_code()) << ": " << busyStatus.error_message();
    }

    TEST(RgpRemoteEvaluate, ASlowServersJobIsRetriedOnAnother)
    {
        if (!plannersAvailable())
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        ServerProcess slow({"--workers", "1"});
        ServerProcess quick({"--workers", "1"});
        ASSERT_TRUE(slow.started() && quick.started());
        // Another client keeps the slow server's only worker busy for 3 x 2 s, so our job waits in its queue.
        v1::EvaluateRequest hog = goodRequest();
        hog.set_budget_seconds(2.0);
        hog.add_seeds(3);
        auto hogging = std::async(std::launch::async,
                                  [&]
                                  {
                                      v1::EvaluateResponse answer;
                                      return slow.client().evaluate(hog, answer, 60.0);
                                  });
        // Wait until the hog runs: the server's in-flight gauge counts it.
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (runCommand("curl -s --max-time 5 http://" + slow.metricsAddress() + "/metrics")
                       .find("\ngitstar_inflight_plans 1") == std::string::npos &&
               std::chrono::steady_clock::now() < until)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }

        rgp::RemoteEvaluator::Options options;
        options.servers = {slow.address(), quick.address()};
        options.slots = 1u;
        // A job of one 0.02 s run may take 1 s before it counts as slow (the hog holds the worker for 6 s).
        options.deadlineOverheadSeconds = 1.0;
        options.deadlineSlack = 1.0;
        rgp::RemoteEvaluator evaluator(options);
        // Two jobs: one goes to each server at first; the slow server's one times out and reruns on the other.
        const rgp::EvaluationJob job{"eitstar", "", rgp::problemFromLabel("DW-R4@0.02"), {1u}};
        const std::vector<rgp::EvaluationOutcome> outcomes = evaluator.evaluate({job, job});
        ASSERT_EQ(outcomes.size(), 2u);
        EXPECT_TRUE(outcomes[0].ok) << outcomes[0].error;
        EXPECT_TRUE(outcomes[1].ok) << outcomes[1].error;
        const auto statistics = evaluator.statistics();
        EXPECT_GE(statistics[0].failed, 1u) << "the slow server's call did not time out";
        EXPECT_EQ(statistics[0].completed, 0u);
        EXPECT_EQ(statistics[1].completed, 2u);
        EXPECT_TRUE(hogging.get().ok());
    }

    TEST(RgpRemoteEvaluate, RemoteEvaluatorFailsLoudlyWhenNoServerCanRunAJob)
    {
        const rgp::EvaluationJob job{"eitstar", "", rgp::problemFromLabel("DW-R4@0.02"), {1u}};
        {
            // Nothing listens there: the batch gives up after the wait, with a message saying why.
            rgp::RemoteEvaluator::Options options;
            options.servers = {"127.0.0.1:" + std::to_string(freeLoopbackPort())};
            options.giveUpAfterSeconds = 1.0;
            options.retryDelaySeconds = 0.1;
            rgp::RemoteEvaluator evaluator(options);
            try
            {
                evaluator.evaluate({job});
                ADD_FAILURE() << "evaluate() returned without any server";
            }
            catch (const rgp::RemoteEvaluationError &error)
            {
                EXPECT_NE(std::string(error.what()).find("no gitstar-server completed"), std::string::npos)
                    << error.what();
                EXPECT_NE(std::string(error.what()).find("UNAVAILABLE"), std::string::npos) << error.what();
            }
            EXPECT_TRUE(evaluator.statistics().front().down);
        }
        if (!plannersAvailable())
        {
            return;
        }
        {
            // A job every server refuses (its budget is over their --max-budget) is an error, not a fitness.
            ServerProcess server({"--workers", "1", "--max-budget", "0.01"});
            ASSERT_TRUE(server.started());
            rgp::RemoteEvaluator::Options options;
            options.servers = {server.address()};
            rgp::RemoteEvaluator evaluator(options);
            EXPECT_THROW(evaluator.evaluate({job}), rgp::RemoteEvaluationError);
            // A heuristic the server rejects is the job's own failure, as it is locally.
            const std::vector<rgp::EvaluationOutcome> outcomes =
                evaluator.evaluate({{"gitstar", "h_s + + c_st", rgp::problemFromLabel("DW-R4@0.01"), {1u}}});
            ASSERT_EQ(outcomes.size(), 1u);
            EXPECT_FALSE(outcomes[0].ok);
            EXPECT_EQ(outcomes[0].error.rfind("heuristic:", 0), 0u) << outcomes[0].error;
        }
    }
}  // namespace
