// The built-in arm and scenes: the embedded copies equal the files in planner/robots and planner/scenes,
// every scene's start and goal is collision-free, and shelf_insertion's slot is as tight as documented.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainCollisionChecker.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/scene/SceneLoader.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using namespace gitstar;

    std::string readSource(const std::string &relative)
    {
        std::ifstream in(std::string(GITSTAR_SOURCE_DIR) + "/" + relative);
        EXPECT_TRUE(in.good()) << relative;
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    TEST(BuiltinFiles, EmbeddedUrdfEqualsTheFile)
    {
        EXPECT_EQ(robot::builtinArmUrdf(), readSource("planner/robots/gitstar_panda7.urdf"));
    }

    TEST(BuiltinFiles, EmbeddedScenesEqualTheFiles)
    {
        ASSERT_EQ(scene::builtinSceneNames(),
                  (std::vector<std::string>{"cup_placement", "shelf_insertion", "kitchen"}));
        for (const auto &name : scene::builtinSceneNames())
        {
            EXPECT_EQ(scene::builtinSceneYaml(name), readSource("planner/scenes/" + name + ".yaml")) << name;
        }
        EXPECT_EQ(scene::builtinSceneYaml("no_such_scene"), "");
    }

    class BuiltinScene : public ::testing::TestWithParam<std::string>
    {
    };

    TEST_P(BuiltinScene, StartAndGoalAreCollisionFree)
    {
        const auto problem = scene::makeSceneProblem(GetParam());
        EXPECT_EQ(problem->name(), GetParam());
        EXPECT_EQ(problem->dimension(), 7u);
        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        const auto pdef = setup->getProblemDefinition();
        ompl::base::ScopedState<> goal(si->getStateSpace());
        const auto sceneProblem = std::dynamic_pointer_cast<const scene::SceneProblem>(problem);
        sceneProblem->robot()->toState(sceneProblem->file().goal, *si, goal.get());
        EXPECT_TRUE(si->isValid(pdef->getStartState(0)));
        EXPECT_TRUE(si->isValid(goal.get()));
    }

    TEST_P(BuiltinScene, ProblemsFromFilesEqualBuiltins)
    {
        const auto builtin = std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem(GetParam()));
        const auto fromFile = std::dynamic_pointer_cast<const scene::SceneProblem>(
            scene::makeSceneProblem(std::string(GITSTAR_SOURCE_DIR) + "/planner/scenes/" + GetParam() + ".yaml"));
        EXPECT_EQ(builtin->file().scene->hash(), fromFile->file().scene->hash());
        EXPECT_EQ(builtin->label(), fromFile->label());
    }

    INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinScene, ::testing::ValuesIn(scene::builtinSceneNames()),
                             [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });

    TEST(BuiltinScenes, Budgets)
    {
        EXPECT_DOUBLE_EQ(scene::makeSceneProblem("cup_placement")->defaultBudget(), 1.0);
        EXPECT_DOUBLE_EQ(scene::makeSceneProblem("shelf_insertion")->defaultBudget(), 5.0);
        EXPECT_DOUBLE_EQ(scene::makeSceneProblem("kitchen")->defaultBudget(), 10.0);
        EXPECT_THROW(scene::makeSceneProblem("no_such_scene"), std::invalid_argument);
    }

    /** The shelf_insertion goal checked with the given link padding. */
    robot::CollisionReport shelfGoal(double padding, double *clearance = nullptr)
    {
        scene::SceneFile file = scene::parseSceneYaml(scene::builtinSceneYaml("shelf_insertion"));
        file.robot.padding = padding;
        const auto geometry = scene::FclGeometry::build(file.scene);
        const auto model =
            std::dynamic_pointer_cast<const robot::ChainRobot>(robot::makeRobotModel(file.robot, geometry));
        // Only the slot matters here; padding also brings link 0 and link 2 together in this configuration.
        robot::ChainCollisionChecker checker(model->chain(), geometry, false);
        if (clearance != nullptr)
        {
            *clearance = checker.clearance(file.goal.data());
        }
        return checker.report(file.goal.data());
    }

    TEST(ShelfInsertion, GoalFitsTheSlotWithFiveMillimetres)
    {
        double clearance = 0.0;
        EXPECT_FALSE(shelfGoal(0.0, &clearance).collides);
        // The palm sits 5 mm below the slot ceiling and 5 mm above the shelf board (to IK precision).
        EXPECT_GT(clearance, 0.0049);
        EXPECT_LE(clearance, 0.005 + 1e-4);
        RecordProperty("goal_clearance_m", std::to_string(clearance));
        EXPECT_FALSE(shelfGoal(0.0045).collides);
        const auto padded = shelfGoal(0.0055);
        EXPECT_TRUE(padded.collides);
        EXPECT_EQ(padded.link, "panda_hand");
    }
}  // namespace
