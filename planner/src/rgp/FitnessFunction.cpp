#include "gitstar/planner/rgp/FitnessFunction.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace gitstar
{
    namespace rgp
    {
        namespace h = heuristic;

        std::string EvaluationContext::cacheKey() const
        {
            std::string key = name + "/r" + std::to_string(seeds.size());
            if (!seeds.empty())
            {
                key += "/s" + std::to_string(seeds.front());
            }
            return key;
        }

        std::vector<std::uint32_t> seedRange(std::uint32_t first, std::size_t count)
        {
            std::vector<std::uint32_t> seeds;
            for (std::size_t i = 0u; i < count; ++i)
            {
                seeds.push_back(first + static_cast<std::uint32_t>(i));
            }
            return seeds;
        }

        FitnessFunction::FitnessFunction(Options options, Evaluator &evaluator, FitnessCache &cache,
                                         BaselineCache &baselines)
            : options_(std::move(options)), evaluator_(evaluator), cache_(cache), baselines_(baselines)
        {
        }

        void FitnessFunction::ensureBaselines(const EvaluationContext &context)
        {
            std::vector<EvaluationJob> jobs;
            std::vector<std::string> keys;
            for (const Segment &segment : context.segments)
            {
                for (const ProblemEntry &problem : segment.problems)
                {
                    const std::string key = BaselineCache::key(options_.baselinePlanner, problem, context.seeds);
                    if (!baselines_.find(key) && std::find(keys.begin(), keys.end(), key) == keys.end())
                    {
                        jobs.push_back({options_.baselinePlanner, "", problem, context.seeds, options_.clock});
                        keys.push_back(key);
                    }
                }
            }
            if (jobs.empty())
            {
                return;
            }
            const std::vector<EvaluationOutcome> outcomes = evaluator_.evaluate(jobs);
            for (std::size_t i = 0u; i < jobs.size(); ++i)
            {
                if (!outcomes.at(i).ok)
                {
                    throw std::runtime_error("baseline " + options_.baselinePlanner + " failed on " +
                                             jobs[i].problem.label + ": " + outcomes[i].error);
                }
                baselines_.insert(keys[i], outcomes[i].metrics);
            }
        }

        PerformanceMetrics FitnessFunction::baseline(const ProblemEntry &problem,
                                                     const std::vector<std::uint32_t> &seeds)
        {
            const std::string key = BaselineCache::key(options_.baselinePlanner, problem, seeds);
            if (!baselines_.find(key))
            {
                EvaluationContext single{"baseline", {{"baseline", {problem}}}, seeds, false};
                ensureBaselines(single);
            }
            return *baselines_.find(key);
        }

        std::vector<Evaluation> FitnessFunction::evaluate(const std::vector<h::Heuristic> &heuristics,
                                                          const EvaluationContext &context)
        {
            ensureBaselines(context);
            const std::string cacheKey = context.cacheKey();

            // The distinct heuristics the cache does not know, in order of first appearance.
            std::vector<h::Heuristic> pending;
            std::map<std::string, std::size_t> pendingIndex;
            std::map<std::string, Evaluation> known;
            for (const h::Heuristic &candidate : heuristics)
            {
                const std::string text = candidate.toString();
                if (pendingIndex.count(text) != 0u || known.count(text) != 0u)
                {
                    continue;
                }
                if (std::optional<Evaluation> cached = cache_.find(candidate, cacheKey))
                {
                    known.emplace(text, std::move(*cached));
                }
                else
                {
                    pendingIndex.emplace(text, pending.size());
                    pending.push_back(candidate);
                }
            }

            std::vector<Evaluation> fresh(pending.size());
            std::vector<std::vector<double>> scores(pending.size());
            std::vector<bool> running(pending.size(), true);
            for (std::size_t p = 0u; p < pending.size(); ++p)
            {
                fresh[p].runs = context.seeds.size();
            }
            for (std::size_t s = 0u; s < context.segments.size(); ++s)
            {
                const Segment &segment = context.segments[s];
                std::vector<EvaluationJob> jobs;
                std::vector<std::size_t> owner;
                for (std::size_t p = 0u; p < pending.size(); ++p)
                {
                    if (!running[p])
                    {
                        continue;
                    }
                    for (const ProblemEntry &problem : segment.problems)
                    {
                        jobs.push_back(
                            {options_.candidatePlanner, pending[p].toString(), problem, context.seeds, options_.clock});
                        owner.push_back(p);
                    }
                }
                if (jobs.empty())
                {
                    break;
                }
                const std::vector<EvaluationOutcome> outcomes = evaluator_.evaluate(jobs);
                for (std::size_t j = 0u; j < jobs.size(); ++j)
                {
                    Evaluation &evaluation = fresh[owner[j]];
                    if (evaluation.status == EvaluationStatus::Failed)
                    {
                        continue;
                    }
                    const EvaluationOutcome &outcome = outcomes.at(j);
                    if (!outcome.ok)
                    {
                        evaluation.status = EvaluationStatus::Failed;
                        evaluation.error = jobs[j].problem.label + ": " + outcome.error;
                        continue;
                    }
                    const PerformanceMetrics eit =
                        *baselines_.find(BaselineCache::key(options_.baselinePlanner, jobs[j].problem, context.seeds));
                    ProblemResult result{jobs[j].problem.label, outcome.metrics,
                                         scoreProblem(outcome.metrics, eit, options_.reward)};
                    scores[owner[j]].push_back(result.score.total);
                    evaluation.problems.push_back(std::move(result));
                }
                for (std::size_t p = 0u; p < pending.size(); ++p)
                {
                    if (!running[p])
                    {
                        continue;
                    }
                    Evaluation &evaluation = fresh[p];
                    evaluation.segmentsEvaluated = s + 1u;
                    if (evaluation.status == EvaluationStatus::Failed)
                    {
                        evaluation.fitness = options_.penalty.failurePenalty;
                        running[p] = false;
                        continue;
                    }
                    evaluation.fitness = fitness(scores[p], pending[p].nodeCount(), options_.reward);
                    const bool last = s + 1u == context.segments.size();
                    if (!last && context.earlyStop &&
                        shouldStopEarly(evaluation.fitness, options_.reward, options_.penalty))
                    {
                        evaluation.status = EvaluationStatus::StoppedEarly;
                        evaluation.fitness = earlyStopPenalty(evaluation.fitness, options_.penalty);
                        running[p] = false;
                    }
                }
            }
            for (std::size_t p = 0u; p < pending.size(); ++p)
            {
                cache_.insert(pending[p], cacheKey, fresh[p]);
            }
            evaluatedCount_ += pending.size();

            std::vector<Evaluation> evaluations;
            evaluations.reserve(heuristics.size());
            for (const h::Heuristic &candidate : heuristics)
            {
                const std::string text = candidate.toString();
                const auto found = pendingIndex.find(text);
                evaluations.push_back(found != pendingIndex.end() ? fresh[found->second] : known.at(text));
            }
            return evaluations;
        }
    }  // namespace rgp
}  // namespace gitstar
