#pragma once

#include <ompl/base/StateValidityChecker.h>

#include "gitstar/planner/robot/ChainCollisionChecker.h"

namespace gitstar
{
    namespace robot
    {
        /** OMPL validity checker for a kinematic chain in a RealVectorStateSpace of its joint values: in bounds
            and collision-free (scene and self). It owns a ChainCollisionChecker, whose buffers isValid() reuses,
            so one instance must only be used by one thread at a time; every SpaceInformation gets its own. */
        class ChainValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            ChainValidityChecker(const ompl::base::SpaceInformationPtr &si, KinematicChainPtr chain,
                                 scene::FclGeometryPtr geometry, bool selfCollision);

            bool isValid(const ompl::base::State *state) const override;

            /** Distance from the robot to the scene obstacles (FCL distance; self-distance is not included). */
            double clearance(const ompl::base::State *state) const override;

        private:
            mutable ChainCollisionChecker checker_;
        };
    }  // namespace robot
}  // namespace gitstar
