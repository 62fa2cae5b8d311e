#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/planner/bench/RunClock.h"
#include "gitstar/planner/rgp/Metrics.h"
#include "gitstar/planner/rgp/TrainingSet.h"

namespace gitstar
{
    namespace rgp
    {
        /** One independent unit of work: R runs of one planner on one problem. It is self-contained (plain text
            and numbers), so that it can be sent to another process or machine as it is. */
        struct EvaluationJob
        {
            /** A PlannerFactory name without heuristic, e.g. "eitstar" for the baseline or "gitstar". */
            std::string planner;
            /** Canonical heuristic text for planners that take one; empty for the baseline. */
            std::string heuristic;
            ProblemEntry problem;
            /** One run per seed, in this order. */
            std::vector<std::uint32_t> seeds;
            /** What the budget and the measured times count. */
            bench::ClockKind clock{bench::ClockKind::Wall};
        };

        /** What a job produced. */
        struct EvaluationOutcome
        {
            /** False if the job could not be run (unknown planner, a heuristic that threw, a lost server after
                all retries); the trainer then gives the heuristic its failure penalty. */
            bool ok{false};
            std::string error;
            PerformanceMetrics metrics;
        };

        /** Runs evaluation jobs. Jobs are independent, so an implementation may run them in any order and in
            parallel, on threads (LocalEvaluator) or on a fleet of gitstar-servers (a remote evaluator speaking
            the service's Evaluate RPC), but it returns the outcomes in job order: the trainer reduces them in
            that order, so how they were scheduled never changes a result. */
        class Evaluator
        {
        public:
            virtual ~Evaluator() = default;

            /** One outcome per job, in job order. Must not throw for a failing job; report it in its outcome. */
            virtual std::vector<EvaluationOutcome> evaluate(const std::vector<EvaluationJob> &jobs) = 0;

            /** A line for logs, e.g. "local, 2 worker threads". */
            virtual std::string describe() const = 0;
        };
    }  // namespace rgp
}  // namespace gitstar
