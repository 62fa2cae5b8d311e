// Every built-in scene is solvable: RRT-Connect and our EIT*, given far more time than the paper's budget, find a
// path whose every motion passes our motion validator and whose densely resampled states are all valid.
#include <gtest/gtest.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using gitstar::scene::builtinSceneNames;
    using gitstar::scene::makeSceneProblem;

    void expectCollisionFreePathToTheGoal(ompl::geometric::SimpleSetup &setup, const std::string &scene)
    {
        const auto si = setup.getSpaceInformation();
        auto path = setup.getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u);
        EXPECT_LT(si->distance(path.getStates().front(), setup.getProblemDefinition()->getStartState(0)), 1e-9);
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << scene << " segment " << i;
        }
        // Independent of the motion validator: resample at 0.005 rad in joint space and check every state.
        const double length = path.length();
        path.interpolate(static_cast<unsigned int>(std::ceil(length / 0.005)) + 2);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            ASSERT_TRUE(si->isValid(path.getState(i))) << scene << " state " << i;
        }
        const auto *goal = setup.getProblemDefinition()->getGoal()->as<ompl::base::GoalState>();
        EXPECT_LT(si->distance(path.getStates().back(), goal->getState()), 1e-9);
    }

    class BuiltinScenePlanning : public ::testing::TestWithParam<std::string>
    {
    };

    TEST_P(BuiltinScenePlanning, RrtConnectFindsACollisionFreePath)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const auto problem = makeSceneProblem(GetParam());
        auto setup = problem->makeSetup();
        auto planner = std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation());
        // Short extensions get out of the narrow slot far more often than the default range.
        planner->setRange(0.1);
        setup->setPlanner(planner);
        setup->setup();

        const auto si = setup->getSpaceInformation();
        ASSERT_TRUE(si->isValid(setup->getProblemDefinition()->getStartState(0)));

        const ompl::base::PlannerStatus status = setup->solve(300.0);
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << GetParam();

        expectCollisionFreePathToTheGoal(*setup, GetParam());
    }

    TEST_P(BuiltinScenePlanning, EitStarConnectsEachSceneWithItsGuide)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const auto problem = makeSceneProblem(GetParam());
        auto setup = problem->makeSetup();
        setup->setPlanner(std::make_shared<gitstar::EITstar>(setup->getSpaceInformation()));
        setup->setup();
        // The budget is far above the paper's: this is about solvability on a loaded CI machine, not speed
        // (docs/scenes.md has the timings).
        const auto pdef = setup->getProblemDefinition();
        const ompl::base::PlannerStatus status = setup->solve(
            ompl::base::plannerOrTerminationCondition(ompl::base::timedPlannerTerminationCondition(120.0),
                                                      ompl::base::exactSolnPlannerTerminationCondition(pdef)));
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << GetParam();
        expectCollisionFreePathToTheGoal(*setup, GetParam());
    }

    INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinScenePlanning, ::testing::ValuesIn(builtinSceneNames()),
                             [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
}  // namespace
