#pragma once

#include <functional>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/informed/MotionResolution.h"

namespace gitstar
{
    namespace robot
    {
        /** Discrete motion checking with a workspace guarantee: a motion is cut into the fewest equal steps for
            which an upper bound on how far any point of the robot moves per step (given by the robot) is at most
            the resolution, and every step's end state is checked. Coarse steps are checked before fine ones
            so that blocked motions fail early. As with any discrete checker, an obstacle thinner than the
            resolution can be stepped over; padding by resolution/2 rules that out. Our informed planners check
            edges themselves, at this validator's step count (informed::MotionResolution). */
        class StepMotionValidator : public ompl::base::MotionValidator, public informed::MotionResolution
        {
        public:
            /** Returns an upper bound on the distance (metres) any robot point moves from a to b. */
            using DisplacementBound = std::function<double(const ompl::base::State *, const ompl::base::State *)>;

            StepMotionValidator(const ompl::base::SpaceInformationPtr &si, DisplacementBound bound, double resolution);

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

            double resolution() const { return resolution_; }

            /** Number of steps the motion from s1 to s2 is cut into. */
            unsigned int stepCount(const ompl::base::State *s1, const ompl::base::State *s2) const;

            unsigned int segmentCount(const ompl::base::State *a, const ompl::base::State *b) const override
            {
                return stepCount(a, b);
            }

        private:
            DisplacementBound bound_;
            double resolution_;
        };
    }  // namespace robot
}  // namespace gitstar
