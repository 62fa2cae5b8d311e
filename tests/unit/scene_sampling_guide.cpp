// goal_approach / start_retreat: the loader validates them, SceneProblem turns them into collision-free
// waypoints (or says why it cannot), and every kind of sampler a planner asks for hands the waypoints out first.
#include <gtest/gtest.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <Eigen/Geometry>

#include "gitstar/planner/informed/GuidedInformedSampler.h"
#include "gitstar/planner/informed/GuidedPathLengthObjective.h"
#include "gitstar/planner/informed/GuidedStateSampler.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/SceneLoader.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using namespace gitstar;

    std::string shelfWith(const std::string &guideLines)
    {
        std::string yaml = scene::builtinSceneYaml("shelf_insertion");
        const auto at = yaml.find("goal_approach:");
        const auto end = yaml.find('\n', at);
        return yaml.substr(0, at) + guideLines + yaml.substr(end);
    }

    std::string loaderError(const std::string &yaml)
    {
        try
        {
            scene::parseSceneYaml(yaml, ".");
        }
        catch (const scene::SceneLoadError &error)
        {
            return error.what();
        }
        return "(no error)";
    }

    std::string problemError(const std::string &yaml)
    {
        try
        {
            scene::SceneProblem problem(scene::parseSceneYaml(yaml, "."), ".");
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "(no error)";
    }

    std::vector<double> valuesOf(const ompl::base::SpaceInformation &si, const ompl::base::State *state)
    {
        std::vector<double> values;
        si.getStateSpace()->copyToReals(values, state);
        return values;
    }

    Eigen::Vector3d tcpPosition(const scene::SceneProblem &problem, const std::vector<double> &q)
    {
        const auto &chain = *dynamic_cast<const robot::ChainRobot &>(*problem.robot()).chain();
        std::vector<Eigen::Isometry3d> frames(chain.links().size());
        chain.forwardKinematics(q.data(), frames.data());
        return frames[static_cast<std::size_t>(chain.linkIndex("panda_tcp"))].translation();
    }

    TEST(SamplingGuideLoader, ReadsApproachAndRetreat)
    {
        const auto file = scene::parseSceneYaml(
            shelfWith("goal_approach: {link: panda_tcp, direction: [2, 0, 0], distance: 0.08}\n"
                      "start_retreat: {link: panda_hand, direction: [0, 0, 1], frame: link, distance: 0.03}"),
            ".");
        ASSERT_TRUE(file.goalApproach.has_value());
        EXPECT_EQ(file.goalApproach->link, "panda_tcp");
        EXPECT_TRUE(file.goalApproach->direction.isApprox(Eigen::Vector3d::UnitX()));
        EXPECT_FALSE(file.goalApproach->inLinkFrame);
        EXPECT_DOUBLE_EQ(file.goalApproach->distance, 0.08);
        ASSERT_TRUE(file.startRetreat.has_value());
        EXPECT_TRUE(file.startRetreat->inLinkFrame);
        EXPECT_DOUBLE_EQ(file.startRetreat->distance, 0.03);
    }

    TEST(SamplingGuideLoader, NamesTheBadField)
    {
        const std::vector<std::pair<std::string, std::string>> cases{
            {"goal_approach: {direction: [1, 0, 0], distance: 0.1}", "field 'goal_approach.link': missing"},
            {"goal_approach: {link: panda_tcp, distance: 0.1}", "field 'goal_approach.direction': missing"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0, 0]}", "field 'goal_approach.distance': missing"},
            {"goal_approach: {link: panda_tcp, direction: [0, 0, 0], distance: 0.1}",
             "field 'goal_approach.direction': must not be the zero vector"},
            {"goal_approach: {link: panda_tcp, direction: [1, .nan, 0], distance: 0.1}",
             "field 'goal_approach.direction[1]'"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0], distance: 0.1}", "field 'goal_approach.direction'"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0, 0], distance: -0.1}",
             "field 'goal_approach.distance': must be positive"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0, 0], distance: 2}",
             "field 'goal_approach.distance': must be at most 1 m"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0, 0], distance: 0.1, frame: tool}",
             "field 'goal_approach.frame': unknown frame 'tool'"},
            {"goal_approach: {link: panda_tcp, direction: [1, 0, 0], distance: 0.1, speed: 1}",
             "field 'goal_approach.speed': unknown field"},
            {"start_retreat: [1, 0, 0]", "field 'start_retreat': expected a map"},
            {"start_retreat: {link: '', direction: [1, 0, 0], distance: 0.1}",
             "field 'start_retreat.link': expected a non-empty string"},
        };
        for (const auto &[lines, expected] : cases)
        {
            const std::string message = loaderError(shelfWith(lines));
            EXPECT_NE(message.find(expected), std::string::npos) << lines << "\n  gave: " << message;
        }
    }

    TEST(SamplingGuideLoader, OnlyChainRobotsHaveLinks)
    {
        const std::string message = loaderError(R"(
robot: {type: point, lower: [0, 0], upper: [1, 1]}
start: [0.1, 0.1]
goal: [0.9, 0.9]
goal_approach: {link: tip, direction: [1, 0, 0], distance: 0.1}
)");
        EXPECT_NE(message.find("field 'goal_approach': only a chain robot"), std::string::npos) << message;
    }

    TEST(SamplingGuideProblem, NamesAnUnknownLink)
    {
        const std::string message =
            problemError(shelfWith("goal_approach: {link: gripper, direction: [1, 0, 0], distance: 0.05}"));
        EXPECT_NE(message.find("goal_approach.link: the robot has no link 'gripper'"), std::string::npos) << message;
        EXPECT_NE(message.find("panda_tcp"), std::string::npos) << message;
    }

    TEST(SamplingGuideProblem, RefusesAnApproachThatCollides)
    {
        // Arriving from above means the waypoints lie above the goal, and the slot's ceiling is 5 mm above the hand.
        const std::string message =
            problemError(shelfWith("goal_approach: {link: panda_tcp, direction: [0, 0, -1], distance: 0.05}"));
        EXPECT_NE(message.find("goal_approach: the robot collides within"), std::string::npos) << message;
        EXPECT_NE(message.find("5 mm of the goal along the line"), std::string::npos) << message;
    }

    TEST(SamplingGuideProblem, ShelfApproachIsCollisionFreeAndEndsEightCentimetresBack)
    {
        const auto problem =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        ASSERT_TRUE(problem);
        ASSERT_EQ(problem->guide()->paths().size(), 1u);
        const auto &path = problem->guide()->paths().front();
        EXPECT_EQ(path.anchor, informed::GuideAnchor::Goal);
        ASSERT_EQ(path.waypoints.size(), 8u);  // checked every 5 mm, every other one kept

        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<> previous(si->getStateSpace()), current(si->getStateSpace());
        problem->robot()->toState(problem->file().goal, *si, previous.get());
        for (std::size_t i = 0; i < path.waypoints.size(); ++i)
        {
            problem->robot()->toState(path.waypoints[i], *si, current.get());
            EXPECT_TRUE(si->isValid(current.get())) << "waypoint " << i;
            EXPECT_TRUE(si->checkMotion(previous.get(), current.get())) << "motion to waypoint " << i;
            si->copyState(previous.get(), current.get());
        }
        const Eigen::Vector3d offset =
            tcpPosition(*problem, path.waypoints.back()) - tcpPosition(*problem, problem->file().goal);
        EXPECT_LT((offset - Eigen::Vector3d(-0.08, 0.0, 0.0)).norm(), 1e-5) << offset.transpose();
    }

    TEST(SamplingGuideProblem, LinkFrameDirectionIsRotatedByTheRootPose)
    {
        const auto world =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        const auto &chain = *dynamic_cast<const robot::ChainRobot &>(*world->robot()).chain();
        std::vector<Eigen::Isometry3d> frames(chain.links().size());
        chain.forwardKinematics(world->file().goal.data(), frames.data());
        const Eigen::Vector3d inTcp =
            frames[static_cast<std::size_t>(chain.linkIndex("panda_tcp"))].linear().transpose() *
            Eigen::Vector3d::UnitX();
        std::ostringstream lines;
        lines.precision(17);
        lines << "goal_approach: {link: panda_tcp, frame: link, distance: 0.08, direction: [" << inTcp.x() << ", "
              << inTcp.y() << ", " << inTcp.z() << "]}";
        const scene::SceneProblem local(scene::parseSceneYaml(shelfWith(lines.str()), "."), ".");
        const auto &a = world->guide()->paths().front().waypoints;
        const auto &b = local.guide()->paths().front().waypoints;
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            for (std::size_t j = 0; j < a[i].size(); ++j)
            {
                EXPECT_NEAR(a[i][j], b[i][j], 1e-6) << i << "," << j;
            }
        }
    }

    TEST(GuidedSamplers, InformedSamplerHandsOutTheWaypointsFirstAndOnce)
    {
        const auto problem =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        const auto setup = problem->makeSetup();
        const auto pdef = setup->getProblemDefinition();
        const auto *objective =
            dynamic_cast<const informed::GuidedPathLengthObjective *>(pdef->getOptimizationObjective().get());
        ASSERT_NE(objective, nullptr);
        const auto sampler = objective->allocInformedStateSampler(pdef, 100u);
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<> state(si->getStateSpace());
        const auto waypoints = problem->guide()->waypoints();
        const ompl::base::Cost unbounded(std::numeric_limits<double>::infinity());
        for (const auto &waypoint : waypoints)
        {
            ASSERT_TRUE(sampler->sampleUniform(state.get(), unbounded));
            EXPECT_EQ(valuesOf(*si, state.get()), waypoint);
        }
        ASSERT_TRUE(sampler->sampleUniform(state.get(), unbounded));
        EXPECT_NE(valuesOf(*si, state.get()), waypoints.back());
        EXPECT_EQ(dynamic_cast<const informed::GuidedInformedSampler &>(*sampler).pendingWaypoints(), 0u);
    }

    TEST(GuidedSamplers, InformedSamplerSkipsWaypointsThatCannotImproveTheSolution)
    {
        const auto problem =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        const auto setup = problem->makeSetup();
        const auto pdef = setup->getProblemDefinition();
        const auto sampler = pdef->getOptimizationObjective()->allocInformedStateSampler(pdef, 100u);
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<> state(si->getStateSpace());
        // No state beats the straight line from start to goal, so under a bound below it no waypoint may come out.
        const ompl::base::Cost tooLow(1e-3);
        sampler->sampleUniform(state.get(), tooLow);
        EXPECT_EQ(dynamic_cast<const informed::GuidedInformedSampler &>(*sampler).pendingWaypoints(), 0u);
        for (const auto &waypoint : problem->guide()->waypoints())
        {
            EXPECT_NE(valuesOf(*si, state.get()), waypoint);
        }
    }

    TEST(GuidedSamplers, StateSpaceSamplerHandsOutTheWaypointsFirst)
    {
        const auto problem =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        const auto sampler = si->allocStateSampler();
        ASSERT_NE(dynamic_cast<informed::GuidedStateSampler *>(sampler.get()), nullptr);
        ompl::base::ScopedState<> state(si->getStateSpace());
        for (const auto &waypoint : problem->guide()->waypoints())
        {
            sampler->sampleUniform(state.get());
            EXPECT_EQ(valuesOf(*si, state.get()), waypoint);
        }
        sampler->sampleUniform(state.get());
        EXPECT_TRUE(si->satisfiesBounds(state.get()));
    }

    TEST(GuidedSamplers, WithoutGuideTheProblemUsesPlainSamplers)
    {
        const auto guided =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        const auto plain = std::dynamic_pointer_cast<const scene::SceneProblem>(guided->withoutGuide());
        ASSERT_TRUE(plain);
        EXPECT_TRUE(plain->guide()->empty());
        EXPECT_FALSE(plain->file().goalApproach.has_value());
        const auto setup = plain->makeSetup();
        EXPECT_EQ(dynamic_cast<const informed::GuidedPathLengthObjective *>(
                      setup->getProblemDefinition()->getOptimizationObjective().get()),
                  nullptr);
        EXPECT_EQ(dynamic_cast<informed::GuidedStateSampler *>(setup->getSpaceInformation()->allocStateSampler().get()),
                  nullptr);
        // The guided original is untouched.
        EXPECT_FALSE(guided->guide()->empty());
    }

    TEST(GuidedSamplers, GuideWithoutAnAnchorKeepsTheOtherPaths)
    {
        const informed::SamplingGuide guide(
            {{informed::GuideAnchor::Start, {{1.0}, {2.0}}}, {informed::GuideAnchor::Goal, {{3.0}}}});
        EXPECT_EQ(guide.waypoints(), (std::vector<std::vector<double>>{{1.0}, {2.0}, {3.0}}));
        EXPECT_EQ(guide.without(informed::GuideAnchor::Start)->waypoints(), (std::vector<std::vector<double>>{{3.0}}));
        EXPECT_TRUE(guide.without(informed::GuideAnchor::Start)->without(informed::GuideAnchor::Goal)->empty());
    }
}  // namespace
