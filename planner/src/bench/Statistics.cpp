#include "gitstar/planner/bench/Statistics.h"

#include <algorithm>
#include <limits>

namespace gitstar
{
    namespace bench
    {
        namespace
        {
            constexpr double infinity = std::numeric_limits<double>::infinity();
        }

        double median(std::vector<double> values)
        {
            if (values.empty())
            {
                return infinity;
            }
            std::sort(values.begin(), values.end());
            const std::size_t middle = values.size() / 2u;
            if (values.size() % 2u == 1u)
            {
                return values[middle];
            }
            return 0.5 * (values[middle - 1u] + values[middle]);
        }

        Quantiles quantiles(const std::vector<double> &values)
        {
            if (values.empty())
            {
                return {infinity, infinity, infinity};
            }
            const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
            return {*lowest, median(values), *highest};
        }

        PlannerSummary summarise(const std::string &planner, const std::vector<RunResult> &runs)
        {
            PlannerSummary summary;
            summary.planner = planner;
            summary.runs = runs.size();
            std::vector<double> initialTimes;
            std::vector<double> initialCosts;
            std::vector<double> finalCosts;
            double successes = 0.0;
            double checks = 0.0;
            for (const RunResult &run : runs)
            {
                successes += run.success ? 1.0 : 0.0;
                checks += static_cast<double>(run.collisionChecks);
                initialTimes.push_back(run.success ? run.initialTime : infinity);
                initialCosts.push_back(run.success ? run.initialCost : infinity);
                finalCosts.push_back(run.success ? run.finalCost : infinity);
            }
            if (!runs.empty())
            {
                summary.successRate = successes / static_cast<double>(runs.size());
                summary.meanCollisionChecks = checks / static_cast<double>(runs.size());
            }
            summary.initialTime = quantiles(initialTimes);
            summary.initialCost = quantiles(initialCosts);
            summary.finalCost = quantiles(finalCosts);
            return summary;
        }

        CostOverTime costOverTime(const std::vector<RunResult> &runs, const std::vector<double> &times)
        {
            CostOverTime series;
            series.times = times;
            for (const double time : times)
            {
                std::vector<double> costs;
                double solved = 0.0;
                for (const RunResult &run : runs)
                {
                    const double cost = run.costAt(time);
                    costs.push_back(cost);
                    solved += cost < infinity ? 1.0 : 0.0;
                }
                series.medianCost.push_back(median(costs));
                series.successRate.push_back(runs.empty() ? 0.0 : solved / static_cast<double>(runs.size()));
            }
            return series;
        }

        std::vector<double> uniformTimeGrid(double end, std::size_t count)
        {
            std::vector<double> times;
            for (std::size_t i = 1u; i <= count; ++i)
            {
                times.push_back(end * static_cast<double>(i) / static_cast<double>(count));
            }
            return times;
        }
    }  // namespace bench
}  // namespace gitstar
