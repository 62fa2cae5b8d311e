#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gitstar/planner/problems/BoxWorld.h"
#include "gitstar/planner/problems/Problem.h"

namespace gitstar
{
    namespace problems
    {
        /** Everything that defines a problem in a box world: what DividingWalls, RandomRectangles and
            GoalEnclosure produce. */
        struct BoxProblemDefinition
        {
            std::string name;
            std::string label;
            std::shared_ptr<const BoxWorld> world;
            std::vector<double> start;
            std::vector<double> goal;
            /** Time budget in seconds. */
            double budget{1.0};
            /** Validity-checking resolution as a fraction of the maximum extent. */
            double resolution{5e-6};
        };

        /** A Problem over a BoxWorld in a RealVectorStateSpace with the world's bounds, a path-length objective
            whose cost threshold is 0, and one start and one goal state. */
        class BoxProblem : public Problem
        {
        public:
            /** Throws std::invalid_argument if the start or goal is invalid in the world. */
            explicit BoxProblem(BoxProblemDefinition definition);

            std::string name() const override { return definition_.name; }

            std::string label() const override { return definition_.label; }

            unsigned int dimension() const override { return definition_.world->dimension(); }

            double defaultBudget() const override { return definition_.budget; }

            /** A new SimpleSetup whose SpaceInformation is set up. No planner is chosen: callers set one (the
                benchmark runner does), otherwise SimpleSetup picks its default when it is solved. */
            ompl::geometric::SimpleSetupPtr makeSetup() const override;

            double resolution() const { return definition_.resolution; }

            const BoxWorld &world() const { return *definition_.world; }

            std::shared_ptr<const BoxWorld> sharedWorld() const { return definition_.world; }

            const std::vector<double> &start() const { return definition_.start; }

            const std::vector<double> &goal() const { return definition_.goal; }

        private:
            BoxProblemDefinition definition_;
        };
    }  // namespace problems
}  // namespace gitstar
