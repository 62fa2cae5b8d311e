#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gitstar/planner/rgp/Metrics.h"
#include "gitstar/planner/rgp/Reward.h"

namespace gitstar
{
    namespace rgp
    {
        /** How far the evaluation of a heuristic went. */
        enum class EvaluationStatus
        {
            Complete,      ///< Every segment was run; the fitness is rho.
            StoppedEarly,  ///< Segmented evaluation stopped after a bad segment; the fitness is L_psi.
            Failed,        ///< A job failed; the fitness is the failure penalty.
        };

        const char *statusName(EvaluationStatus status);

        /** Throws std::invalid_argument for an unknown name. */
        EvaluationStatus statusFromName(const std::string &name);

        /** A heuristic's result on one problem. */
        struct ProblemResult
        {
            std::string label;
            PerformanceMetrics metrics;
            ProblemScore score;
        };

        /** The fitness of one heuristic on one problem set and seed set, with the evidence behind it. */
        struct Evaluation
        {
            double fitness{0.0};
            EvaluationStatus status{EvaluationStatus::Complete};
            /** Runs per problem. */
            std::size_t runs{0u};
            std::size_t segmentsEvaluated{0u};
            /** In the order the problems were evaluated. */
            std::vector<ProblemResult> problems;
            /** Why a Failed evaluation failed. */
            std::string error;
        };
    }  // namespace rgp
}  // namespace gitstar
