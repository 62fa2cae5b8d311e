// EIT* on the product's benchmark problems (gitstar::problems::makeProblem): solved within the paper's budgets
// (generously multiplied for a loaded machine), with paths valid at the problem's resolution.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/problems/Problem.h"

using namespace gitstar;

namespace
{
    void solvesProblem(const std::string &name, unsigned int dimension, double budget)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        problems::ProblemSpec spec;
        spec.name = name;
        spec.dimension = dimension;
        const auto problem = problems::makeProblem(spec);
        auto setup = problem->makeSetup();
        auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
        setup->setPlanner(planner);
        setup->setup();
        std::vector<double> costs;
        setup->getProblemDefinition()->setIntermediateSolutionCallback(
            [&costs](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                     const ompl::base::Cost cost) { costs.push_back(cost.value()); });
        ASSERT_EQ(setup->solve(ompl::base::timedPlannerTerminationCondition(budget)),
                  ompl::base::PlannerStatus::EXACT_SOLUTION)
            << problem->label();
        auto &path = setup->getSolutionPath();
        const auto &si = setup->getSpaceInformation();
        EXPECT_LT(si->distance(path.getState(0), setup->getProblemDefinition()->getStartState(0)), 1e-12);
        EXPECT_TRUE(setup->getProblemDefinition()->getGoal()->isSatisfied(path.getStates().back()));
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << problem->label() << " " << i;
        }
        for (std::size_t i = 1; i < costs.size(); ++i)
        {
            EXPECT_LT(costs[i], costs[i - 1]);
        }
    }
}  // namespace

TEST(EitstarProblems, DividingWallsR4)
{
    solvesProblem("dividing_walls", 4u, 3.0);
}

TEST(EitstarProblems, DividingWallsR8)
{
    solvesProblem("dividing_walls", 8u, 6.0);
}

TEST(EitstarProblems, GoalEnclosureR4)
{
    solvesProblem("goal_enclosure", 4u, 3.0);
}

TEST(EitstarProblems, RandomRectanglesR4)
{
    solvesProblem("random_rectangles", 4u, 3.0);
}

TEST(EitstarProblems, DividingWallsR2)
{
    solvesProblem("dividing_walls", 2u, 3.0);
}
