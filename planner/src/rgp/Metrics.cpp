#include "gitstar/planner/rgp/Metrics.h"

namespace gitstar
{
    namespace rgp
    {
        const char *metricName(Metric metric)
        {
            switch (metric)
            {
                case Metric::InitialTimeMin:
                    return "t_init_min";
                case Metric::InitialTimeMedian:
                    return "t_init_med";
                case Metric::InitialTimeMax:
                    return "t_init_max";
                case Metric::InitialCostMin:
                    return "c_init_min";
                case Metric::InitialCostMedian:
                    return "c_init_med";
                case Metric::InitialCostMax:
                    return "c_init_max";
                case Metric::FinalCostMin:
                    return "c_final_min";
                case Metric::FinalCostMedian:
                    return "c_final_med";
                case Metric::FinalCostMax:
                    return "c_final_max";
                case Metric::SuccessRate:
                    return "success";
            }
            return "unknown";
        }

        PerformanceMetrics PerformanceMetrics::fromSummary(const bench::PlannerSummary &summary)
        {
            PerformanceMetrics metrics;
            metrics[Metric::InitialTimeMin] = summary.initialTime.min;
            metrics[Metric::InitialTimeMedian] = summary.initialTime.median;
            metrics[Metric::InitialTimeMax] = summary.initialTime.max;
            metrics[Metric::InitialCostMin] = summary.initialCost.min;
            metrics[Metric::InitialCostMedian] = summary.initialCost.median;
            metrics[Metric::InitialCostMax] = summary.initialCost.max;
            metrics[Metric::FinalCostMin] = summary.finalCost.min;
            metrics[Metric::FinalCostMedian] = summary.finalCost.median;
            metrics[Metric::FinalCostMax] = summary.finalCost.max;
            metrics[Metric::SuccessRate] = summary.successRate;
            metrics.runs = summary.runs;
            return metrics;
        }

        PerformanceMetrics PerformanceMetrics::fromRuns(const std::vector<bench::RunResult> &runs)
        {
            return fromSummary(bench::summarise(runs.empty() ? std::string{} : runs.front().planner, runs));
        }
    }  // namespace rgp
}  // namespace gitstar
