// Aggregation and reporting on hand-made run results: failed runs count as infinity, as in the paper.

#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gitstar/planner/bench/Report.h"
#include "gitstar/planner/bench/Statistics.h"

namespace
{
    using namespace gitstar::bench;
    constexpr double inf = std::numeric_limits<double>::infinity();

    RunResult solved(double tInit, double cInit, double cFinal, std::uint64_t checks = 100u)
    {
        RunResult run;
        run.success = true;
        run.initialTime = tInit;
        run.initialCost = cInit;
        run.finalCost = cFinal;
        run.improvements = {{tInit, cInit}};
        if (cFinal < cInit)
        {
            run.improvements.push_back({tInit + 0.1, cFinal});
        }
        run.collisionChecks = checks;
        return run;
    }

    RunResult failed(std::uint64_t checks = 100u)
    {
        RunResult run;
        run.collisionChecks = checks;
        return run;
    }
}  // namespace

TEST(BenchStatistics, MedianCountsInfinityAndAveragesTheMiddlePair)
{
    EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
    EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_EQ(median({1.0, inf, inf}), inf);
    EXPECT_DOUBLE_EQ(median({1.0, 2.0, inf}), 2.0);
    EXPECT_EQ(median({1.0, 2.0, inf, inf}), inf);
    EXPECT_EQ(median({}), inf);
    const Quantiles q = quantiles({5.0, inf, 1.0});
    EXPECT_DOUBLE_EQ(q.min, 1.0);
    EXPECT_DOUBLE_EQ(q.median, 5.0);
    EXPECT_EQ(q.max, inf);
}

TEST(BenchStatistics, SummaryTreatsFailedRunsAsInfinity)
{
    const std::vector<RunResult> runs{solved(0.1, 3.0, 2.0, 10u), solved(0.3, 4.0, 2.5, 20u), failed(30u),
                                      solved(0.2, 5.0, 1.5, 40u), failed(50u)};
    const PlannerSummary summary = summarise("aitstar", runs);
    EXPECT_EQ(summary.planner, "aitstar");
    EXPECT_EQ(summary.runs, 5u);
    EXPECT_DOUBLE_EQ(summary.successRate, 0.6);
    EXPECT_DOUBLE_EQ(summary.initialTime.min, 0.1);
    EXPECT_DOUBLE_EQ(summary.initialTime.median, 0.3);
    EXPECT_EQ(summary.initialTime.max, inf);
    EXPECT_DOUBLE_EQ(summary.initialCost.median, 5.0);
    EXPECT_DOUBLE_EQ(summary.finalCost.min, 1.5);
    EXPECT_DOUBLE_EQ(summary.finalCost.median, 2.5);
    EXPECT_DOUBLE_EQ(summary.meanCollisionChecks, 30.0);

    // Mostly failures: the median itself is infinite.
    const PlannerSummary poor = summarise("bitstar", {failed(), solved(0.1, 2.0, 2.0), failed()});
    EXPECT_EQ(poor.initialTime.median, inf);
    EXPECT_EQ(poor.finalCost.median, inf);
    EXPECT_DOUBLE_EQ(poor.initialTime.min, 0.1);
}

TEST(BenchStatistics, CostOverTimeUsesTheLatestImprovement)
{
    const std::vector<RunResult> runs{solved(0.1, 3.0, 2.0), solved(0.3, 4.0, 4.0), failed()};
    EXPECT_EQ(runs[0].costAt(0.05), inf);
    EXPECT_DOUBLE_EQ(runs[0].costAt(0.1), 3.0);
    EXPECT_DOUBLE_EQ(runs[0].costAt(0.25), 2.0);
    const CostOverTime series = costOverTime(runs, {0.05, 0.15, 0.35});
    ASSERT_EQ(series.medianCost.size(), 3u);
    EXPECT_EQ(series.medianCost[0], inf);
    EXPECT_EQ(series.medianCost[1], inf);         // 3.0, inf, inf
    EXPECT_DOUBLE_EQ(series.medianCost[2], 4.0);  // 2.0, 4.0, inf
    EXPECT_DOUBLE_EQ(series.successRate[0], 0.0);
    EXPECT_NEAR(series.successRate[1], 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(series.successRate[2], 2.0 / 3.0, 1e-12);

    const std::vector<double> grid = uniformTimeGrid(1.0, 4u);
    ASSERT_EQ(grid.size(), 4u);
    EXPECT_DOUBLE_EQ(grid.front(), 0.25);
    EXPECT_DOUBLE_EQ(grid.back(), 1.0);
}

TEST(BenchStatistics, SpeedRatioIsAgainstTheBestInformedBaseline)
{
    BenchmarkReport report;
    report.problem = "dividing_walls";
    report.summaries = {summarise("eitstar", {solved(0.01, 2.0, 1.5)}), summarise("bitstar", {solved(0.08, 2, 2)}),
                        summarise("aitstar", {solved(0.04, 2, 2)}), summarise("rrtconnect", {failed()})};
    const auto ratio = initialTimeRatio(report, report.summaries[0]);
    ASSERT_TRUE(ratio.has_value());
    EXPECT_DOUBLE_EQ(*ratio, 0.25);
    EXPECT_EQ(*initialTimeRatio(report, report.summaries[3]), inf);

    BenchmarkReport withoutBaseline;
    withoutBaseline.summaries = {summarise("rrtconnect", {solved(0.01, 2.0, 2.0)})};
    EXPECT_FALSE(initialTimeRatio(withoutBaseline, withoutBaseline.summaries[0]).has_value());
}

TEST(BenchStatistics, JsonHasNullForInfinityAndCsvHasInf)
{
    BenchmarkReport report;
    report.problem = "goal_enclosure";
    report.label = "GE-R4";
    report.dimension = 4u;
    report.budget = 0.1;
    report.runs = 2u;
    report.resolution = 5e-6;
    report.seed = 1u;
    report.summaries = {summarise("aitstar", {solved(0.02, 1.7, 1.6, 10u), failed(30u)})};

    const nlohmann::json json = nlohmann::json::parse(formatJson(report));
    EXPECT_EQ(json["problem"], "goal_enclosure");
    EXPECT_EQ(json["dim"], 4);
    EXPECT_DOUBLE_EQ(json["time"].get<double>(), 0.1);
    EXPECT_EQ(json["runs"], 2);
    EXPECT_DOUBLE_EQ(json["resolution"].get<double>(), 5e-6);
    EXPECT_EQ(json["seed"], 1);
    ASSERT_EQ(json["results"].size(), 1u);
    const auto &result = json["results"][0];
    EXPECT_EQ(result["planner"], "aitstar");
    EXPECT_DOUBLE_EQ(result["success"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(result["t_init"]["min"].get<double>(), 0.02);
    EXPECT_TRUE(result["t_init"]["median"].is_null());
    EXPECT_TRUE(result["c_final"]["max"].is_null());
    EXPECT_DOUBLE_EQ(result["collision_checks"].get<double>(), 20.0);
    EXPECT_TRUE(result["t_init_ratio"].is_null());

    const std::string csv = formatCsv(report);
    EXPECT_NE(csv.find("t_init_min,t_init_median"), std::string::npos);
    EXPECT_NE(csv.find("aitstar,0.5,0.02,inf,inf"), std::string::npos) << csv;
    const std::string table = formatTable(report);
    EXPECT_NE(table.find("inf"), std::string::npos);
    EXPECT_NE(table.find("aitstar"), std::string::npos);
}
