#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/bench/RunClock.h"
#include "gitstar/planner/bench/Statistics.h"

namespace gitstar
{
    namespace bench
    {
        /** The planners whose best median t_init is the reference for speed ratios. */
        std::vector<std::string> speedReferencePlanners();

        /** What a benchmark invocation measured: its settings and one summary per planner. */
        struct BenchmarkReport
        {
            std::string problem;
            std::string label;
            unsigned int dimension{0u};
            double budget{0.0};
            /** What the budget and the times count. */
            ClockKind clock{ClockKind::Wall};
            unsigned int runs{0u};
            double resolution{0.0};
            std::uint32_t seed{0u};
            unsigned int instance{1u};
            std::vector<PlannerSummary> summaries;
        };

        /** The planner's median t_init divided by the best median t_init of the speedReferencePlanners() that ran.
            Empty if none of them ran or none of them ever solved. */
        std::optional<double> initialTimeRatio(const BenchmarkReport &report, const PlannerSummary &summary);

        /** A human-readable table; infinity is "inf". */
        std::string formatTable(const BenchmarkReport &report);

        /** CSV with a header line, one row per planner; infinity is "inf", a missing ratio is empty. */
        std::string formatCsv(const BenchmarkReport &report);

        /** One JSON object: {"problem", "label", "dim", "time", "runs", "resolution", "seed", "instance",
            "results": [{"planner", "success", "t_init": {"min", "median", "max"}, "c_init", "c_final",
            "collision_checks", "t_init_ratio"}]}, with null for infinity (and for a missing ratio). */
        std::string formatJson(const BenchmarkReport &report);
    }  // namespace bench
}  // namespace gitstar
