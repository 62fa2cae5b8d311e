// URDF robots in plan requests, through the real gitstar-server: a small planar arm plans around a box with a
// collision-free path, and bad URDF texts get INVALID_ARGUMENT with a message naming robot.urdf.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/scene/FclGeometry.h"
#include "gitstar/planner/scene/Scene.h"
#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    /** Two revolute joints about z, links along x (0.5 m and 0.4 m) on a small fixed base. */
    const char *const kPlanarArm = R"(<?xml version="1.0"?>
<robot name="planar_arm">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.04 0.04"/></geometry></collision>
  </link>
  <link name="fore">
    <visual><geometry><mesh filename="package://arm/fore.stl"/></geometry></visual>
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/>
  </joint>
</robot>
)";

    /** A box above the shoulder: swinging the straight arm from 0 to 3 rad would hit it. */
    v1::Scene boxScene()
    {
        v1::Scene scene;
        scene.set_name("box-above");
        auto *box = scene.add_objects();
        box->set_id("box");
        box->mutable_pose()->set_y(0.72);
        box->mutable_box()->set_size_x(0.2);
        box->mutable_box()->set_size_y(0.2);
        box->mutable_box()->set_size_z(0.2);
        return scene;
    }

    v1::PlanRequest urdfRequest(const std::string &urdf, std::vector<double> start, std::vector<double> goal)
    {
        v1::PlanRequest request;
        *request.mutable_scene() = boxScene();
        request.mutable_robot()->set_urdf(urdf);
        for (const double q : start)
        {
            request.mutable_start_state()->add_positions(q);
        }
        auto *configuration = request.add_goals()->mutable_joint_configuration();
        for (const double q : goal)
        {
            configuration->add_positions(q);
        }
        request.set_allowed_planning_time(2.0);
        request.set_cost_threshold(0.0);
        return request;
    }

    /** The same arm and box (grown or shrunk by margin metres), checked by the planner library directly with
        motion steps of resolution metres. */
    ompl::base::SpaceInformationPtr referenceSpace(double margin, double resolution)
    {
        scene::SceneObject box;
        box.name = "box";
        box.pose.position = Eigen::Vector3d(0.0, 0.72, 0.0);
        const double side = 0.2 + 2.0 * margin;
        box.shapes.push_back(scene::Shape{scene::Box{Eigen::Vector3d(side, side, side)}, scene::Pose{}});
        auto geometry = scene::FclGeometry::build(scene::Scene::create({box}));
        auto robot = std::make_shared<robot::ChainRobot>(robot::KinematicChain::fromUrdf(kPlanarArm), geometry, true);
        return robot->makeSpaceInformation(resolution);
    }

    grpc::Status planExpectingRefusal(ServerProcess &server, const v1::PlanRequest &request)
    {
        std::vector<v1::PlanUpdate> updates;
        return server.client().plan(request, updates);
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? text : text.replace(at, from.size(), to);
    }
}  // namespace

TEST(ServiceUrdf, APlanarArmPlansAroundABoxWithACollisionFreePath)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    const auto si = referenceSpace(0.0, 0.002);
    // The server checks motions in 2 mm steps of the fastest-moving robot point, so a contact shallower than
    // about 1 mm can slip between two checks; checked ten times finer, the path must clear a box 2 mm smaller.
    const auto fine = referenceSpace(-0.002, 0.0002);
    ompl::base::ScopedState<> straightUp(si->getStateSpace());
    straightUp[0] = 1.5708;
    straightUp[1] = 0.0;
    ASSERT_FALSE(si->isValid(straightUp.get())) << "the box must block the straight arm swing";

    for (const std::string planner : {"gitstar", "rrtconnect"})
    {
        SCOPED_TRACE(planner);
        auto request = urdfRequest(kPlanarArm, {0.0, 0.0}, {3.0, 0.0});
        request.set_planner_id(planner);
        std::vector<v1::PlanUpdate> updates;
        const auto status = server.client().plan(request, updates);
        ASSERT_TRUE(status.ok()) << status.error_message();
        ASSERT_FALSE(updates.empty());
        const auto &final = updates.back();
        EXPECT_EQ(final.kind(), v1::FINAL);
        ASSERT_EQ(final.code(), v1::SUCCESS) << final.message();
        ASSERT_EQ(final.path().joint_names_size(), 2);
        EXPECT_EQ(final.path().joint_names(0), "shoulder");
        EXPECT_EQ(final.path().joint_names(1), "elbow");
        ASSERT_GE(final.path().waypoints_size(), 3) << "the straight joint-space line is blocked";
        std::vector<ompl::base::ScopedState<>> states;
        for (const auto &waypoint : final.path().waypoints())
        {
            ASSERT_EQ(waypoint.positions_size(), 2);
            ompl::base::ScopedState<> state(si->getStateSpace());
            state[0] = waypoint.positions(0);
            state[1] = waypoint.positions(1);
            states.push_back(state);
        }
        EXPECT_NEAR(states.front()[0], 0.0, 1e-9);
        EXPECT_NEAR(states.back()[0], 3.0, 1e-6);
        EXPECT_NEAR(states.back()[1], 0.0, 1e-6);
        for (std::size_t i = 0; i < states.size(); ++i)
        {
            EXPECT_TRUE(si->isValid(states[i].get())) << "waypoint " << i << " collides";
        }
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(states[i].get(), states[i + 1].get())) << "motion " << i << " collides";
            EXPECT_TRUE(fine->checkMotion(states[i].get(), states[i + 1].get()))
                << "motion " << i << " enters the box by more than 2 mm";
        }
    }

    // Joints by name, in any order, against the URDF's movable joints.
    auto named = urdfRequest(kPlanarArm, {0.0, 0.0}, {3.0, 0.0});
    named.mutable_start_state()->add_names("elbow");
    named.mutable_start_state()->add_names("shoulder");
    std::vector<v1::PlanUpdate> updates;
    ASSERT_TRUE(server.client().plan(named, updates).ok());
    EXPECT_EQ(updates.back().code(), v1::SUCCESS);
}

TEST(ServiceUrdf, BadUrdfTextsAreRefusedWithTheirReason)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    struct Case
    {
        std::string name;
        std::string urdf;
        std::string expected;
    };
    const std::vector<Case> cases{
        {"not XML", "<robot name=\"r\"><link name=\"a\"></robot>", "not well-formed XML (line 1"},
        {"not a robot", "<model name=\"r\"/>", "root element must be <robot>"},
        {"unknown link", replaced(kPlanarArm, "<child link=\"fore\"/>", "<child link=\"hand\"/>"), "robot.urdf: "},
        {"no movable joint",
         replaced(replaced(kPlanarArm, "type=\"revolute\">", "type=\"fixed\">"), "type=\"revolute\">",
                  "type=\"fixed\">"),
         "no movable joint"},
        {"collision mesh", replaced(kPlanarArm, "<box size=\"0.4 0.04 0.04\"/>", "<mesh filename=\"/etc/hostname\"/>"),
         "link 'fore': collision mesh '/etc/hostname' refers to a file"},
        {"floating joint", replaced(kPlanarArm, "type=\"revolute\">", "type=\"floating\">"), "joint 'shoulder'"},
    };
    for (const auto &c : cases)
    {
        SCOPED_TRACE(c.name);
        const auto status = planExpectingRefusal(server, urdfRequest(c.urdf, {0.0, 0.0}, {3.0, 0.0}));
        EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
        EXPECT_EQ(status.error_message().rfind("robot.urdf: ", 0), 0u) << status.error_message();
        EXPECT_NE(status.error_message().find(c.expected), std::string::npos) << status.error_message();
    }

    // Joint names and dimensions are the URDF's movable joints.
    auto unknownJoint = urdfRequest(kPlanarArm, {0.0, 0.0}, {3.0, 0.0});
    unknownJoint.mutable_start_state()->add_names("shoulder");
    unknownJoint.mutable_start_state()->add_names("wrist");
    auto status = planExpectingRefusal(server, unknownJoint);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(status.error_message().find("start_state.names[1]"), std::string::npos) << status.error_message();

    status = planExpectingRefusal(server, urdfRequest(kPlanarArm, {0.0, 0.0}, {3.0, 0.0, 1.0}));
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(status.error_message().find("goals[0]"), std::string::npos) << status.error_message();

    // The server is still healthy and plans with the good URDF.
    std::vector<v1::PlanUpdate> updates;
    ASSERT_TRUE(server.client().plan(urdfRequest(kPlanarArm, {0.0, 0.0}, {3.0, 0.0}), updates).ok());
    EXPECT_EQ(updates.back().code(), v1::SUCCESS);
}
