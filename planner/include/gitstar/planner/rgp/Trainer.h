#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/BaselineCache.h"
#include "gitstar/planner/rgp/Evaluator.h"
#include "gitstar/planner/rgp/FitnessCache.h"
#include "gitstar/planner/rgp/FitnessFunction.h"
#include "gitstar/planner/rgp/HallOfFame.h"
#include "gitstar/planner/rgp/Individual.h"
#include "gitstar/planner/rgp/Initialisation.h"
#include "gitstar/planner/rgp/PrimitiveSet.h"
#include "gitstar/planner/rgp/Random.h"
#include "gitstar/planner/rgp/TrainingSet.h"
#include "gitstar/planner/rgp/Variation.h"

namespace gitstar
{
    namespace rgp
    {
        /** Everything that determines a training run. Defaults follow the paper's Table "params" where it
            gives a value, with the sizes cut to what one machine can afford. */
        struct TrainerOptions
        {
            std::size_t population{64u};
            std::size_t generations{15u};
            std::uint64_t seed{1u};
            std::size_t tournamentSize{5u};
            double crossoverProbability{0.8};
            double mutationProbability{0.1};
            /** The best this-many distinct individuals are copied unchanged into the next generation. */
            std::size_t eliteCount{1u};
            /** Simplify offspring (constant folding, x - x -> 0, ...) before they are evaluated. */
            bool simplifyOffspring{true};
            /** Offspring that duplicate a member already in the new population are bred again, up to this many
                times, before a duplicate is accepted: without it a population collapses onto copies of one
                small heuristic within a few generations (a duplicate costs nothing thanks to the cache, but
                occupies a slot that could explore). 1 accepts every child. */
            std::size_t uniqueOffspringAttempts{10u};
            /** Built-in heuristics placed in the first generation ("eit", "paper"). */
            std::vector<std::string> seedHeuristics{"eit", "paper"};

            /** Runs per problem; generations before earlyGenerations use earlyRuns instead (cheap screening). */
            std::size_t runs{5u};
            std::size_t earlyRuns{0u};
            std::size_t earlyGenerations{0u};
            /** Training runs use seeds trainingSeedBase, trainingSeedBase + 1, ...; validation has its own range,
                so a heuristic is never validated on the very runs it was selected on. */
            std::uint32_t trainingSeedBase{1u};
            std::uint32_t validationSeedBase{100001u};

            /** How many of each generation's best distinct individuals are validated (validation is reporting
                only; it never influences selection). 0 switches validation off. */
            std::size_t validationCount{3u};
            /** At the end, the best finalistCount hall-of-fame members are re-evaluated with finalistRuns runs,
                and the best of them is the result. */
            std::size_t finalistCount{3u};
            std::size_t finalistRuns{10u};
            std::size_t hallOfFameSize{10u};

            /** Stop starting generations once this many seconds have passed (0: no limit). */
            double wallClockBudget{0.0};

            InitialisationOptions initialisation{};
            VariationOptions variation{};
            FitnessFunction::Options fitness{};

            /** Runs per problem in generation g. */
            std::size_t runsFor(std::size_t generation) const
            {
                return generation < earlyGenerations && earlyRuns > 0u ? earlyRuns : runs;
            }
        };

        /** One line of the fitness log. NaN marks "not measured" (validation switched off). */
        struct GenerationStats
        {
            std::size_t generation{0u};
            std::size_t runs{0u};
            double trainMin{0.0};
            double trainMean{0.0};
            double trainMax{0.0};
            double validationMin{0.0};
            double validationMean{0.0};
            double validationMax{0.0};
            /** Heuristics evaluated (cache misses) in this generation, training and validation together. */
            std::size_t evaluated{0u};
            std::size_t stoppedEarly{0u};
            std::size_t failed{0u};
            /** Wall-clock seconds the generation took. */
            double seconds{0.0};
            std::string best;
        };

        /** Everything a checkpoint holds: with it, a run continues exactly where it stopped. */
        struct TrainerState
        {
            /** Index of the last generation whose population is evaluated (so the next one is bred from it). */
            std::size_t generation{0u};
            std::string randomState;
            std::vector<Individual> population;
            std::vector<GenerationStats> history;
            HallOfFame hallOfFame;
            FitnessCache cache;
            BaselineCache baselines;
        };

        /** A reference heuristic measured beside the winner. */
        struct ReferenceResult
        {
            std::string name;
            std::string heuristic;
            Evaluation training;
            std::optional<Evaluation> validation;
        };

        /** What a run found. */
        struct TrainingResult
        {
            heuristic::Heuristic best{std::vector<heuristic::Expression>{heuristic::Expression()}};
            std::string origin;
            /** Fitness of the best in the finalist evaluation (finalistRuns runs, training problems). */
            Evaluation finalist;
            /** The best on the validation problems, with finalistRuns runs. */
            std::optional<Evaluation> validation;
            /** The finalists, in the order they were ranked. */
            std::vector<ReferenceResult> finalists;
            /** The seed heuristics measured the same way, for comparison. */
            std::vector<ReferenceResult> references;
            std::size_t generationsCompleted{0u};
            bool stoppedByBudget{false};
        };

        /** Reinforced genetic programming (the paper's Alg. "RGP"): evolves G-heuristics whose GIT* beats the
            baseline under the reinforced fitness. All randomness comes from one seeded generator, and evaluation
            results are reduced in population order, so a fixed seed and fixed evaluation results give an identical
            run, and resuming a checkpoint continues it bit-for-bit. */
        class Trainer
        {
        public:
            /** Called after every generation (progress lines, checkpoints). */
            using GenerationCallback = std::function<void(const GenerationStats &, const TrainerState &)>;

            Trainer(TrainerOptions options, TrainingSet trainingSet, Evaluator &evaluator,
                    PrimitiveSet primitives = PrimitiveSet());

            void onGeneration(GenerationCallback callback) { onGeneration_ = std::move(callback); }

            /** Continues from a checkpointed state instead of starting afresh. */
            void resume(TrainerState state);

            /** Trains until options.generations generations are evaluated or the wall-clock budget is spent, then
                picks the winner among the finalists. */
            TrainingResult run();

            const TrainerState &state() const { return state_; }

            const TrainerOptions &options() const { return options_; }

            const TrainingSet &trainingSet() const { return trainingSet_; }

        private:
            EvaluationContext trainingContext(std::size_t runs) const;
            EvaluationContext validationContext(std::size_t runs) const;

            /** The initial population: seeds first, then ramped half-and-half. */
            std::vector<Individual> initialPopulation();

            /** The next population: elites, then offspring of tournament-selected parents. */
            std::vector<Individual> breed(const std::vector<Individual> &parents);

            /** One child of two tournament-selected parents: crossover with p_c, mutation with p_m, then the
                optional simplification. */
            Individual offspring(const std::vector<Individual> &parents, const std::vector<double> &fitness);

            /** Evaluates, validates, logs and reports generation `generation` of state_.population. */
            void evaluateGeneration(std::size_t generation);

            /** Ranks the hall of fame's best under finalist runs and validates the winner. */
            TrainingResult selectWinner();

            TrainerOptions options_;
            TrainingSet trainingSet_;
            Evaluator &evaluator_;
            PrimitiveSet primitives_;
            Random random_;
            TrainerState state_;
            bool resumed_{false};
            GenerationCallback onGeneration_;
        };
    }  // namespace rgp
}  // namespace gitstar
