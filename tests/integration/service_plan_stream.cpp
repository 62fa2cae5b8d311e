// Streaming plans through the real gitstar-server: improvements, FINAL, cancel, deadline.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "gitstar/planner/problems/Problem.h"
#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    /** The path is a valid solution of the problem: starts at its start, ends in its goal, every motion is valid. */
    void expectValidSolution(const v1::Path &path, const std::string &problem, unsigned int dimension)
    {
        problems::ProblemSpec spec;
        spec.name = problem;
        spec.dimension = dimension;
        auto setup = problems::makeProblem(spec)->makeSetup();
        const auto &si = setup->getSpaceInformation();
        const auto &space = si->getStateSpace();
        ASSERT_GE(path.waypoints_size(), 2);
        ASSERT_EQ(path.joint_names_size(), static_cast<int>(space->getDimension()));
        std::vector<ompl::base::ScopedState<>> states;
        for (const auto &waypoint : path.waypoints())
        {
            ASSERT_EQ(waypoint.positions_size(), static_cast<int>(space->getDimension()));
            ompl::base::ScopedState<> state(space);
            space->copyFromReals(state.get(),
                                 std::vector<double>(waypoint.positions().begin(), waypoint.positions().end()));
            states.push_back(state);
        }
        EXPECT_LT(si->distance(states.front().get(), setup->getProblemDefinition()->getStartState(0)), 1e-9);
        EXPECT_TRUE(setup->getProblemDefinition()->getGoal()->isSatisfied(states.back().get()));
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(states[i].get(), states[i + 1].get())) << "motion " << i << " is invalid";
        }
    }

    /** Seconds the request waited on the server before planning started. */
    double queueWait(const v1::PlanUpdate &update)
    {
        return 1e-9 * static_cast<double>(update.timing().planning_started_unix_nanos() -
                                          update.timing().received_unix_nanos());
    }
}  // namespace

class ServicePlanStream : public ::testing::TestWithParam<std::string>
{
};

TEST_P(ServicePlanStream, DividingWallsStreamsDecreasingCostsAndAValidFinal)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    std::vector<v1::PlanUpdate> updates;
    auto request = problemRequest("dividing_walls", 4, 1.0, GetParam());
    request.set_request_id("dw-r4");
    auto status = server.client().plan(request, updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_GE(updates.size(), 2u);
    const auto &final = updates.back();
    EXPECT_EQ(final.kind(), v1::FINAL);
    EXPECT_EQ(final.code(), v1::SUCCESS) << final.message();
    EXPECT_EQ(final.request_id(), "dw-r4");
    double previous = std::numeric_limits<double>::infinity();
    std::uint64_t previousSequence = 0;
    std::size_t improved = 0;
    for (std::size_t i = 0; i + 1 < updates.size(); ++i)
    {
        EXPECT_EQ(updates[i].kind(), v1::IMPROVED);
        EXPECT_LT(updates[i].cost(), previous);
        EXPECT_GT(updates[i].sequence(), previousSequence);
        previous = updates[i].cost();
        previousSequence = updates[i].sequence();
        ++improved;
    }
    EXPECT_GE(improved, 1u);
    EXPECT_LE(final.cost(), previous + 1e-9);
    EXPECT_GT(final.statistics().collision_checks(), 0u);
    expectValidSolution(final.path(), "dividing_walls", 4);
}

INSTANTIATE_TEST_SUITE_P(Planners, ServicePlanStream, ::testing::Values("", "rrtstar"),
                         [](const auto &info) { return info.param.empty() ? std::string("default") : info.param; });

TEST(ServicePlanStreamAnytime, AnytimePlannerStreamsSeveralImprovements)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    std::vector<v1::PlanUpdate> updates;
    auto status = server.client().plan(problemRequest("dividing_walls", 4, 1.0, "rrtstar"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    // At least two IMPROVED updates before the FINAL one.
    EXPECT_GE(updates.size(), 3u);
}

TEST(ServicePlanStreamCancel, CancelMidPlanFreesTheWorker)
{
    ServerProcess server({"--workers", "1", "--queue-depth", "1"});
    ASSERT_TRUE(server.started());
    std::size_t seen = 0;
    const auto started = std::chrono::steady_clock::now();
    auto status = server.client().plan(problemRequest("dividing_walls", 4, 30.0, "rrtstar"),
                                       [&](const v1::PlanUpdate &) { return ++seen < 1; });
    EXPECT_EQ(status.error_code(), grpc::StatusCode::CANCELLED);
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(20));

    std::vector<v1::PlanUpdate> updates;
    status = server.client().plan(problemRequest("dividing_walls", 4, 0.3, "rrtconnect"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    // The worker was free again: the next plan did not wait for the cancelled one's 30 s budget. (The 100 ms
    // goal is measured in docs/benchmarks-service.md; here only a generous bound for a loaded machine.)
    EXPECT_LT(queueWait(updates.back()), 2.0);
}

TEST(ServicePlanStreamCancel, ClientDeadlineEndsTheCallAndFreesTheWorker)
{
    ServerProcess server({"--workers", "1", "--queue-depth", "1"});
    ASSERT_TRUE(server.started());
    Client::PlanOptions options;
    options.deadlineSeconds = 0.5;
    std::vector<v1::PlanUpdate> updates;
    const auto started = std::chrono::steady_clock::now();
    auto status = server.client().plan(problemRequest("dividing_walls", 4, 30.0, "rrtstar"), updates, options);
    // The server stops planning 5 ms before a client deadline so that the best path can still arrive (see
    // PlanningService): on an idle machine the call ends OK with a FINAL just before the deadline; when the
    // machine is slow the deadline wins and gRPC reports DEADLINE_EXCEEDED. Either way the call ends at the
    // deadline, not after the 30 s budget.
    if (status.ok())
    {
        ASSERT_FALSE(updates.empty());
        EXPECT_EQ(updates.back().kind(), v1::FINAL);
    }
    else
    {
        EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << status.error_message();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));

    updates.clear();
    status = server.client().plan(problemRequest("dividing_walls", 4, 0.3, "rrtconnect"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_LT(queueWait(updates.back()), 2.0);
}

TEST(ServicePlanStreamCancel, KilledClientProcessLeavesTheServerHealthy)
{
    ServerProcess server({"--workers", "1", "--queue-depth", "1"});
    ASSERT_TRUE(server.started());
    for (int round = 0; round < 3; ++round)
    {
        ChildProcess cli(
            {std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar", "--server", server.address(), "plan", "--problem",
             "dividing_walls", "--dim", "4", "--time", "20", "--planner", "rrtstar", "--format", "json"},
            "/dev/null");
        const std::string first = cli.readLine(30.0);
        EXPECT_NE(first.find("\"kind\":\"IMPROVED\""), std::string::npos) << first;
        cli.kill(SIGKILL);
        EXPECT_EQ(cli.wait(10.0), 128 + SIGKILL);
    }
    std::vector<v1::PlanUpdate> updates;
    auto status = server.client().plan(problemRequest("dividing_walls", 4, 0.3, "rrtconnect"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_LT(queueWait(updates.back()), 2.0);
    EXPECT_TRUE(server.process().running());
    grpc::health::v1::HealthCheckResponse::ServingStatus serving{};
    ASSERT_TRUE(server.client().health(serving).ok());
    EXPECT_EQ(serving, grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST(ServicePlanStreamInterval, MinimumIntervalSpacesImprovements)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    auto request = problemRequest("dividing_walls", 4, 1.0, "rrtstar");
    request.set_min_update_interval(0.2);
    std::vector<v1::PlanUpdate> updates;
    ASSERT_TRUE(server.client().plan(request, updates).ok());
    ASSERT_GE(updates.size(), 2u);
    // 1 s at one improvement per 0.2 s: at most 6 IMPROVED updates (plus slack for the first one).
    EXPECT_LE(updates.size() - 1, 7u);
    for (std::size_t i = 1; i + 1 < updates.size(); ++i)
    {
        const double gap = 1e-9 * static_cast<double>(updates[i].timing().sent_unix_nanos() -
                                                      updates[i - 1].timing().sent_unix_nanos());
        EXPECT_GE(gap, 0.19);
    }
}
