#include "gitstar/planner/rgp/Json.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "gitstar/planner/heuristic/Heuristic.h"

namespace gitstar
{
    namespace rgp
    {
        using nlohmann::json;

        json numberToJson(double value)
        {
            if (std::isnan(value))
            {
                return "nan";
            }
            if (std::isinf(value))
            {
                return value > 0.0 ? "inf" : "-inf";
            }
            return value;
        }

        double numberFromJson(const json &value)
        {
            if (value.is_number())
            {
                return value.get<double>();
            }
            const std::string text = value.get<std::string>();
            if (text == "inf")
            {
                return std::numeric_limits<double>::infinity();
            }
            if (text == "-inf")
            {
                return -std::numeric_limits<double>::infinity();
            }
            if (text == "nan")
            {
                return std::numeric_limits<double>::quiet_NaN();
            }
            throw std::invalid_argument("expected a number, got '" + text + "'");
        }

        json toJson(const PerformanceMetrics &metrics)
        {
            json out = json::object();
            for (const Metric metric : kAllMetrics)
            {
                out[metricName(metric)] = numberToJson(metrics[metric]);
            }
            out["runs"] = metrics.runs;
            return out;
        }

        PerformanceMetrics metricsFromJson(const json &in)
        {
            PerformanceMetrics metrics;
            for (const Metric metric : kAllMetrics)
            {
                metrics[metric] = numberFromJson(in.at(metricName(metric)));
            }
            metrics.runs = in.at("runs").get<std::size_t>();
            return metrics;
        }

        json toJson(const ProblemScore &score)
        {
            json base = json::array();
            for (const double value : score.base)
            {
                base.push_back(numberToJson(value));
            }
            return {{"base", base}, {"bonus", numberToJson(score.bonus)}, {"total", numberToJson(score.total)}};
        }

        ProblemScore problemScoreFromJson(const json &in)
        {
            ProblemScore score;
            const json &base = in.at("base");
            if (base.size() != kMetricCount)
            {
                throw std::invalid_argument("a problem score needs " + std::to_string(kMetricCount) + " base scores");
            }
            for (std::size_t i = 0u; i < kMetricCount; ++i)
            {
                score.base[i] = numberFromJson(base[i]);
            }
            score.bonus = numberFromJson(in.at("bonus"));
            score.total = numberFromJson(in.at("total"));
            return score;
        }

        json toJson(const Evaluation &evaluation)
        {
            json problems = json::array();
            for (const ProblemResult &problem : evaluation.problems)
            {
                problems.push_back({{"problem", problem.label},
                                    {"metrics", toJson(problem.metrics)},
                                    {"score", toJson(problem.score)}});
            }
            return {{"fitness", numberToJson(evaluation.fitness)},
                    {"status", statusName(evaluation.status)},
                    {"runs", evaluation.runs},
                    {"segments", evaluation.segmentsEvaluated},
                    {"problems", problems},
                    {"error", evaluation.error}};
        }

        Evaluation evaluationFromJson(const json &in)
        {
            Evaluation evaluation;
            evaluation.fitness = numberFromJson(in.at("fitness"));
            evaluation.status = statusFromName(in.at("status").get<std::string>());
            evaluation.runs = in.at("runs").get<std::size_t>();
            evaluation.segmentsEvaluated = in.at("segments").get<std::size_t>();
            for (const json &problem : in.at("problems"))
            {
                evaluation.problems.push_back({problem.at("problem").get<std::string>(),
                                               metricsFromJson(problem.at("metrics")),
                                               problemScoreFromJson(problem.at("score"))});
            }
            evaluation.error = in.at("error").get<std::string>();
            return evaluation;
        }

        json toJson(const Individual &individual)
        {
            json out = {{"heuristic", individual.heuristic.toString()}, {"origin", individual.origin}};
            if (individual.evaluation)
            {
                out["evaluation"] = toJson(*individual.evaluation);
            }
            return out;
        }

        Individual individualFromJson(const json &in)
        {
            Individual individual{heuristic::Heuristic::parse(in.at("heuristic").get<std::string>()),
                                  in.at("origin").get<std::string>(), std::nullopt};
            if (in.contains("evaluation"))
            {
                individual.evaluation = evaluationFromJson(in.at("evaluation"));
            }
            return individual;
        }

        json toJson(const HallOfFameEntry &entry)
        {
            json out = {{"heuristic", entry.heuristic},
                        {"origin", entry.origin},
                        {"generation", entry.generation},
                        {"training", toJson(entry.training)}};
            if (entry.validation)
            {
                out["validation"] = toJson(*entry.validation);
            }
            return out;
        }

        HallOfFameEntry hallOfFameEntryFromJson(const json &in)
        {
            HallOfFameEntry entry;
            entry.heuristic = in.at("heuristic").get<std::string>();
            entry.origin = in.at("origin").get<std::string>();
            entry.generation = in.at("generation").get<std::size_t>();
            entry.training = evaluationFromJson(in.at("training"));
            if (in.contains("validation"))
            {
                entry.validation = evaluationFromJson(in.at("validation"));
            }
            return entry;
        }

        json toJson(const GenerationStats &stats)
        {
            return {{"generation", stats.generation},
                    {"runs", stats.runs},
                    {"train_min", numberToJson(stats.trainMin)},
                    {"train_mean", numberToJson(stats.trainMean)},
                    {"train_max", numberToJson(stats.trainMax)},
                    {"validation_min", numberToJson(stats.validationMin)},
                    {"validation_mean", numberToJson(stats.validationMean)},
                    {"validation_max", numberToJson(stats.validationMax)},
                    {"evaluated", stats.evaluated},
                    {"stopped_early", stats.stoppedEarly},
                    {"failed", stats.failed},
                    {"seconds", numberToJson(stats.seconds)},
                    {"best", stats.best}};
        }

        GenerationStats generationStatsFromJson(const json &in)
        {
            GenerationStats stats;
            stats.generation = in.at("generation").get<std::size_t>();
            stats.runs = in.at("runs").get<std::size_t>();
            stats.trainMin = numberFromJson(in.at("train_min"));
            stats.trainMean = numberFromJson(in.at("train_mean"));
            stats.trainMax = numberFromJson(in.at("train_max"));
            stats.validationMin = numberFromJson(in.at("validation_min"));
            stats.validationMean = numberFromJson(in.at("validation_mean"));
            stats.validationMax = numberFromJson(in.at("validation_max"));
            stats.evaluated = in.at("evaluated").get<std::size_t>();
            stats.stoppedEarly = in.at("stopped_early").get<std::size_t>();
            stats.failed = in.at("failed").get<std::size_t>();
            stats.seconds = numberFromJson(in.at("seconds"));
            stats.best = in.at("best").get<std::string>();
            return stats;
        }

        std::string problemToText(const ProblemEntry &problem)
        {
            char budget[32];
            std::snprintf(budget, sizeof(budget), "%.17g", problem.budget);
            return problem.label + "@" + budget;
        }

        json toJson(const TrainingSet &set)
        {
            json segments = json::array();
            for (const Segment &segment : set.segments)
            {
                json problems = json::array();
                for (const ProblemEntry &problem : segment.problems)
                {
                    problems.push_back(problemToText(problem));
                }
                segments.push_back({{"name", segment.name}, {"problems", problems}});
            }
            json validation = json::array();
            for (const ProblemEntry &problem : set.validation)
            {
                validation.push_back(problemToText(problem));
            }
            return {{"segments", segments}, {"validation", validation}};
        }

        TrainingSet trainingSetFromJson(const json &in)
        {
            TrainingSet set;
            for (const json &segment : in.at("segments"))
            {
                Segment parsed{segment.at("name").get<std::string>(), {}};
                for (const json &problem : segment.at("problems"))
                {
                    parsed.problems.push_back(problemFromLabel(problem.get<std::string>()));
                }
                set.segments.push_back(std::move(parsed));
            }
            for (const json &problem : in.at("validation"))
            {
                set.validation.push_back(problemFromLabel(problem.get<std::string>()));
            }
            return set;
        }

        json toJson(const TrainerOptions &options)
        {
            const RewardParameters &reward = options.fitness.reward;
            const PenaltyParameters &penalty = options.fitness.penalty;
            json weights = json::array();
            for (const double weight : reward.weights)
            {
                weights.push_back(weight);
            }
            return {
                {"population", options.population},
                {"generations", options.generations},
                {"seed", options.seed},
                {"tournament_size", options.tournamentSize},
                {"crossover_probability", options.crossoverProbability},
                {"mutation_probability", options.mutationProbability},
                {"elite_count", options.eliteCount},
                {"simplify_offspring", options.simplifyOffspring},
                {"unique_offspring_attempts", options.uniqueOffspringAttempts},
                {"seed_heuristics", options.seedHeuristics},
                {"runs", options.runs},
                {"early_runs", options.earlyRuns},
                {"early_generations", options.earlyGenerations},
                {"training_seed_base", options.trainingSeedBase},
                {"validation_seed_base", options.validationSeedBase},
                {"validation_count", options.validationCount},
                {"finalist_count", options.finalistCount},
                {"finalist_runs", options.finalistRuns},
                {"hall_of_fame_size", options.hallOfFameSize},
                {"min_depth", options.initialisation.minDepth},
                {"max_depth", options.initialisation.maxDepth},
                {"min_components", options.initialisation.minComponents},
                {"max_components", options.initialisation.maxComponents},
                {"variation_max_depth", options.variation.maxDepth},
                {"baseline_planner", options.fitness.baselinePlanner},
                {"candidate_planner", options.fitness.candidatePlanner},
                {"clock", bench::toString(options.fitness.clock)},
                {"reward",
                 {{"initial_score", reward.initialScore},
                  {"weights", weights},
                  {"delta", reward.delta},
                  {"c1", reward.c1},
                  {"c2", reward.c2},
                  {"bonus_points", reward.bonusPoints},
                  {"double_bonus_points", reward.doubleBonusPoints}}},
                {"penalty",
                 {{"margin", penalty.margin}, {"floor", penalty.penaltyFloor}, {"failure", penalty.failurePenalty}}}};
        }

        void applyOptionsFromJson(const json &in, TrainerOptions &options)
        {
            options.population = in.at("population").get<std::size_t>();
            options.generations = in.at("generations").get<std::size_t>();
            options.seed = in.at("seed").get<std::uint64_t>();
            options.tournamentSize = in.at("tournament_size").get<std::size_t>();
            options.crossoverProbability = in.at("crossover_probability").get<double>();
            options.mutationProbability = in.at("mutation_probability").get<double>();
            options.eliteCount = in.at("elite_count").get<std::size_t>();
            options.simplifyOffspring = in.at("simplify_offspring").get<bool>();
            options.uniqueOffspringAttempts = in.at("unique_offspring_attempts").get<std::size_t>();
            options.seedHeuristics = in.at("seed_heuristics").get<std::vector<std::string>>();
            options.runs = in.at("runs").get<std::size_t>();
            options.earlyRuns = in.at("early_runs").get<std::size_t>();
            options.earlyGenerations = in.at("early_generations").get<std::size_t>();
            options.trainingSeedBase = in.at("training_seed_base").get<std::uint32_t>();
            options.validationSeedBase = in.at("validation_seed_base").get<std::uint32_t>();
            options.validationCount = in.at("validation_count").get<std::size_t>();
            options.finalistCount = in.at("finalist_count").get<std::size_t>();
            options.finalistRuns = in.at("finalist_runs").get<std::size_t>();
            options.hallOfFameSize = in.at("hall_of_fame_size").get<std::size_t>();
            options.initialisation.minDepth = in.at("min_depth").get<std::size_t>();
            options.initialisation.maxDepth = in.at("max_depth").get<std::size_t>();
            options.initialisation.minComponents = in.at("min_components").get<std::size_t>();
            options.initialisation.maxComponents = in.at("max_components").get<std::size_t>();
            options.variation.maxDepth = in.at("variation_max_depth").get<std::size_t>();
            options.fitness.baselinePlanner = in.at("baseline_planner").get<std::string>();
            options.fitness.candidatePlanner = in.at("candidate_planner").get<std::string>();
            // Checkpoints written before the option existed measured wall-clock time.
            options.fitness.clock = bench::clockKindFromString(in.value("clock", std::string("wall")));
            const json &reward = in.at("reward");
            options.fitness.reward.initialScore = reward.at("initial_score").get<double>();
            const json &weights = reward.at("weights");
            if (weights.size() != kMetricCount)
            {
                throw std::invalid_argument("reward weights: expected " + std::to_string(kMetricCount) + " values");
            }
            for (std::size_t i = 0u; i < kMetricCount; ++i)
            {
                options.fitness.reward.weights[i] = weights[i].get<double>();
            }
            options.fitness.reward.delta = reward.at("delta").get<double>();
            options.fitness.reward.c1 = reward.at("c1").get<double>();
            options.fitness.reward.c2 = reward.at("c2").get<double>();
            options.fitness.reward.bonusPoints = reward.at("bonus_points").get<double>();
            options.fitness.reward.doubleBonusPoints = reward.at("double_bonus_points").get<double>();
            const json &penalty = in.at("penalty");
            options.fitness.penalty.margin = penalty.at("margin").get<double>();
            options.fitness.penalty.penaltyFloor = penalty.at("floor").get<double>();
            options.fitness.penalty.failurePenalty = penalty.at("failure").get<double>();
        }
    }  // namespace rgp
}  // namespace gitstar
