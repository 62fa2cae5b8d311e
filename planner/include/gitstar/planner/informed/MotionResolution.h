#pragma once

#include <ompl/base/State.h>

namespace gitstar
{
    namespace informed
    {
        /** Implemented by a motion validator that cuts motions into equal steps by a rule of its own (for a robot
            arm: how far any point of the robot moves), rather than by the state space's longest valid segment.
            The engine checks edges itself, sparsely and resumably, so it needs the validator's step count to
            check at the validator's resolution; without this interface it uses StateSpace::validSegmentCount,
            which is what OMPL's DiscreteMotionValidator uses. */
        class MotionResolution
        {
        public:
            virtual ~MotionResolution() = default;

            /** Number of equal steps (at least 1) the motion from a to b is checked in. */
            virtual unsigned int segmentCount(const ompl::base::State *a, const ompl::base::State *b) const = 0;
        };
    }  // namespace informed
}  // namespace gitstar
