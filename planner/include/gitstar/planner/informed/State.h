#pragma once

#include <vector>

#include <ompl/base/State.h>

#include "gitstar/planner/informed/EdgeRecord.h"
#include "gitstar/planner/informed/Types.h"
#include "gitstar/planner/informed/Vertex.h"

namespace gitstar
{
    namespace informed
    {
        /** One neighbour of a state, with the a-priori edge data that both searches need, computed once per
            neighbour query instead of once per queue insertion. */
        struct Neighbour
        {
            StateId id{kNoState};
            /** Metric distance (what the neighbourhood is defined by). */
            double distance{0.0};
            /** ĉ: admissible edge cost. */
            double costHeuristic{0.0};
            /** Number of segments at full resolution (the motion validator's MotionResolution, else
             * StateSpace::validSegmentCount). */
            std::uint32_t segments{1u};
        };

        /** A sample, start or goal of the random geometric graph, with everything both searches store per state.
            States live in a vector indexed by StateId; the OMPL state is owned by the graph. */
        struct State
        {
            ompl::base::State *raw{nullptr};
            bool alive{false};
            bool isStart{false};
            bool isGoal{false};

            /** ĝ: a-priori lower bound on the cost-to-come (min over starts of ĉ). */
            double costToComeLowerBound{0.0};
            /** ĥ_0: a-priori lower bound on the cost-to-go. */
            double costToGoLowerBound{0.0};
            /** d̄: a-priori lower bound on the effort-to-come (min over starts of the segment count). */
            Effort effortToComeLowerBound{0u};

            ForwardVertex forward;
            ReverseVertex reverse;

            /** The graph epoch in which this state was added. */
            std::uint64_t addedTag{0u};
            /** Cached RGG neighbours, valid while neighbourTag equals the graph's epoch. */
            std::uint64_t neighbourTag{0u};
            std::vector<Neighbour> neighbours;
            /** The unfiltered nearestK - 1 nearest other states, sorted by distance, and that nearestK (which may
                exceed the graph's current k): the basis for updating the neighbourhood incrementally when a batch
                only adds states. */
            std::vector<Neighbour> nearest;
            unsigned int nearestK{0u};

            /** What is known about edges to other states (symmetric with the neighbour's copy). */
            std::vector<EdgeRecord> edges;

            /** Scratch stamp for deduplicating neighbour lists without a hash set. */
            std::uint32_t stamp{0u};
        };
    }  // namespace informed
}  // namespace gitstar
