// The built-in 7-DoF arm in a scene the client sends, through the real gitstar-server: it plans around a box
// with a collision-free path, in the arm's joint names, and an unknown built-in robot is NOT_FOUND.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/scene/FclGeometry.h"
#include "gitstar/planner/scene/Scene.h"
#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    /** A 20 cm cube in front of the arm, between the two configurations below. */
    constexpr double kBoxX = 0.55;
    constexpr double kBoxZ = 0.45;
    constexpr double kBoxSize = 0.2;

    v1::Scene boxScene()
    {
        v1::Scene scene;
        scene.set_name("arm-and-box");
        auto *box = scene.add_objects();
        box->set_id("box");
        box->mutable_pose()->set_x(kBoxX);
        box->mutable_pose()->set_z(kBoxZ);
        box->mutable_box()->set_size_x(kBoxSize);
        box->mutable_box()->set_size_y(kBoxSize);
        box->mutable_box()->set_size_z(kBoxSize);
        return scene;
    }

    /** The same arm and box in the planner library, checked with motion steps of 2 mm. */
    ompl::base::SpaceInformationPtr referenceSpace()
    {
        scene::SceneObject box;
        box.name = "box";
        box.pose.position = Eigen::Vector3d(kBoxX, 0.0, kBoxZ);
        box.shapes.push_back(scene::Shape{scene::Box{Eigen::Vector3d(kBoxSize, kBoxSize, kBoxSize)}, scene::Pose{}});
        robot::ChainOptions options;
        options.allowedCollisions = robot::builtinArmAllowedCollisions();
        robot::ChainRobot arm(robot::KinematicChain::fromUrdf(robot::builtinArmUrdf(), options),
                              scene::FclGeometry::build(scene::Scene::create({box})), true);
        return arm.makeSpaceInformation(0.002);
    }

    v1::PlanRequest armRequest(const std::vector<double> &start, const std::vector<double> &goal)
    {
        v1::PlanRequest request;
        *request.mutable_scene() = boxScene();
        request.mutable_robot()->set_builtin(robot::builtinArmName);
        for (const double q : start)
        {
            request.mutable_start_state()->add_positions(q);
        }
        auto *configuration = request.add_goals()->mutable_joint_configuration();
        for (const double q : goal)
        {
            configuration->add_positions(q);
        }
        request.set_allowed_planning_time(5.0);
        request.set_cost_threshold(0.0);
        return request;
    }

    grpc::Status planExpectingRefusal(ServerProcess &server, const v1::PlanRequest &request)
    {
        std::vector<v1::PlanUpdate> updates;
        return server.client().plan(request, updates);
    }
}  // namespace

TEST(ServiceBuiltinArmScene, TheBuiltinArmPlansAroundABoxInTheClientsScene)
{
    const auto si = referenceSpace();
    const unsigned int n = si->getStateDimension();
    ASSERT_EQ(n, 7u);
    // Arm pointing forward-left and forward-right, elbow bent; the straight joint-space line sweeps the hand
    // through the box in front.
    const std::vector<double> start{0.9, 0.4, 0.0, -1.8, 0.0, 2.2, 0.8};
    const std::vector<double> goal{-0.9, 0.4, 0.0, -1.8, 0.0, 2.2, 0.8};
    const auto toState = [&](const std::vector<double> &q)
    {
        ompl::base::ScopedState<> state(si->getStateSpace());
        for (unsigned int i = 0; i < n; ++i)
        {
            state[i] = q[i];
        }
        return state;
    };
    ASSERT_TRUE(si->isValid(toState(start).get()));
    ASSERT_TRUE(si->isValid(toState(goal).get()));

    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    for (const std::string planner : {"gitstar", "rrtconnect"})
    {
        SCOPED_TRACE(planner);
        auto request = armRequest(start, goal);
        request.set_planner_id(planner);
        std::vector<v1::PlanUpdate> updates;
        const auto status = server.client().plan(request, updates);
        ASSERT_TRUE(status.ok()) << status.error_message();
        ASSERT_FALSE(updates.empty());
        const auto &final = updates.back();
        EXPECT_EQ(final.kind(), v1::FINAL);
        ASSERT_EQ(final.code(), v1::SUCCESS) << final.message();
        ASSERT_EQ(final.path().joint_names_size(), 7);
        std::vector<ompl::base::ScopedState<>> states;
        for (const auto &waypoint : final.path().waypoints())
        {
            ASSERT_EQ(waypoint.positions_size(), 7);
            states.push_back(toState({waypoint.positions().begin(), waypoint.positions().end()}));
        }
        ASSERT_GE(states.size(), 2u);
        for (unsigned int i = 0; i < n; ++i)
        {
            EXPECT_NEAR(states.front()[i], start[i], 1e-9);
            EXPECT_NEAR(states.back()[i], goal[i], 1e-6);
        }
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(states[i].get(), states[i + 1].get())) << "motion " << i << " collides";
        }
    }
    const bool straightLineBlocked = !si->checkMotion(toState(start).get(), toState(goal).get());
    EXPECT_TRUE(straightLineBlocked) << "the box should block the straight joint-space motion";
}

TEST(ServiceBuiltinArmScene, AnUnknownBuiltinRobotIsNotFound)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    auto request = armRequest({0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0});
    request.mutable_robot()->set_builtin("builtin:ur5");
    const auto status = planExpectingRefusal(server, request);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_NE(status.error_message().find("robot.builtin"), std::string::npos) << status.error_message();
}
