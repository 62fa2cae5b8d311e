#include "gitstar/planner/problems/BoxProblem.h"

#include <stdexcept>
#include <utility>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/problems/BoxValidityChecker.h"

namespace gitstar
{
    namespace problems
    {
        BoxProblem::BoxProblem(BoxProblemDefinition definition) : definition_(std::move(definition))
        {
            const BoxWorld &world = *definition_.world;
            if (definition_.start.size() != world.dimension() || definition_.goal.size() != world.dimension())
            {
                throw std::invalid_argument("BoxProblem: start or goal has the wrong dimension");
            }
            if (!world.isValid(definition_.start.data()) || !world.isValid(definition_.goal.data()))
            {
                throw std::invalid_argument("BoxProblem: start or goal is invalid in " + definition_.label);
            }
        }

        ompl::geometric::SimpleSetupPtr BoxProblem::makeSetup() const
        {
            namespace ob = ompl::base;
            const BoxWorld &world = *definition_.world;
            const unsigned int n = world.dimension();

            auto space = std::make_shared<ob::RealVectorStateSpace>(n);
            ob::RealVectorBounds bounds(n);
            bounds.low = world.lowerBounds();
            bounds.high = world.upperBounds();
            space->setBounds(bounds);

            auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
            const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
            setup->setStateValidityChecker(std::make_shared<BoxValidityChecker>(si, definition_.world));
            si->setStateValidityCheckingResolution(definition_.resolution);

            ob::ScopedState<ob::RealVectorStateSpace> start(space);
            ob::ScopedState<ob::RealVectorStateSpace> goal(space);
            for (unsigned int d = 0u; d < n; ++d)
            {
                start[d] = definition_.start[d];
                goal[d] = definition_.goal[d];
            }
            setup->setStartAndGoalStates(start, goal);

            // A threshold of 0 can never be met by a path length, so optimising planners use their whole budget.
            auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            objective->setCostThreshold(ob::Cost(0.0));
            setup->setOptimizationObjective(objective);

            si->setup();
            return setup;
        }
    }  // namespace problems
}  // namespace gitstar
