// The reward function of git-star.md §2.6, checked against hand-computed arithmetic, including the paper's
// Table "performance_results" example.

#include <gtest/gtest.h>

#include <limits>

#include "gitstar/planner/rgp/Reward.h"

namespace
{
    using namespace gitstar::rgp;

    constexpr double inf = std::numeric_limits<double>::infinity();

    PerformanceMetrics metrics(std::array<double, kMetricCount> values)
    {
        PerformanceMetrics m;
        m.values = values;
        m.runs = 100u;
        return m;
    }

    // The paper's example: EIT* and GIT*_psi over 100 runs on Random Rectangles.
    const PerformanceMetrics kPaperEit = metrics({0.19, inf, inf, 2.5, inf, inf, 2.5, inf, inf, 0.48});
    const PerformanceMetrics kPaperPsi = metrics({0.16, 0.39, inf, 2.34, 5.05, inf, 2.33, 3.53, inf, 0.72});

    TEST(RgpReward, PaperExampleMetricByMetric)
    {
        const RewardParameters parameters;  // delta 10, the paper's weights
        const ProblemScore score = scoreProblem(kPaperPsi, kPaperEit, parameters);
        // t_init min: 0.16 < 0.19, alpha = -0.03 / 0.19, better: -10 * (1 + 0.03 / 0.19).
        EXPECT_NEAR(score.base[0], -10.0 * (1.0 + 0.03 / 0.19), 1e-12);
        EXPECT_NEAR(score.base[0], -11.578947368421, 1e-9);
        // t_init med: only EIT*'s is infinite -> -2 delta.
        EXPECT_DOUBLE_EQ(score.base[1], -20.0);
        // t_init max: both infinite -> 0.
        EXPECT_DOUBLE_EQ(score.base[2], 0.0);
        // c_init min: alpha = -0.16 / 2.5 = -0.064 -> -10.64.
        EXPECT_NEAR(score.base[3], -10.64, 1e-12);
        EXPECT_DOUBLE_EQ(score.base[4], -20.0);
        EXPECT_DOUBLE_EQ(score.base[5], 0.0);
        // c_final min: alpha = -0.17 / 2.5 = -0.068 -> -10.68.
        EXPECT_NEAR(score.base[6], -10.68, 1e-12);
        EXPECT_DOUBLE_EQ(score.base[7], -20.0);
        EXPECT_DOUBLE_EQ(score.base[8], 0.0);
        // success: higher is better; alpha = 0.24 / 0.48 = 0.5 -> -10 * 1.5 = -15.
        EXPECT_NEAR(score.base[9], -15.0, 1e-12);
        // 24 points more success: over 15 -> bonus -2 delta.
        EXPECT_DOUBLE_EQ(score.bonus, -20.0);
    }

    TEST(RgpReward, PaperExampleProblemScoreAndFitness)
    {
        const RewardParameters parameters;
        const ProblemScore score = scoreProblem(kPaperPsi, kPaperEit, parameters);
        // Weighted sum, by hand:
        //   1.0 * -11.578947 + 3.5 * -20 + 0.5 * 0 + 1.0 * -10.64 + 2.5 * -20 + 1.0 * 0
        // + 1.0 * -10.68 + 2.5 * -20 + 1.0 * 0 + 3.0 * (-15 - 20)
        // = -11.578947 - 70 - 10.64 - 50 - 10.68 - 50 - 105 = -307.898947...
        const double expected = -(10.0 + 10.0 * 0.03 / 0.19) - 70.0 - 10.64 - 50.0 - 10.68 - 50.0 - 105.0;
        EXPECT_NEAR(score.total, expected, 1e-9);
        EXPECT_NEAR(score.total, -307.898947368421, 1e-9);
        // One problem: variance 0, so rho = 800 + s_theta + 0.5 * |psi|; with 21 nodes, 800 - 307.899 + 10.5.
        EXPECT_NEAR(fitness({score.total}, 21u, parameters), 800.0 + expected + 10.5, 1e-9);
    }

    TEST(RgpReward, BaseScoreRules)
    {
        const double delta = 10.0;
        EXPECT_DOUBLE_EQ(baseScore(Metric::InitialTimeMedian, 0.5, 0.5, delta), 0.0);
        EXPECT_DOUBLE_EQ(baseScore(Metric::InitialTimeMedian, inf, inf, delta), 0.0);
        EXPECT_DOUBLE_EQ(baseScore(Metric::InitialTimeMedian, inf, 0.5, delta), 20.0);
        EXPECT_DOUBLE_EQ(baseScore(Metric::InitialTimeMedian, 0.5, inf, delta), -20.0);
        // Worse by half: +10 * 1.5.
        EXPECT_DOUBLE_EQ(baseScore(Metric::FinalCostMedian, 1.5, 1.0, delta), 15.0);
        // Better by a quarter: -10 * 1.25.
        EXPECT_DOUBLE_EQ(baseScore(Metric::FinalCostMedian, 0.75, 1.0, delta), -12.5);
        // Success is better when higher.
        EXPECT_DOUBLE_EQ(baseScore(Metric::SuccessRate, 0.5, 1.0, delta), 15.0);
        EXPECT_DOUBLE_EQ(baseScore(Metric::SuccessRate, 1.0, 0.5, delta), -20.0);
        // A zero baseline with a non-zero candidate scores like the infinite case.
        EXPECT_DOUBLE_EQ(baseScore(Metric::SuccessRate, 0.3, 0.0, delta), -20.0);
        EXPECT_DOUBLE_EQ(baseScore(Metric::SuccessRate, 0.0, 0.0, delta), 0.0);
    }

    TEST(RgpReward, SuccessBonusThresholds)
    {
        const RewardParameters parameters;
        EXPECT_DOUBLE_EQ(successBonus(0.55, 0.50, parameters), 0.0);    // exactly 5 points: not over 5
        EXPECT_DOUBLE_EQ(successBonus(0.56, 0.50, parameters), -10.0);  // 6 points better
        EXPECT_DOUBLE_EQ(successBonus(0.65, 0.50, parameters), -10.0);  // exactly 15: not over 15
        EXPECT_DOUBLE_EQ(successBonus(0.66, 0.50, parameters), -20.0);
        EXPECT_DOUBLE_EQ(successBonus(0.44, 0.50, parameters), 10.0);  // 6 points worse
        EXPECT_DOUBLE_EQ(successBonus(0.20, 0.50, parameters), 20.0);
        EXPECT_DOUBLE_EQ(successBonus(0.50, 0.50, parameters), 0.0);
    }

    TEST(RgpReward, IdenticalMetricsScoreZeroAndFitnessCountsSize)
    {
        const RewardParameters parameters;
        const PerformanceMetrics same = metrics({0.1, 0.2, 0.3, 2.0, 2.5, 3.0, 1.5, 1.6, 1.7, 0.9});
        EXPECT_DOUBLE_EQ(scoreProblem(same, same, parameters).total, 0.0);
        // EIT*'s own key (13 nodes) measured against itself: 800 + 0.5 * 13.
        EXPECT_DOUBLE_EQ(fitness({0.0, 0.0}, 13u, parameters), 806.5);
    }

    TEST(RgpReward, MeanAndPopulationVariance)
    {
        const RewardParameters parameters;
        const ScoreMoments moments = scoreMoments({-100.0, 100.0, 30.0, -30.0});
        EXPECT_DOUBLE_EQ(moments.mean, 0.0);
        EXPECT_DOUBLE_EQ(moments.variance, (10000.0 + 10000.0 + 900.0 + 900.0) / 4.0);
        // 800 + mean 0 + 0.01 * 5450 + 0.5 * 4.
        EXPECT_DOUBLE_EQ(fitness({-100.0, 100.0, 30.0, -30.0}, 4u, parameters), 800.0 + 54.5 + 2.0);
    }

    TEST(RgpReward, EarlyStopAndPenalty)
    {
        const RewardParameters reward;
        const PenaltyParameters penalty;  // margin 100, floor 1000
        EXPECT_FALSE(shouldStopEarly(899.0, reward, penalty));
        EXPECT_FALSE(shouldStopEarly(900.0, reward, penalty));
        EXPECT_TRUE(shouldStopEarly(900.5, reward, penalty));
        EXPECT_DOUBLE_EQ(earlyStopPenalty(950.0, penalty), 1000.0);
        EXPECT_DOUBLE_EQ(earlyStopPenalty(1400.0, penalty), 1400.0);
    }
}  // namespace
