#include "gitstar/planner/rgp/Reward.h"

#include <algorithm>
#include <cmath>

namespace gitstar
{
    namespace rgp
    {
        double baseScore(Metric metric, double psiValue, double eitValue, double delta)
        {
            const bool psiInfinite = std::isinf(psiValue);
            const bool eitInfinite = std::isinf(eitValue);
            if (psiValue == eitValue || (psiInfinite && eitInfinite))
            {
                return 0.0;
            }
            const bool psiBetter = higherIsBetter(metric) ? psiValue > eitValue : psiValue < eitValue;
            if (psiInfinite || eitInfinite || eitValue == 0.0)
            {
                return psiBetter ? -2.0 * delta : 2.0 * delta;
            }
            const double alpha = (psiValue - eitValue) / eitValue;
            return (psiBetter ? -delta : delta) * (1.0 + std::abs(alpha));
        }

        double successBonus(double psiSuccess, double eitSuccess, const RewardParameters &parameters)
        {
            constexpr double tolerance = 1e-9;
            const double points = 100.0 * (psiSuccess - eitSuccess);
            const double size = std::abs(points);
            double bonus = 0.0;
            if (size > parameters.doubleBonusPoints + tolerance)
            {
                bonus = 2.0 * parameters.delta;
            }
            else if (size > parameters.bonusPoints + tolerance)
            {
                bonus = parameters.delta;
            }
            return points > 0.0 ? -bonus : bonus;
        }

        ProblemScore scoreProblem(const PerformanceMetrics &psi, const PerformanceMetrics &eit,
                                  const RewardParameters &parameters)
        {
            ProblemScore score;
            for (const Metric metric : kAllMetrics)
            {
                const auto i = static_cast<std::size_t>(metric);
                score.base[i] = baseScore(metric, psi[metric], eit[metric], parameters.delta);
                const double bonus =
                    metric == Metric::SuccessRate ? successBonus(psi[metric], eit[metric], parameters) : 0.0;
                if (metric == Metric::SuccessRate)
                {
                    score.bonus = bonus;
                }
                score.total += (score.base[i] + bonus) * parameters.weights[i];
            }
            return score;
        }

        ScoreMoments scoreMoments(const std::vector<double> &problemScores)
        {
            ScoreMoments moments;
            if (problemScores.empty())
            {
                return moments;
            }
            const auto count = static_cast<double>(problemScores.size());
            for (const double score : problemScores)
            {
                moments.mean += score;
            }
            moments.mean /= count;
            for (const double score : problemScores)
            {
                moments.variance += (score - moments.mean) * (score - moments.mean);
            }
            moments.variance /= count;
            return moments;
        }

        double fitness(const std::vector<double> &problemScores, std::size_t nodeCount,
                       const RewardParameters &parameters)
        {
            const ScoreMoments moments = scoreMoments(problemScores);
            return parameters.initialScore + moments.mean + parameters.c1 * moments.variance +
                   parameters.c2 * static_cast<double>(nodeCount);
        }

        bool shouldStopEarly(double runningFitness, const RewardParameters &reward, const PenaltyParameters &penalty)
        {
            return runningFitness > reward.initialScore + penalty.margin;
        }

        double earlyStopPenalty(double runningFitness, const PenaltyParameters &penalty)
        {
            return std::max(penalty.penaltyFloor, runningFitness);
        }
    }  // namespace rgp
}  // namespace gitstar
