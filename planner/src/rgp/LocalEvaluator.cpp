#include "gitstar/planner/rgp/LocalEvaluator.h"

#include <atomic>
#include <stdexcept>
#include <thread>

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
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

        std::vector<EvaluationOutcome> LocalEvaluator::evaluate(const std::vector<EvaluationJob> &jobs)
        {
            std::vector<EvaluationOutcome> outcomes(jobs.size());
            std::vector<PreparedJob> prepared(jobs.size());
            std::vector<std::vector<bench::RunResult>> results(jobs.size());
            std::vector<Task> tasks;
            // Problems and names are prepared up front, on this thread, so that a bad job fails alone and the
            // workers only run planners.
            for (std::size_t j = 0u; j < jobs.size(); ++j)
            {
                try
                {
                    prepared[j] = prepareJob(jobs[j], problems_);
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
                    try
                    {
                        results[task.job][task.run] = runJobSeed(runner, prepared[task.job], task.run);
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
