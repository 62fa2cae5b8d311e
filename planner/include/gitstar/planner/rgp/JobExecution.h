#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/rgp/Evaluator.h"

namespace gitstar
{
    namespace rgp
    {
        /** Problems built once per spec and shared by every run that needs them (problems are immutable).
            Thread-safe. */
        class ProblemCache
        {
        public:
            /** Throws std::invalid_argument (from problems::makeProblem) for a bad spec. */
            problems::ProblemPtr get(const problems::ProblemSpec &spec);

        private:
            std::mutex mutex_;
            std::map<std::string, problems::ProblemPtr> problems_;
        };

        /** A checked job: the run request its seeds share, with the problem built and the planner named. */
        struct PreparedJob
        {
            bench::RunRequest request;
            std::vector<std::uint32_t> seeds;
        };

        /** The PlannerFactory name that runs a job's planner with its heuristic, if it has one. */
        std::string plannerNameFor(const EvaluationJob &job);

        /** Checks a job (seeds, budget, planner and heuristic) and builds its problem. Throws std::invalid_argument
            saying what is wrong. */
        PreparedJob prepareJob(const EvaluationJob &job, ProblemCache &problems);

        /** Run number `run` (an index into seeds) of a prepared job. The seed also goes to the planner's own
            `seed` parameter when it has one (EIT*, GIT*), which makes its sampling independent of other threads.
            cancelled, if given, ends the run early. Throws what bench::Runner::run throws. */
        bench::RunResult runJobSeed(const bench::Runner &runner, const PreparedJob &job, std::size_t run,
                                    const std::function<bool()> &cancelled = {});

        /** Every seed of a job, one after the other on this thread. This is what a gitstar-server's Evaluate RPC
            runs; LocalEvaluator runs the same per-seed runs spread over its threads, and both summarise them with
            PerformanceMetrics::fromRuns(), so a job gives the same metrics wherever it ran. Returns fewer results
            than seeds only if cancelled() became true (the run in progress is then not returned either). */
        std::vector<bench::RunResult> runJob(const bench::Runner &runner, const PreparedJob &job,
                                             const std::function<bool()> &cancelled = {});
    }  // namespace rgp
}  // namespace gitstar
