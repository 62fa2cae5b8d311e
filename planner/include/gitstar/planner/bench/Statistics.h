#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gitstar/planner/bench/RunResult.h"

namespace gitstar
{
    namespace bench
    {
        /** Minimum, median and maximum of a sample that may contain +infinity (failed runs). */
        struct Quantiles
        {
            double min;
            double median;
            double max;
        };

        /** The median; for an even count the mean of the two middle values, which is +infinity if either is.
            Infinity for an empty sample. */
        double median(std::vector<double> values);

        /** Min, median and max; all +infinity for an empty sample. */
        Quantiles quantiles(const std::vector<double> &values);

        /** How one planner did over its runs on one problem. Failed runs count as +infinity in t_init, c_init and
            c_final, as the paper does. */
        struct PlannerSummary
        {
            std::string planner;
            std::size_t runs{0u};
            double successRate{0.0};
            Quantiles initialTime{};
            Quantiles initialCost{};
            Quantiles finalCost{};
            /** Mean of RunResult::collisionChecks over all runs. */
            double meanCollisionChecks{0.0};
        };

        PlannerSummary summarise(const std::string &planner, const std::vector<RunResult> &runs);

        /** Median cost and success rate at each time of a grid, for plots. */
        struct CostOverTime
        {
            std::vector<double> times;
            /** +infinity where fewer than half the runs had solved. */
            std::vector<double> medianCost;
            std::vector<double> successRate;
        };

        CostOverTime costOverTime(const std::vector<RunResult> &runs, const std::vector<double> &times);

        /** count equally spaced times from end / count to end. */
        std::vector<double> uniformTimeGrid(double end, std::size_t count);
    }  // namespace bench
}  // namespace gitstar
