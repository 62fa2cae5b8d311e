#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace gitstar
{
    namespace bench
    {
        /** A solution cost observed at a time since the run started (seconds). */
        struct CostSample
        {
            double time;
            double cost;
        };

        /** What one measured run (problem, planner, budget, seed) produced. Times are seconds since the run's
            clock started, which is just before the planner is constructed. Infinity means "never". */
        struct RunResult
        {
            std::string problem;
            std::string planner;
            std::uint32_t seed{0u};
            double budget{0.0};

            /** An exact solution was observed before solve() returned. */
            bool success{false};
            double initialTime{std::numeric_limits<double>::infinity()};
            double initialCost{std::numeric_limits<double>::infinity()};
            double finalCost{std::numeric_limits<double>::infinity()};

            /** Every improvement of the best exact solution cost, in time order, strictly decreasing in cost. The
                first one is (initialTime, initialCost). */
            std::vector<CostSample> improvements;

            /** State validity checks made during the run (construction, setup and solve), counted by a wrapper
                around the problem's validity checker. The same unit for every planner. */
            std::uint64_t collisionChecks{0u};

            /** Counters the planner reports itself as progress properties, e.g. "state collision checks" or
                "edge collision checks" (BIT*, AIT*), read after solve(). Units differ between planners. */
            std::map<std::string, std::string> plannerCounters;

            /** Time spent constructing and setting up the planner; part of the budget. */
            double setupTime{0.0};
            /** Time from the start of the clock until solve() returned. */
            double totalTime{0.0};
            /** ompl::base::PlannerStatus::StatusType returned by solve(), as an integer and as text. */
            int status{0};
            std::string statusText;

            /** Best exact cost known at time t (infinity before the first solution). */
            double costAt(double t) const
            {
                double cost = std::numeric_limits<double>::infinity();
                for (const CostSample &sample : improvements)
                {
                    if (sample.time > t)
                    {
                        break;
                    }
                    cost = sample.cost;
                }
                return cost;
            }
        };

        /** All runs of one planner on one problem, in seed order. */
        struct PlannerRuns
        {
            std::string planner;
            std::vector<RunResult> runs;
        };
    }  // namespace bench
}  // namespace gitstar
