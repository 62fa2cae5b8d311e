#pragma once

#include <cstdint>
#include <vector>

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace features
    {
        /** w_dyn[x]: how often x has appeared among the neighbours the reverse search enumerated when it expanded a
            state (git-star.md §2.5, the paper's Alg. "Dynamic Importance"). Counts survive batches and reverse
            restarts; they are dropped only with the state. */
        class DynamicImportance
        {
        public:
            /** The reverse search expanded a state and enumerated these neighbours. */
            void countExpansion(const informed::StateId *neighbours, std::size_t count)
            {
                for (std::size_t i = 0u; i < count; ++i)
                {
                    const informed::StateId id = neighbours[i];
                    if (id >= counts_.size())
                    {
                        counts_.resize(static_cast<std::size_t>(id) + 1u, 0u);
                    }
                    ++counts_[id];
                }
            }

            /** A state left the graph; its id may come back as a new state, which must start from zero. */
            void forget(informed::StateId id)
            {
                if (id < counts_.size())
                {
                    counts_[id] = 0u;
                }
            }

            void clear() { counts_.clear(); }

            double importance(informed::StateId id) const
            {
                return id < counts_.size() ? static_cast<double>(counts_[id]) : 0.0;
            }

        private:
            std::vector<std::uint32_t> counts_;
        };
    }  // namespace features
}  // namespace gitstar
