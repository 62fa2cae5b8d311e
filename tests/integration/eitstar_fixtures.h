#pragma once

// Small, self-contained planning problems for the EIT* tests and microbenchmarks: unit hypercubes with
// axis-aligned box obstacles and free-space "anti-obstacles", checked by a tiny validity checker.

#include <memory>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

namespace gitstar
{
    namespace eitstar_test
    {
        /** An axis-aligned box given by its lower and upper corners (inclusive). */
        struct Box
        {
            std::vector<double> lower;
            std::vector<double> upper;

            bool contains(const double *x) const
            {
                for (std::size_t i = 0u; i < lower.size(); ++i)
                {
                    if (x[i] < lower[i] || x[i] > upper[i])
                    {
                        return false;
                    }
                }
                return true;
            }
        };

        /** A box centred at c with full widths w. */
        inline Box boxAround(const std::vector<double> &centre, const std::vector<double> &widths)
        {
            Box box;
            for (std::size_t i = 0u; i < centre.size(); ++i)
            {
                box.lower.push_back(centre[i] - widths[i] / 2.0);
                box.upper.push_back(centre[i] + widths[i] / 2.0);
            }
            return box;
        }

        /** Valid iff inside some free box or inside no obstacle (bounds are checked by OMPL's satisfiesBounds). */
        class BoxWorldChecker : public ompl::base::StateValidityChecker
        {
        public:
            BoxWorldChecker(const ompl::base::SpaceInformationPtr &si, std::vector<Box> obstacles,
                            std::vector<Box> freeBoxes)
                : ompl::base::StateValidityChecker(si), obstacles_(std::move(obstacles)), free_(std::move(freeBoxes))
            {
            }

            bool isValid(const ompl::base::State *state) const override
            {
                const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                for (const Box &box : free_)
                {
                    if (box.contains(x))
                    {
                        return true;
                    }
                }
                for (const Box &box : obstacles_)
                {
                    if (box.contains(x))
                    {
                        return false;
                    }
                }
                return true;
            }

        private:
            std::vector<Box> obstacles_;
            std::vector<Box> free_;
        };

        /** A planning problem in [0,1]^n. */
        struct World
        {
            unsigned int dimension{2u};
            std::vector<Box> obstacles;
            std::vector<Box> freeBoxes;
            std::vector<double> start;
            std::vector<double> goal;
        };

        /** A ready SimpleSetup for a world: path length with threshold 0 (never satisfied), given resolution. */
        inline ompl::geometric::SimpleSetupPtr makeSetup(const World &world, double resolution = 1e-3)
        {
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(world.dimension);
            space->setBounds(0.0, 1.0);
            auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
            const auto &si = setup->getSpaceInformation();
            setup->setStateValidityChecker(std::make_shared<BoxWorldChecker>(si, world.obstacles, world.freeBoxes));
            si->setStateValidityCheckingResolution(resolution);
            ompl::base::ScopedState<> start(space), goal(space);
            for (unsigned int i = 0u; i < world.dimension; ++i)
            {
                start[i] = world.start[i];
                goal[i] = world.goal[i];
            }
            setup->setStartAndGoalStates(start, goal);
            auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
            objective->setCostThreshold(ompl::base::Cost(0.0));
            setup->setOptimizationObjective(objective);
            return setup;
        }

        /** Obstacle-free cube, start (0.1,...), goal (0.9,...). */
        inline World emptyCube(unsigned int n)
        {
            World world;
            world.dimension = n;
            world.start.assign(n, 0.1);
            world.goal.assign(n, 0.9);
            return world;
        }

        /** One wall normal to x0 at 0.5 (thickness 0.1) with a gap of width `gap` around x1 = 0.8. */
        inline World wallWithGap(unsigned int n, double gap = 0.1)
        {
            World world = emptyCube(n);
            world.start.assign(n, 0.5);
            world.goal.assign(n, 0.5);
            world.start[0] = 0.1;
            world.goal[0] = 0.9;
            std::vector<double> centre(n, 0.5), widths(n, 2.0);
            widths[0] = 0.1;
            world.obstacles.push_back(boxAround(centre, widths));
            std::vector<double> gapCentre(n, 0.5), gapWidths(n, 2.0);
            gapCentre[1] = 0.8;
            gapWidths[0] = 0.2;
            gapWidths[1] = gap;
            world.freeBoxes.push_back(boxAround(gapCentre, gapWidths));
            return world;
        }

        /** The benchmark suite's Dividing Walls (benchmark-problems.md): three walls, six gaps. */
        inline World dividingWalls(unsigned int n)
        {
            World world;
            world.dimension = n;
            world.start.assign(n, 0.5);
            world.goal.assign(n, 0.5);
            world.start[0] = 0.05;
            world.goal[0] = 0.95;
            const double wallCentres[] = {0.25, 0.5, 0.75};
            const double wallWidths[] = {0.05, 0.10, 0.05};
            for (int i = 0; i < 3; ++i)
            {
                std::vector<double> centre(n, 0.5), widths(n, 2.0);
                centre[0] = wallCentres[i];
                widths[0] = wallWidths[i];
                world.obstacles.push_back(boxAround(centre, widths));
            }
            const double gapWidths[] = {0.05, 0.03, 0.01, 0.01, 0.03, 0.05};
            for (int k = 1; k <= 6; ++k)
            {
                std::vector<double> centre(n, 0.5), widths(n, 2.0);
                centre[1] = static_cast<double>(k) / 7.0;
                widths[1] = gapWidths[k - 1];
                world.freeBoxes.push_back(boxAround(centre, widths));
            }
            return world;
        }
    }  // namespace eitstar_test
}  // namespace gitstar
