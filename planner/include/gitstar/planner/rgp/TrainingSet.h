#pragma once

#include <string>
#include <vector>

#include "gitstar/planner/problems/Problem.h"

namespace gitstar
{
    namespace rgp
    {
        /** One benchmark problem of the training or validation set, with its time budget per run. */
        struct ProblemEntry
        {
            problems::ProblemSpec spec;
            /** Seconds per run. */
            double budget{1.0};
            /** Short label, e.g. "DW-R4" or "RR-R8#2"; also the key of cached baselines. */
            std::string label;
        };

        /** Problems of similar difficulty that are evaluated together before the early-stop test. */
        struct Segment
        {
            std::string name;
            std::vector<ProblemEntry> problems;
        };

        /** What heuristics are trained and validated on. Training segments come in rising difficulty; the
            validation problems are never used for selection, only reported beside the training fitness so that
            overfitting is visible. */
        struct TrainingSet
        {
            std::vector<Segment> segments;
            std::vector<ProblemEntry> validation;

            /** All training problems in segment order. */
            std::vector<ProblemEntry> trainingProblems() const;

            /** The product's default: segment "R^4" = DW-R4, RR-R4#1, RR-R4#2, GE-R4 and segment "R^8" = the same
                in R^8, at the paper's budgets times budgetScale. Validation: the held-out RR-R4#3 and RR-R8#3, and
                DW, RR#1 and GE in R^16 (2 s budget, also scaled). */
            static TrainingSet paperDefault(double budgetScale = 1.0);

            /** Parses a set description: segments separated by ';', problems within a segment by ','. A problem
                is a short label: DW-R<n>, GE-R<n> or RR-R<n>#<k> (the k-th Random Rectangles instance), optionally
                followed by "@<seconds>" to override the paper's budget, e.g. "DW-R4,RR-R4#1;DW-R8@0.3". Budgets
                are multiplied by budgetScale. Throws std::invalid_argument naming the bad item. */
            static std::vector<Segment> parseSegments(const std::string &text, double budgetScale = 1.0);
        };

        /** A problem entry from its short label (see TrainingSet::parseSegments()). */
        ProblemEntry problemFromLabel(const std::string &label, double budgetScale = 1.0);

        /** The paper's per-run budget for a problem family ("dividing_walls", "random_rectangles",
            "goal_enclosure") in dimension n (problems::paperBudget). */
        double paperBudgetFor(const std::string &family, unsigned int dimension);
    }  // namespace rgp
}  // namespace gitstar
