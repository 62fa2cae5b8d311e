#include "gitstar/planner/rgp/Trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/rgp/Selection.h"

namespace gitstar
{
    namespace rgp
    {
        namespace h = heuristic;

        namespace
        {
            using Clock = std::chrono::steady_clock;

            double secondsSince(Clock::time_point start)
            {
                return std::chrono::duration<double>(Clock::now() - start).count();
            }

            std::vector<double> fitnessOf(const std::vector<Individual> &population)
            {
                std::vector<double> fitness;
                for (const Individual &individual : population)
                {
                    fitness.push_back(individual.fitness());
                }
                return fitness;
            }

            /** Indices of the best `count` individuals with distinct heuristics, best first. */
            std::vector<std::size_t> bestDistinct(const std::vector<Individual> &population, std::size_t count)
            {
                std::vector<std::size_t> chosen;
                std::set<std::string> seen;
                for (const std::size_t index : rankByFitness(fitnessOf(population)))
                {
                    if (chosen.size() == count)
                    {
                        break;
                    }
                    if (seen.insert(population[index].heuristic.toString()).second)
                    {
                        chosen.push_back(index);
                    }
                }
                return chosen;
            }

            void minMeanMax(const std::vector<double> &values, double &min, double &mean, double &max)
            {
                if (values.empty())
                {
                    min = mean = max = std::numeric_limits<double>::quiet_NaN();
                    return;
                }
                min = *std::min_element(values.begin(), values.end());
                max = *std::max_element(values.begin(), values.end());
                mean = 0.0;
                for (const double value : values)
                {
                    mean += value;
                }
                mean /= static_cast<double>(values.size());
            }
        }  // namespace

        Trainer::Trainer(TrainerOptions options, TrainingSet trainingSet, Evaluator &evaluator, PrimitiveSet primitives)
            : options_(std::move(options)),
              trainingSet_(std::move(trainingSet)),
              evaluator_(evaluator),
              primitives_(std::move(primitives)),
              random_(options_.seed)
        {
            if (options_.population == 0u || options_.generations == 0u || options_.runs == 0u)
            {
                throw std::invalid_argument("Trainer: population, generations and runs must be positive");
            }
            if (trainingSet_.segments.empty())
            {
                throw std::invalid_argument("Trainer: the training set has no problems");
            }
            state_.hallOfFame = HallOfFame(options_.hallOfFameSize);
        }

        void Trainer::resume(TrainerState state)
        {
            if (state.population.size() != options_.population)
            {
                throw std::invalid_argument("Trainer::resume: the checkpoint's population has " +
                                            std::to_string(state.population.size()) + " individuals, not " +
                                            std::to_string(options_.population));
            }
            for (const Individual &individual : state.population)
            {
                if (!individual.evaluation)
                {
                    throw std::invalid_argument("Trainer::resume: the checkpoint has unevaluated individuals");
                }
            }
            state_ = std::move(state);
            random_.setState(state_.randomState);
            resumed_ = true;
        }

        EvaluationContext Trainer::trainingContext(std::size_t runs) const
        {
            return {"train", trainingSet_.segments, seedRange(options_.trainingSeedBase, runs), true};
        }

        EvaluationContext Trainer::validationContext(std::size_t runs) const
        {
            return {"validation",
                    {{"validation", trainingSet_.validation}},
                    seedRange(options_.validationSeedBase, runs),
                    false};
        }

        std::vector<Individual> Trainer::initialPopulation()
        {
            std::vector<h::Heuristic> seeds;
            std::vector<std::string> seedNames;
            for (const std::string &name : options_.seedHeuristics)
            {
                seeds.push_back(h::builtinHeuristic(name));
                seedNames.push_back("seed:" + name);
            }
            const std::vector<h::Heuristic> heuristics =
                rampedHalfAndHalf(options_.population, primitives_, options_.initialisation, seeds, random_);
            std::vector<Individual> population;
            for (std::size_t i = 0u; i < heuristics.size(); ++i)
            {
                population.push_back({heuristics[i], i < seedNames.size() ? seedNames[i] : "init", std::nullopt});
            }
            return population;
        }

        std::vector<Individual> Trainer::breed(const std::vector<Individual> &parents)
        {
            std::vector<Individual> next;
            std::set<std::string> present;
            for (const std::size_t index : bestDistinct(parents, std::min(options_.eliteCount, options_.population)))
            {
                next.push_back({parents[index].heuristic, "elite", std::nullopt});
                present.insert(parents[index].heuristic.toString());
            }
            const std::vector<double> fitness = fitnessOf(parents);
            const std::size_t attempts = std::max<std::size_t>(options_.uniqueOffspringAttempts, 1u);
            while (next.size() < options_.population)
            {
                for (std::size_t attempt = 1u;; ++attempt)
                {
                    Individual child = offspring(parents, fitness);
                    if (present.insert(child.heuristic.toString()).second || attempt >= attempts)
                    {
                        next.push_back(std::move(child));
                        break;
                    }
                }
            }
            return next;
        }

        Individual Trainer::offspring(const std::vector<Individual> &parents, const std::vector<double> &fitness)
        {
            const Individual &first = parents[tournamentSelect(fitness, options_.tournamentSize, random_)];
            const Individual &second = parents[tournamentSelect(fitness, options_.tournamentSize, random_)];
            h::Heuristic child = first.heuristic;
            std::string origin = "copy";
            if (random_.chance(options_.crossoverProbability))
            {
                child = subtreeCrossover(first.heuristic, second.heuristic, options_.variation, random_);
                origin = "crossover";
            }
            if (random_.chance(options_.mutationProbability))
            {
                child = pointMutation(child, primitives_, options_.variation, random_);
                origin = origin == "copy" ? "mutation" : "crossover+mutation";
            }
            if (options_.simplifyOffspring)
            {
                child = child.simplified();
            }
            return {std::move(child), origin, std::nullopt};
        }

        void Trainer::evaluateGeneration(std::size_t generation)
        {
            const Clock::time_point start = Clock::now();
            FitnessFunction function(options_.fitness, evaluator_, state_.cache, state_.baselines);
            const std::size_t runs = options_.runsFor(generation);

            std::vector<h::Heuristic> heuristics;
            for (const Individual &individual : state_.population)
            {
                heuristics.push_back(individual.heuristic);
            }
            const std::vector<Evaluation> evaluations = function.evaluate(heuristics, trainingContext(runs));
            GenerationStats stats;
            stats.generation = generation;
            stats.runs = runs;
            for (std::size_t i = 0u; i < state_.population.size(); ++i)
            {
                state_.population[i].evaluation = evaluations[i];
                stats.stoppedEarly += evaluations[i].status == EvaluationStatus::StoppedEarly ? 1u : 0u;
                stats.failed += evaluations[i].status == EvaluationStatus::Failed ? 1u : 0u;
            }
            minMeanMax(fitnessOf(state_.population), stats.trainMin, stats.trainMean, stats.trainMax);
            for (const Individual &individual : state_.population)
            {
                state_.hallOfFame.offer(individual, generation);
            }

            std::vector<double> validationFitness;
            if (options_.validationCount > 0u && !trainingSet_.validation.empty())
            {
                std::vector<h::Heuristic> validated;
                for (const std::size_t index : bestDistinct(state_.population, options_.validationCount))
                {
                    validated.push_back(state_.population[index].heuristic);
                }
                const std::vector<Evaluation> results = function.evaluate(validated, validationContext(runs));
                for (std::size_t i = 0u; i < validated.size(); ++i)
                {
                    validationFitness.push_back(results[i].fitness);
                    state_.hallOfFame.setValidation(validated[i].toString(), results[i]);
                }
            }
            minMeanMax(validationFitness, stats.validationMin, stats.validationMean, stats.validationMax);

            stats.evaluated = function.evaluatedCount();
            stats.best = state_.population[bestDistinct(state_.population, 1u).front()].heuristic.toString();
            stats.seconds = secondsSince(start);
            state_.generation = generation;
            state_.randomState = random_.state();
            state_.history.push_back(stats);
            if (onGeneration_)
            {
                onGeneration_(stats, state_);
            }
        }

        TrainingResult Trainer::run()
        {
            const Clock::time_point start = Clock::now();
            TrainingResult result;
            if (!resumed_)
            {
                state_.population = initialPopulation();
                evaluateGeneration(0u);
            }
            double lastGenerationSeconds = state_.history.empty() ? 0.0 : state_.history.back().seconds;
            while (state_.generation + 1u < options_.generations)
            {
                // A generation is only started if it can be expected to end within the budget.
                if (options_.wallClockBudget > 0.0 &&
                    secondsSince(start) + lastGenerationSeconds > options_.wallClockBudget)
                {
                    result.stoppedByBudget = true;
                    break;
                }
                state_.population = breed(state_.population);
                evaluateGeneration(state_.generation + 1u);
                lastGenerationSeconds = state_.history.back().seconds;
            }
            TrainingResult winner = selectWinner();
            winner.stoppedByBudget = result.stoppedByBudget;
            winner.generationsCompleted = state_.generation + 1u;
            return winner;
        }

        TrainingResult Trainer::selectWinner()
        {
            TrainingResult result;
            FitnessFunction function(options_.fitness, evaluator_, state_.cache, state_.baselines);
            const std::size_t runs = std::max<std::size_t>(options_.finalistRuns, 1u);
            EvaluationContext finals = trainingContext(runs);
            finals.name = "finalist";
            finals.earlyStop = false;

            std::vector<h::Heuristic> finalists;
            std::vector<std::string> origins;
            for (const HallOfFameEntry &entry : state_.hallOfFame.entries())
            {
                if (finalists.size() == std::max<std::size_t>(options_.finalistCount, 1u))
                {
                    break;
                }
                // Penalised entries are not worth re-measuring unless nothing else is left.
                if (entry.training.status != EvaluationStatus::Complete && !finalists.empty())
                {
                    continue;
                }
                finalists.push_back(h::Heuristic::parse(entry.heuristic));
                origins.push_back(entry.origin);
            }
            std::vector<h::Heuristic> references;
            for (const std::string &name : options_.seedHeuristics)
            {
                references.push_back(h::builtinHeuristic(name));
            }
            std::vector<h::Heuristic> all = finalists;
            all.insert(all.end(), references.begin(), references.end());
            const std::vector<Evaluation> evaluations = function.evaluate(all, finals);

            std::vector<double> finalistFitness;
            for (std::size_t i = 0u; i < finalists.size(); ++i)
            {
                finalistFitness.push_back(evaluations[i].fitness);
            }
            const std::vector<std::size_t> order = rankByFitness(finalistFitness);
            const std::size_t winner = order.front();
            result.best = finalists[winner];
            result.origin = origins[winner];
            result.finalist = evaluations[winner];

            std::vector<h::Heuristic> toValidate{result.best};
            toValidate.insert(toValidate.end(), references.begin(), references.end());
            std::vector<Evaluation> validation;
            if (!trainingSet_.validation.empty())
            {
                validation = function.evaluate(toValidate, validationContext(runs));
                result.validation = validation.front();
            }
            for (const std::size_t index : order)
            {
                result.finalists.push_back(
                    {origins[index], finalists[index].toString(), evaluations[index], std::nullopt});
            }
            for (std::size_t i = 0u; i < references.size(); ++i)
            {
                std::optional<Evaluation> referenceValidation;
                if (!validation.empty())
                {
                    referenceValidation = validation[i + 1u];
                }
                result.references.push_back({options_.seedHeuristics[i], references[i].toString(),
                                             evaluations[finalists.size() + i], referenceValidation});
            }
            return result;
        }
    }  // namespace rgp
}  // namespace gitstar
