#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "gitstar/planner/bench/RunResult.h"
#include "gitstar/planner/bench/Statistics.h"

namespace gitstar
{
    namespace rgp
    {
        /** The ten metrics the reward compares (the paper's Table "performance_results"), in its column order. */
        enum class Metric : std::size_t
        {
            InitialTimeMin,
            InitialTimeMedian,
            InitialTimeMax,
            InitialCostMin,
            InitialCostMedian,
            InitialCostMax,
            FinalCostMin,
            FinalCostMedian,
            FinalCostMax,
            SuccessRate,
        };

        constexpr std::size_t kMetricCount = 10u;

        /** All metrics in column order. */
        constexpr std::array<Metric, kMetricCount> kAllMetrics{
            Metric::InitialTimeMin,    Metric::InitialTimeMedian, Metric::InitialTimeMax, Metric::InitialCostMin,
            Metric::InitialCostMedian, Metric::InitialCostMax,    Metric::FinalCostMin,   Metric::FinalCostMedian,
            Metric::FinalCostMax,      Metric::SuccessRate};

        /** Short name used in files, e.g. "t_init_med" or "success". */
        const char *metricName(Metric metric);

        /** Lower is better for times and costs; only the success rate is better when higher. */
        constexpr bool higherIsBetter(Metric metric)
        {
            return metric == Metric::SuccessRate;
        }

        /** The ten metrics of one planner over R runs on one problem. Failed runs count as +infinity in the
            times and costs; the success rate is a fraction in [0, 1]. */
        struct PerformanceMetrics
        {
            std::array<double, kMetricCount> values{};
            /** Number of runs the metrics summarise. */
            std::size_t runs{0u};

            double &operator[](Metric metric) { return values[static_cast<std::size_t>(metric)]; }

            double operator[](Metric metric) const { return values[static_cast<std::size_t>(metric)]; }

            static PerformanceMetrics fromSummary(const bench::PlannerSummary &summary);

            /** Summarises runs with bench::summarise(). */
            static PerformanceMetrics fromRuns(const std::vector<bench::RunResult> &runs);

            friend bool operator==(const PerformanceMetrics &a, const PerformanceMetrics &b)
            {
                return a.values == b.values && a.runs == b.runs;
            }
        };
    }  // namespace rgp
}  // namespace gitstar
