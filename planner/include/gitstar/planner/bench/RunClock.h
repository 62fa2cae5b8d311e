#pragma once

#include <chrono>
#include <ctime>
#include <string>

namespace gitstar
{
    namespace bench
    {
        /** What a run's times count. */
        enum class ClockKind
        {
            /** Seconds on the steady clock: what a user waiting for a plan sees. */
            Wall,
            /** CPU seconds of the thread that runs the planner. On a shared or throttled machine (other jobs, a
                Kubernetes CPU limit) the wall clock also counts the time the planner waited for a core, which
                says nothing about the planner and makes training and benchmarks noisy. Our planners and OMPL's
                solve on the calling thread, so its CPU time is the planner's. */
            PlannerCpu,
        };

        /** "wall" or "cpu". */
        std::string toString(ClockKind kind);

        /** Parses "wall" or "cpu"; throws std::invalid_argument naming the accepted values otherwise. */
        ClockKind clockKindFromString(const std::string &text);

        /** A run's clock: seconds since construction. With ClockKind::PlannerCpu it counts the CPU time of the
            thread that constructed it, and any thread may read it (the solution monitor does). */
        class RunClock
        {
        public:
            explicit RunClock(ClockKind kind = ClockKind::Wall);

            ClockKind kind() const { return kind_; }

            /** Seconds since construction on this clock. */
            double elapsed() const;

            /** Wall-clock seconds since construction, whatever the kind. */
            double wallElapsed() const
            {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
            }

        private:
            double cpuSeconds() const;

            ClockKind kind_;
            std::chrono::steady_clock::time_point wallStart_;
            clockid_t cpuClock_{CLOCK_MONOTONIC};
            double cpuStart_{0.0};
        };

        /** True once a run on this clock has used its budget, in seconds. Cheap enough to call from a planner's
            termination condition at every iteration: with the CPU clock it asks the kernel only when the budget
            could have been spent, because a thread's CPU time never grows faster than the wall clock. Not
            thread-safe: one per planner thread. */
        class BudgetDeadline
        {
        public:
            BudgetDeadline(const RunClock &clock, double budget);

            bool reached();

        private:
            const RunClock &clock_;
            double budget_;
            /** Wall-clock seconds before which the budget cannot be spent. */
            double earliestWall_;
        };
    }  // namespace bench
}  // namespace gitstar
