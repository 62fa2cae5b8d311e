// Rigid bodies in SE(2)/SE(3), the point robot in R^n and the motion validator's resolution guarantee.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "gitstar/planner/robot/StepMotionValidator.h"
#include "gitstar/planner/scene/SceneLoader.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using namespace gitstar;

    const char *rigidScene = R"(
name: rigid
resolution: 0.01
robot:
  type: rigid_body
  space: @SPACE@
  lower: [-1, -1, -1]
  upper: [1, 1, 1]
  height: 0.1
  shapes:
    - {type: box, size: [0.4, 0.1, 0.1]}
    - {type: sphere, radius: 0.05, pose: {position: [0.2, 0, 0]}}
start: @START@
goal: @GOAL@
objects:
  - name: wall
    pose: {position: [0, 0, 0.1]}
    shapes:
      - {type: box, size: [0.1, 1.2, 1]}
)";

    std::string replaced(std::string text, const std::string &key, const std::string &value)
    {
        text.replace(text.find(key), key.size(), value);
        return text;
    }

    std::shared_ptr<const scene::SceneProblem> rigidProblem(const std::string &space, const std::string &start,
                                                            const std::string &goal)
    {
        const std::string yaml =
            replaced(replaced(replaced(rigidScene, "@SPACE@", space), "@START@", start), "@GOAL@", goal);
        return std::make_shared<const scene::SceneProblem>(scene::parseSceneYaml(yaml), ".");
    }

    bool validAt(const scene::SceneProblem &problem, const std::vector<double> &values)
    {
        const auto setup = problem.makeSetup();
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<> state(si->getStateSpace());
        problem.robot()->toState(values, *si, state.get());
        return si->isValid(state.get());
    }

    TEST(RigidBody, Se2BodyAgainstAWall)
    {
        const auto problem = rigidProblem("se2", "[-0.6, 0, 0]", "[0.6, 0, 0]");
        EXPECT_EQ(problem->dimension(), 3u);
        // The bar's far end (sphere tip at x + 0.25) reaches the wall face at x = -0.05.
        EXPECT_TRUE(validAt(*problem, {-0.31, 0.0, 0.0}));
        EXPECT_FALSE(validAt(*problem, {-0.29, 0.0, 0.0}));
        // Turned by 90 degrees the bar is short in x: 0.05 + 0.05 + margin.
        EXPECT_TRUE(validAt(*problem, {-0.11, 0.0, M_PI / 2}));
        EXPECT_FALSE(validAt(*problem, {1.2, 0.0, 0.0}));  // out of bounds
    }

    TEST(RigidBody, Se3BodyAndPlanningAroundTheWall)
    {
        const auto problem = rigidProblem("se3", "[-0.6, 0, 0.2, 1, 0, 0, 0]", "[0.6, 0, 0.2, 1, 0, 0, 0]");
        EXPECT_EQ(problem->dimension(), 7u);
        // Above the wall (top at 0.6) the body is free.
        EXPECT_TRUE(validAt(*problem, {0.0, 0.0, 0.7, 1, 0, 0, 0}));
        EXPECT_FALSE(validAt(*problem, {0.0, 0.0, 0.2, 1, 0, 0, 0}));
        // Rotated about y by 90 degrees, the bar stands upright.
        const double h = std::sqrt(0.5);
        EXPECT_FALSE(validAt(*problem, {0.0, 0.0, 0.8, h, 0, h, 0}));
        EXPECT_THROW(validAt(*problem, {0.0, 0.0, 0.8, 1, 1, 0, 0}), std::invalid_argument);

        auto setup = problem->makeSetup();
        setup->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));
        ASSERT_EQ(setup->solve(60.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        const auto &path = setup->getSolutionPath();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(setup->getSpaceInformation()->checkMotion(path.getState(i), path.getState(i + 1)));
        }
    }

    const char *pointScene = R"(
name: points
resolution: 0.001
robot:
  type: point
  lower: [0, 0, 0, 0]
  upper: [1, 1, 1, 1]
  boxes:
    - {lower: [0.4, 0, 0, 0], upper: [0.45, 1, 1, 0.9]}
start: [0.1, 0.5, 0.5, 0.5]
goal: [0.9, 0.5, 0.5, 0.5]
)";

    TEST(PointRobot, BoxWorldInFourDimensions)
    {
        const auto problem = std::make_shared<const scene::SceneProblem>(scene::parseSceneYaml(pointScene), ".");
        EXPECT_EQ(problem->dimension(), 4u);
        EXPECT_TRUE(validAt(*problem, {0.1, 0.5, 0.5, 0.5}));
        EXPECT_FALSE(validAt(*problem, {0.42, 0.5, 0.5, 0.5}));
        EXPECT_FALSE(validAt(*problem, {0.45, 0.5, 0.5, 0.9}));  // boundary counts as obstacle
        EXPECT_TRUE(validAt(*problem, {0.42, 0.5, 0.5, 0.95}));  // over the wall in the 4th dimension

        auto setup = problem->makeSetup();
        setup->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));
        ASSERT_EQ(setup->solve(60.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        const auto &path = setup->getSolutionPath();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(setup->getSpaceInformation()->isValid(path.getState(i)));
        }
    }

    TEST(StepMotionValidator, StepsAreAtMostTheResolution)
    {
        const auto problem = std::make_shared<const scene::SceneProblem>(scene::parseSceneYaml(pointScene), ".");
        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        const auto validator = std::dynamic_pointer_cast<robot::StepMotionValidator>(si->getMotionValidator());
        ASSERT_NE(validator, nullptr);
        EXPECT_DOUBLE_EQ(validator->resolution(), 0.001);
        ompl::base::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
        problem->robot()->toState({0.1, 0.5, 0.5, 0.5}, *si, a.get());
        problem->robot()->toState({0.9, 0.5, 0.5, 0.5}, *si, b.get());
        EXPECT_EQ(validator->stepCount(a.get(), b.get()), 800u);
        EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
        // The wall is 0.05 thick: the last valid point is just before x = 0.4.
        std::pair<ompl::base::State *, double> lastValid(si->allocState(), 0.0);
        EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_NEAR(lastValid.second * 0.8 + 0.1, 0.4, 0.001 + 1e-9);
        EXPECT_LT(lastValid.first->as<ompl::base::RealVectorStateSpace::StateType>()->values[0], 0.4);
        si->freeState(lastValid.first);
        // Over the wall through the fourth dimension.
        problem->robot()->toState({0.1, 0.5, 0.5, 0.95}, *si, a.get());
        problem->robot()->toState({0.9, 0.5, 0.5, 0.95}, *si, b.get());
        EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    }
}  // namespace
