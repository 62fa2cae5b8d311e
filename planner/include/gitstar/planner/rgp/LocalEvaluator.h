#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/rgp/Evaluator.h"
#include "gitstar/planner/rgp/JobExecution.h"

namespace gitstar
{
    namespace rgp
    {
        /** Runs evaluation jobs on this machine with bench::Runner, over a pool of worker threads. Each run of a
            job is one task; tasks are handed out in job and seed order and the metrics are summarised per job
            after all have finished.

            Jobs are checked and run by the functions of JobExecution.h, which the server's Evaluate RPC uses too.
            A candidate is named to PlannerFactory as "<planner>:<heuristic text>" (GIT* resolves heuristic text
            as well as built-in names and files), so the trainer needs nothing but the names PlannerFactory
            knows, exactly like gitstar-bench and the server.

            Caveat, inherited from OMPL 1.5.2 (see bench::Runner): runs executing concurrently in one process
            draw their OMPL seeds from one shared generator in a racy order, and they compete for cores, which
            changes wall-clock metrics. EIT* and GIT* are given each run's seed as their own `seed` parameter
            (runJobSeed), so their samples do not depend on that order; with one worker everything else in a run
            is a function of its seed too. */
        class LocalEvaluator : public Evaluator
        {
        public:
            struct Options
            {
                /** Worker threads; at least 1. */
                std::size_t workers{1u};
                bench::Runner::Options runner{};
            };

            explicit LocalEvaluator(Options options);

            std::vector<EvaluationOutcome> evaluate(const std::vector<EvaluationJob> &jobs) override;

            std::string describe() const override;

            /** The PlannerFactory name that runs a job's planner (with its heuristic, if it has one). */
            static std::string plannerName(const EvaluationJob &job) { return plannerNameFor(job); }

        private:
            Options options_;
            ProblemCache problems_;
        };
    }  // namespace rgp
}  // namespace gitstar
