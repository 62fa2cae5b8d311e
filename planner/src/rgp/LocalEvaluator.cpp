#include "gitstar/planner/rgp/LocalEvaluator.h"

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
            std::string problemKey(const problems::ProblemSpec &spec)
            {
                char resolution[32];
                std::snprintf(resolution, sizeof(resolution), "%.17g", spec.resolution);
                return spec.name + "/" + std::to_string(spec.dimension) + "/" + std::to_string(spec.instance) + "/" +
                       resolution;
            }

            /** One run of one job. */
            struct Task
            {
                std::size_t job;
                std::size_t run;
            };
        }  // namespace

        LocalEvaluator::LocalEvaluator(Options options) : options_(std::move(options))
        {
            if (options_.workers == 0u)
            {
                throw std::invalid_argument("LocalEvaluator needs at least one worker");
            }
        }

        std::string LocalEvaluator::describe() const
        {
            return "local, " + std::to_string(options_.workers) + " worker thread" +
                   (options_.workers == 1u ? "" : "s");
        }

        problems::ProblemPtr LocalEvaluator::problemFor(const ProblemEntry &entry)
        {
            const std::string key = problemKey(entry.spec);
            std::lock_guard<std::mutex> lock(mutex_);
            auto found = problems_.find(key);
            if (found == problems_.end())
            {
                found = problems_.emplace(key, problems::makeProblem(entry.spec)).first;
            }
            return found->second;
        }

        std::string LocalEvaluator::plannerName(const EvaluationJob &job)
        {
            if (job.heuristic.empty())
            {
                return job.planner;
            }
            // GIT* reads a bare word such as "h_t" as a built-in name or a file; parentheses make it text.
            const bool bareWord = job.heuristic.find_first_of("()+-*/,") == std::string::npos;
            return job.planner + ":" + (bareWord ? "(" + job.heuristic + ")" : job.heuristic);
        }

        std::vector<EvaluationOutcome> LocalEvaluator::evaluate(const std::vector<EvaluationJob> &jobs)
        {
            std::vector<EvaluationOutcome> outcomes(jobs.size());
            std::vector<bench::RunRequest> requests(jobs.size());
            std::vector<std::vector<bench::RunResult>> results(jobs.size());
            std::vector<Task> tasks;
            // Problems and names are prepared up front, on this thread, so that a bad job fails alone and the
            // workers only run planners.
            for (std::size_t j = 0u; j < jobs.size(); ++j)
            {
                try
                {
                    if (jobs[j].seeds.empty())
                    {
                        throw std::invalid_argument("a job needs at least one seed");
                    }
                    requests[j].problem = problemFor(jobs[j].problem);
                    requests[j].planner = plannerName(jobs[j]);
                    requests[j].budget = jobs[j].problem.budget;
                    results[j].resize(jobs[j].seeds.size());
                    for (std::size_t r = 0u; r < jobs[j].seeds.size(); ++r)
                    {
                        tasks.push_back({j, r});
                    }
                    outcomes[j].ok = true;
                }
                catch (const std::exception &error)
                {
                    outcomes[j].error = error.what();
                }
            }

            std::vector<std::string> errors(jobs.size());
            std::vector<std::mutex> errorLocks(jobs.size());
            std::atomic<std::size_t> next{0u};
            auto work = [&]()
            {
                const bench::Runner runner(options_.runner);
                for (std::size_t t = next++; t < tasks.size(); t = next++)
                {
                    const Task &task = tasks[t];
                    bench::RunRequest request = requests[task.job];
                    request.seed = jobs[task.job].seeds[task.run];
                    try
                    {
                        results[task.job][task.run] = runner.run(request);
                    }
                    catch (const std::exception &error)
                    {
                        std::lock_guard<std::mutex> lock(errorLocks[task.job]);
                        if (errors[task.job].empty())
                        {
                            errors[task.job] = error.what();
                        }
                    }
                }
            };
            const std::size_t threadCount = std::min(options_.workers, std::max<std::size_t>(tasks.size(), 1u));
            if (threadCount <= 1u)
            {
                work();
            }
            else
            {
                std::vector<std::thread> threads;
                for (std::size_t i = 0u; i < threadCount; ++i)
                {
                    threads.emplace_back(work);
                }
                for (std::thread &thread : threads)
                {
                    thread.join();
                }
            }

            for (std::size_t j = 0u; j < jobs.size(); ++j)
            {
                if (!outcomes[j].ok)
                {
                    continue;
                }
                if (!errors[j].empty())
                {
                    outcomes[j].ok = false;
                    outcomes[j].error = errors[j];
                    continue;
                }
                outcomes[j].metrics = PerformanceMetrics::fromRuns(results[j]);
            }
            return outcomes;
        }
    }  // namespace rgp
}  // namespace gitstar
