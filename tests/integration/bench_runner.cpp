// The PDT-style runner on real planners and problems. Budgets are generous and assertions avoid timing
// thresholds other than the budget itself, so the test holds on a loaded machine.

#include <cmath>

#include <gtest/gtest.h>

#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/problems/Problem.h"

namespace
{
    using namespace gitstar;

    bench::RunResult runOnce(const std::string &planner, double budget, std::uint32_t seed,
                             const std::string &problem = "dividing_walls")
    {
        problems::ProblemSpec spec;
        spec.name = problem;
        spec.dimension = 4u;
        bench::RunRequest request;
        request.problem = problems::makeProblem(spec);
        request.planner = planner;
        request.budget = budget;
        request.seed = seed;
        return bench::Runner().run(request);
    }
}  // namespace

TEST(BenchRunner, RrtConnectSolvesDividingWallsWithinTheBudget)
{
    const bench::RunResult result = runOnce("rrtconnect", 0.5, 1u);
    ASSERT_TRUE(result.success) << result.statusText;
    EXPECT_TRUE(std::isfinite(result.initialTime));
    EXPECT_GT(result.initialTime, 0.0);
    EXPECT_LE(result.initialTime, 0.5);
    EXPECT_LE(result.initialTime, result.totalTime);
    EXPECT_TRUE(std::isfinite(result.initialCost));
    EXPECT_LE(result.finalCost, result.initialCost);
    // Start to goal is at least the straight-line distance.
    EXPECT_GE(result.initialCost, 0.9 - 1e-9);
    EXPECT_GT(result.collisionChecks, 0u);
    EXPECT_EQ(result.planner, "rrtconnect");
    EXPECT_EQ(result.problem, "DW-R4");
}

TEST(BenchRunner, SameSeedSameRrtConnectPath)
{
    // RRT-Connect stops at its first solution, so its whole course, including the check count, is a function of
    // the seed.
    const bench::RunResult first = runOnce("rrtconnect", 5.0, 7u);
    const bench::RunResult second = runOnce("rrtconnect", 5.0, 7u);
    const bench::RunResult other = runOnce("rrtconnect", 5.0, 8u);
    ASSERT_TRUE(first.success && second.success && other.success);
    EXPECT_DOUBLE_EQ(first.initialCost, second.initialCost);
    EXPECT_EQ(first.collisionChecks, second.collisionChecks);
    EXPECT_NE(first.initialCost, other.initialCost);
}

TEST(BenchRunner, AnytimePlannerImprovementsAreMonotoneAndWithinTheRun)
{
    // AIT* in OMPL 1.5.2 never calls the intermediate-solution callback: the monitor must see it anyway.
    const bench::RunResult result = runOnce("aitstar", 0.5, 3u);
    ASSERT_TRUE(result.success) << result.statusText;
    ASSERT_FALSE(result.improvements.empty());
    for (std::size_t i = 1u; i < result.improvements.size(); ++i)
    {
        EXPECT_GE(result.improvements[i].time, result.improvements[i - 1u].time);
        EXPECT_LT(result.improvements[i].cost, result.improvements[i - 1u].cost);
    }
    EXPECT_DOUBLE_EQ(result.initialCost, result.improvements.front().cost);
    EXPECT_DOUBLE_EQ(result.finalCost, result.improvements.back().cost);
    EXPECT_LE(result.improvements.back().time, result.totalTime);
    // Anytime planners use the whole budget when the threshold can never be met.
    EXPECT_GE(result.totalTime, 0.5);
    EXPECT_GE(result.setupTime, 0.0);
    EXPECT_LT(result.setupTime, result.totalTime);
}

TEST(BenchRunner, BitStarIsObservedBeforeItReturns)
{
    const bench::RunResult result = runOnce("bitstar", 1.0, 2u);
    ASSERT_TRUE(result.success) << result.statusText;
    // The first solution is seen while BIT* runs, not only when solve() hands it back at the end.
    EXPECT_LT(result.initialTime, result.totalTime);
    EXPECT_LE(result.finalCost, result.initialCost);
    EXPECT_FALSE(result.plannerCounters.empty());
}

TEST(BenchRunner, RejectsBadRequests)
{
    problems::ProblemSpec spec;
    bench::RunRequest request;
    request.problem = problems::makeProblem(spec);
    request.planner = "nonesuch";
    EXPECT_THROW(bench::Runner().run(request), std::invalid_argument);
    request.planner = "rrtconnect";
    request.budget = -1.0;
    EXPECT_THROW(bench::Runner().run(request), std::invalid_argument);
}

TEST(BenchRunner, CancelEndsTheRunEarly)
{
    problems::ProblemSpec spec;
    bench::RunRequest request;
    request.problem = problems::makeProblem(spec);
    request.planner = "rrtstar";
    request.budget = 60.0;
    request.cancelled = [] { return true; };
    const bench::RunResult result = bench::Runner().run(request);
    EXPECT_LT(result.totalTime, 30.0);
}
