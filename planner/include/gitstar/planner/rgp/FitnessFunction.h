#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/BaselineCache.h"
#include "gitstar/planner/rgp/Evaluation.h"
#include "gitstar/planner/rgp/Evaluator.h"
#include "gitstar/planner/rgp/FitnessCache.h"
#include "gitstar/planner/rgp/Reward.h"
#include "gitstar/planner/rgp/TrainingSet.h"

namespace gitstar
{
    namespace rgp
    {
        /** Where and how often heuristics are measured. */
        struct EvaluationContext
        {
            /** Names the context in cache keys and logs: "train", "validation", "finalist". */
            std::string name;
            std::vector<Segment> segments;
            /** One run per seed on every problem, for the candidates and the baseline alike. */
            std::vector<std::uint32_t> seeds;
            /** Whether the segmented early stop applies (it does for selection, not for reporting). */
            bool earlyStop{true};

            /** The key under which evaluations in this context are cached. */
            std::string cacheKey() const;
        };

        /** Consecutive seeds first, first + 1, ..., first + count - 1. */
        std::vector<std::uint32_t> seedRange(std::uint32_t first, std::size_t count);

        /** The reinforced fitness rho of heuristics: each is run on the context's problems, segment by segment,
            and scored against the baseline on the same problems and seeds. Work is batched: every segment of
            every heuristic still in the race is one call to the evaluator, and the results are reduced in input
            order, so parallel evaluation never changes a fitness. Duplicates (within a batch, or already in the
            cache) are evaluated once. */
        class FitnessFunction
        {
        public:
            struct Options
            {
                /** PlannerFactory name of the baseline. */
                std::string baselinePlanner{"eitstar"};
                /** PlannerFactory name that takes the candidate heuristic. */
                std::string candidatePlanner{"gitstar"};
                RewardParameters reward{};
                PenaltyParameters penalty{};
                /** What every run's budget and times count (gitstar-train --clock). */
                bench::ClockKind clock{bench::ClockKind::Wall};
            };

            FitnessFunction(Options options, Evaluator &evaluator, FitnessCache &cache, BaselineCache &baselines);

            /** One evaluation per heuristic, in input order. Throws std::runtime_error if the baseline itself
                cannot be evaluated on a problem (nothing could be scored). */
            std::vector<Evaluation> evaluate(const std::vector<heuristic::Heuristic> &heuristics,
                                             const EvaluationContext &context);

            /** The baseline's metrics on a problem, measured on first use. */
            PerformanceMetrics baseline(const ProblemEntry &problem, const std::vector<std::uint32_t> &seeds);

            /** Heuristics actually evaluated (cache misses) so far. */
            std::size_t evaluatedCount() const { return evaluatedCount_; }

            const Options &options() const { return options_; }

        private:
            /** Measures every baseline the context needs and does not have yet, in one batch. */
            void ensureBaselines(const EvaluationContext &context);

            Options options_;
            Evaluator &evaluator_;
            FitnessCache &cache_;
            BaselineCache &baselines_;
            std::size_t evaluatedCount_{0u};
        };
    }  // namespace rgp
}  // namespace gitstar
