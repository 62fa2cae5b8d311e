#pragma once

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** What collision checking has learnt about an undirected edge. */
        enum class EdgeStatus : std::uint8_t
        {
            /** Checked at some sparse resolution only (or not at all). */
            Unknown,
            /** Checked at full resolution and valid: the whitelist. */
            Valid,
            /** Found to contain an invalid state: the blacklist. */
            Invalid
        };

        /** One endpoint's memory of an edge to a neighbour. The graph keeps the record in both endpoints so
            either can answer, and writes both copies together. */
        struct EdgeRecord
        {
            StateId neighbour{kNoState};
            /** How many positions of the edge's bisection schedule were checked and found valid. Because every
                sparse level checks a prefix of the same schedule, this one number is the edge's whole history. */
            std::uint32_t checksDone{0u};
            EdgeStatus status{EdgeStatus::Unknown};
        };
    }  // namespace informed
}  // namespace gitstar
