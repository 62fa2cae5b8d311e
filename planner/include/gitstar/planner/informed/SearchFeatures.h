#pragma once

#include <cstddef>
#include <memory>

#include <ompl/base/State.h>

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** An optional observer of the engine that can also answer per-state queries. GIT* uses it for its
            artificial potential field (from invalid samples) and dynamic importance (from reverse expansions)
            without the engine knowing about either. All notifications come from the planning thread. */
        class SearchFeatures
        {
        public:
            virtual ~SearchFeatures() = default;

            /** A drawn sample failed the validity check. The state is a scratch buffer: copy it to keep it. */
            virtual void onInvalidSample(const ompl::base::State * /*state*/) {}

            /** A valid state (sample, start or goal) entered the graph under this id. The state stays valid until
                onStateRemoved(id). */
            virtual void onStateAdded(StateId /*id*/, const ompl::base::State * /*state*/) {}

            /** The reverse search expanded a state and enumerated these neighbours (RGG neighbours plus tree
                neighbours, without known-invalid edges). */
            virtual void onReverseExpansion(StateId /*source*/, const StateId * /*neighbours*/, std::size_t /*count*/)
            {
            }

            /** A state was pruned; its id may be reused by a later onStateAdded. */
            virtual void onStateRemoved(StateId /*id*/) {}

            /** The planner forgot everything (clear() or a new problem). */
            virtual void onClear() {}

            /** U: potential of a state, read when a key needs it. */
            virtual double potential(StateId /*id*/) const { return 0.0; }

            /** w: dynamic importance of a state, read when a key needs it. */
            virtual double importance(StateId /*id*/) const { return 0.0; }
        };

        using SearchFeaturesPtr = std::shared_ptr<SearchFeatures>;
    }  // namespace informed
}  // namespace gitstar
