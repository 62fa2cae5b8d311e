#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "gitstar/planner/rgp/Metrics.h"

namespace gitstar
{
    namespace rgp
    {
        /** The paper's reward function as git-star.md §2.6 settles it. Defaults are the paper's. */
        struct RewardParameters
        {
            /** The initial score: EIT* itself scores about this much. */
            double initialScore{800.0};
            /** Weights of the ten metrics in Metric order. */
            std::array<double, kMetricCount> weights{1.0, 3.5, 0.5, 1.0, 2.5, 1.0, 1.0, 2.5, 1.0, 3.0};
            double delta{10.0};
            /** Coefficient of the variance of the problem scores. */
            double c1{0.01};
            /** Coefficient of the node count |psi|. */
            double c2{0.5};
            /** Success-rate differences (in percentage points) above which the bonus is delta, and 2 delta. */
            double bonusPoints{5.0};
            double doubleBonusPoints{15.0};
        };

        /** s_base of one metric: 0 if the values are equal or both infinite; +-2 delta if only one is infinite
            (-2 delta when EIT*'s is); otherwise (better ? -delta : +delta) * (1 + |alpha|) with
            alpha = (psi - eit) / eit. "Better" is lower, except for the success rate.
            Product decision where the paper is silent: a zero EIT* value with a non-zero psi value (alpha would
            be infinite; in practice a success rate of 0) scores like the infinite case, +-2 delta. */
        double baseScore(Metric metric, double psiValue, double eitValue, double delta);

        /** The success bonus: 0 up to bonusPoints of difference, -+delta above it up to doubleBonusPoints, -+2 delta
            beyond; negative when psi succeeds more often. Rates are fractions; the difference is compared in
            percentage points with a 1e-9 tolerance, so that 0.55 - 0.50 counts as 5 points, not more. */
        double successBonus(double psiSuccess, double eitSuccess, const RewardParameters &parameters);

        /** The score of psi on one problem, with its parts for reports. */
        struct ProblemScore
        {
            std::array<double, kMetricCount> base{};
            /** The success bonus (added to the success metric's base score before weighting). */
            double bonus{0.0};
            /** s_theta = sum_i (s_base_i + s_bonus_i) * w_i. */
            double total{0.0};
        };

        ProblemScore scoreProblem(const PerformanceMetrics &psi, const PerformanceMetrics &eit,
                                  const RewardParameters &parameters);

        /** Mean and population variance (divided by the count) of problem scores; both 0 for none. */
        struct ScoreMoments
        {
            double mean{0.0};
            double variance{0.0};
        };

        ScoreMoments scoreMoments(const std::vector<double> &problemScores);

        /** rho_psi = initialScore + mean_theta s_theta + c1 * var_theta s_theta + c2 * |psi|. Lower is better. */
        double fitness(const std::vector<double> &problemScores, std::size_t nodeCount,
                       const RewardParameters &parameters);

        /** Segmented early termination and the penalties that replace a fitness. */
        struct PenaltyParameters
        {
            /** After a segment, evaluation stops if the running fitness exceeds initialScore + margin. */
            double margin{100.0};
            /** L_psi = max(penaltyFloor, running fitness): a stopped individual ranks below every individual
                whose full fitness is under the floor, and never above what it had already earned. */
            double penaltyFloor{1000.0};
            /** The fitness of a heuristic whose evaluation failed (an exception, a crash on a server). */
            double failurePenalty{2000.0};
        };

        /** True if a running fitness is so much worse than the baseline that the remaining segments are skipped. */
        bool shouldStopEarly(double runningFitness, const RewardParameters &reward, const PenaltyParameters &penalty);

        /** L_psi for an individual stopped with the given running fitness. */
        double earlyStopPenalty(double runningFitness, const PenaltyParameters &penalty);
    }  // namespace rgp
}  // namespace gitstar
