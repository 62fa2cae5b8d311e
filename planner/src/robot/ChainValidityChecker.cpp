#include "gitstar/planner/robot/ChainValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace gitstar
{
    namespace robot
    {
        ChainValidityChecker::ChainValidityChecker(const ompl::base::SpaceInformationPtr &si, KinematicChainPtr chain,
                                                   scene::FclGeometryPtr geometry, bool selfCollision)
            : ompl::base::StateValidityChecker(si), checker_(std::move(chain), std::move(geometry), selfCollision)
        {
            specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
        }

        bool ChainValidityChecker::isValid(const ompl::base::State *state) const
        {
            return si_->satisfiesBounds(state) &&
                   checker_.isCollisionFree(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }

        double ChainValidityChecker::clearance(const ompl::base::State *state) const
        {
            return checker_.clearance(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }
    }  // namespace robot
}  // namespace gitstar
