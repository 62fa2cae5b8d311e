#pragma once

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** A directed edge of the random geometric graph, named by its endpoints. The forward search orients edges
            from the start towards the goal, the reverse search from the goal towards the start. */
        struct Edge
        {
            StateId source{kNoState};
            StateId target{kNoState};

            bool operator==(const Edge &other) const { return source == other.source && target == other.target; }
        };
    }  // namespace informed
}  // namespace gitstar
