// The run clock and the budget deadline: the CPU clock counts the planner thread's CPU time only, may be read
// from another thread, and the deadline ends a run when that time, not the wall clock, reaches the budget.

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "gitstar/planner/bench/RunClock.h"
#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/problems/Problem.h"

namespace
{
    using namespace gitstar;
    using namespace std::chrono_literals;

    /** Keeps this thread on the CPU for at least `seconds` of its own CPU time. */
    void spinFor(const bench::RunClock &clock, double seconds)
    {
        volatile double sink = 0.0;
        while (clock.elapsed() < seconds)
        {
            for (int i = 0; i < 1000; ++i)
            {
                sink = sink + 1.0;
            }
        }
    }
}  // namespace

TEST(RunClock, NamesParseBothWays)
{
    EXPECT_EQ(bench::clockKindFromString("wall"), bench::ClockKind::Wall);
    EXPECT_EQ(bench::clockKindFromString("cpu"), bench::ClockKind::PlannerCpu);
    EXPECT_EQ(bench::toString(bench::ClockKind::PlannerCpu), "cpu");
    EXPECT_EQ(bench::toString(bench::ClockKind::Wall), "wall");
    try
    {
        bench::clockKindFromString("process");
        FAIL() << "an unknown clock name was accepted";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("'process'"), std::string::npos) << error.what();
    }
}

TEST(RunClock, CpuClockDoesNotCountSleeping)
{
    const bench::RunClock cpu(bench::ClockKind::PlannerCpu);
    const bench::RunClock wall(bench::ClockKind::Wall);
    std::this_thread::sleep_for(100ms);
    EXPECT_GE(wall.elapsed(), 0.1);
    EXPECT_GE(cpu.wallElapsed(), 0.1);
    // Sleeping costs microseconds of CPU; 20 ms leaves room for a slow machine.
    EXPECT_LT(cpu.elapsed(), 0.02);
}

TEST(RunClock, AnotherThreadReadsThePlannerThreadsTime)
{
    std::atomic<bool> started{false};
    std::atomic<bool> finish{false};
    const bench::RunClock *shared = nullptr;
    std::thread planner(
        [&]
        {
            const bench::RunClock clock(bench::ClockKind::PlannerCpu);
            shared = &clock;
            started = true;
            spinFor(clock, 0.05);
            while (!finish)
            {
                std::this_thread::sleep_for(1ms);
            }
        });
    while (!started)
    {
        std::this_thread::yield();
    }
    // This thread sleeps, so a clock counting the reader's own CPU time would stay near zero.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (shared->elapsed() < 0.05 && std::chrono::steady_clock::now() < deadline)
    {
        std::this_thread::sleep_for(5ms);
    }
    const double seen = shared->elapsed();
    finish = true;
    planner.join();
    EXPECT_GE(seen, 0.05);
    EXPECT_LT(seen, 1.0);
}

TEST(BudgetDeadline, CpuDeadlineIgnoresWaitingAndEndsOnCpuTime)
{
    const bench::RunClock clock(bench::ClockKind::PlannerCpu);
    bench::BudgetDeadline deadline(clock, 0.03);
    EXPECT_FALSE(deadline.reached());
    std::this_thread::sleep_for(100ms);
    // The wall clock passed the budget, the planner's CPU time did not.
    EXPECT_FALSE(deadline.reached());
    spinFor(clock, 0.03);
    EXPECT_TRUE(deadline.reached());
}

TEST(BudgetDeadline, WallDeadlineEndsOnWallTime)
{
    const bench::RunClock clock(bench::ClockKind::Wall);
    bench::BudgetDeadline deadline(clock, 0.03);
    EXPECT_FALSE(deadline.reached());
    std::this_thread::sleep_for(50ms);
    EXPECT_TRUE(deadline.reached());
}

TEST(Runner, CpuClockRunSpendsItsBudgetInPlannerCpuTime)
{
    problems::ProblemSpec spec;
    spec.name = "dividing_walls";
    spec.dimension = 4u;
    bench::RunRequest request;
    request.problem = problems::makeProblem(spec);
    request.planner = "eitstar";
    request.budget = 0.2;
    request.seed = 3u;
    request.clock = bench::ClockKind::PlannerCpu;
    const auto started = std::chrono::steady_clock::now();
    const bench::RunResult result = bench::Runner().run(request);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    ASSERT_TRUE(result.success) << result.statusText;
    // The run used its budget on the CPU clock (it never stops early with a cost threshold of 0), and the wall
    // clock took at least as long, since CPU time cannot outrun it.
    EXPECT_GE(result.totalTime, 0.2);
    EXPECT_LT(result.totalTime, 0.2 + 0.1);
    EXPECT_GE(wall, result.totalTime);
    EXPECT_LE(result.initialTime, result.totalTime);
}
