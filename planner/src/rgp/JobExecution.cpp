#include "gitstar/planner/rgp/JobExecution.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "gitstar/planner/bench/PlannerFactory.h"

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
        }  // namespace

        problems::ProblemPtr ProblemCache::get(const problems::ProblemSpec &spec)
        {
            const std::string key = problemKey(spec);
            std::lock_guard<std::mutex> lock(mutex_);
            auto found = problems_.find(key);
            if (found == problems_.end())
            {
                found = problems_.emplace(key, problems::makeProblem(spec)).first;
            }
            return found->second;
        }

        std::string plannerNameFor(const EvaluationJob &job)
        {
            if (job.heuristic.empty())
            {
                return job.planner;
            }
            // GIT* reads a bare word such as "h_t" as a built-in name or a file; parentheses make it text.
            const bool bareWord = job.heuristic.find_first_of("()+-*/,") == std::string::npos;
            return job.planner + ":" + (bareWord ? "(" + job.heuristic + ")" : job.heuristic);
        }

        PreparedJob prepareJob(const EvaluationJob &job, ProblemCache &problems)
        {
            if (job.seeds.empty())
            {
                throw std::invalid_argument("a job needs at least one seed");
            }
            if (!std::isfinite(job.problem.budget) || job.problem.budget <= 0.0)
            {
                throw std::invalid_argument("the budget must be a positive number of seconds");
            }
            PreparedJob prepared;
            prepared.request.planner = plannerNameFor(job);
            // Before the problem is built: an unknown planner or bad heuristic is the cheaper error to find.
            PlannerFactory::validate(prepared.request.planner);
            prepared.request.problem = problems.get(job.problem.spec);
            prepared.request.budget = job.problem.budget;
            prepared.request.clock = job.clock;
            prepared.seeds = job.seeds;
            return prepared;
        }

        bench::RunResult runJobSeed(const bench::Runner &runner, const PreparedJob &job, std::size_t run,
                                    const std::function<bool()> &cancelled)
        {
            bench::RunRequest request = job.request;
            request.seed = job.seeds.at(run);
            request.cancelled = cancelled;
            // EIT* and GIT* sample from their own generator when they have a seed, so that a run's samples depend
            // on its seed alone, even beside runs on other threads (OMPL 1.5.2 seeds every other generator from one
            // process-wide one, see bench::Runner). Same seeds, same samples: on a server and locally alike.
            const std::string planner = request.planner;
            const std::string plannerSeed = std::to_string(request.seed == 0u ? 1u : request.seed);
            request.allocator = [planner, plannerSeed](const ompl::base::SpaceInformationPtr &si)
            {
                ompl::base::PlannerPtr made = PlannerFactory::create(planner, si);
                if (made->params().hasParam("seed"))
                {
                    made->params().setParam("seed", plannerSeed);
                }
                return made;
            };
            return runner.run(request);
        }

        std::vector<bench::RunResult> runJob(const bench::Runner &runner, const PreparedJob &job,
                                             const std::function<bool()> &cancelled)
        {
            std::vector<bench::RunResult> results;
            results.reserve(job.seeds.size());
            for (std::size_t run = 0u; run < job.seeds.size(); ++run)
            {
                if (cancelled && cancelled())
                {
                    break;
                }
                bench::RunResult result = runJobSeed(runner, job, run, cancelled);
                // A run cut short by the cancellation measured nothing the reward may use.
                if (cancelled && cancelled())
                {
                    break;
                }
                results.push_back(std::move(result));
            }
            return results;
        }
    }  // namespace rgp
}  // namespace gitstar
