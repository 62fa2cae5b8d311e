#pragma once

#include <vector>

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** A state's place in the forward tree (start -> goal). The tree persists across batches; a state is in it
            iff its cost-to-come is finite. */
        struct ForwardVertex
        {
            /** g_F: cost-to-come through the forward tree. */
            double costToCome{kInfiniteCost};
            /** True cost of the edge from the parent. */
            double edgeCost{0.0};
            StateId parent{kNoState};
            std::vector<StateId> children;
        };

        /** A state's place in the reverse tree (goal -> start). The reverse tree is rebuilt from scratch at every
            restart, so these values are only meaningful while inTree is set. */
        struct ReverseVertex
        {
            bool inTree{false};
            /** Expanded in the current reverse search. */
            bool closed{false};
            /** ĥ: adaptive admissible cost-to-go. */
            double admissibleCostToGo{kInfiniteCost};
            /** h̃: adaptive best-estimate cost-to-go. */
            double estimatedCostToGo{kInfiniteCost};
            /** ē: adaptive effort-to-go, remaining checks to a goal along the reverse tree. */
            Effort effortToGo{kUnknownEffort};
            StateId parent{kNoState};
            std::vector<StateId> children;
        };
    }  // namespace informed
}  // namespace gitstar
