#include "gitstar/planner/problems/BoxValidityChecker.h"

#include <stdexcept>
#include <utility>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace gitstar
{
    namespace problems
    {
        BoxValidityChecker::BoxValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const BoxWorld> world)
            : ompl::base::StateValidityChecker(si), world_(std::move(world))
        {
            if (!world_)
            {
                throw std::invalid_argument("BoxValidityChecker: no world");
            }
            if (si->getStateDimension() != world_->dimension())
            {
                throw std::invalid_argument("BoxValidityChecker: state space and world differ in dimension");
            }
        }

        bool BoxValidityChecker::isValid(const ompl::base::State *state) const
        {
            return world_->isValid(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }
    }  // namespace problems
}  // namespace gitstar
