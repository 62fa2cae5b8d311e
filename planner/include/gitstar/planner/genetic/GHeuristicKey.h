#pragma once

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Program.h"
#include "gitstar/planner/informed/ReverseKey.h"

namespace gitstar
{
    namespace genetic
    {
        /** A reverse-queue key that runs a compiled G-heuristic on the edge's terms: GIT*'s one change to EIT*'s
            reverse search. The engine still keeps each edge's admissible k1 beside this key for suspension and
            pruning, so any heuristic changes only the order of work.

            The heuristic can be replaced between queries (GITstar's `heuristic` parameter). Because the engine asks
            once, at construction, which terms a key reads, this key always asks for the potential and the
            importance; the features object then answers 0 at once for what the current heuristic does not read. */
        class GHeuristicKey final : public informed::ReverseKey
        {
        public:
            explicit GHeuristicKey(const heuristic::Heuristic &heuristic);

            /** Replaces the heuristic; only between queries. */
            void setHeuristic(const heuristic::Heuristic &heuristic);

            /** Whether the current heuristic reads U_s or U_t. */
            bool readsPotential() const;

            /** Whether the current heuristic reads w_t. */
            bool readsImportance() const;

            void compute(const informed::ReverseEdgeTerms &terms, informed::ReverseKeyValue &key) const override;
            unsigned int numComponents() const override;
            bool needsPotential() const override;
            bool needsImportance() const override;
            std::string name() const override;

            const heuristic::Heuristic &heuristic() const { return heuristic_; }

        private:
            heuristic::Heuristic heuristic_;
            heuristic::Program program_;
            std::string name_;
        };
    }  // namespace genetic
}  // namespace gitstar
