// Cartesian approaches and retreats through the real gitstar-server: the built-in shelf_insertion problem keeps
// its own guide, an inline copy of its shelf planned with the built-in arm and goals[0].approach succeeds, bad
// approach and retreat fields are INVALID_ARGUMENT naming the field, and an approach whose line hits the slot
// ceiling ends the plan with GOAL_IN_COLLISION and a message saying where.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/scene/SceneProblem.h"
#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    /** Generous for a loaded 2-core machine: with the guide EIT* connects the slot within a few seconds. */
    constexpr double kBudget = 30.0;
    /** Any path will do: the plan stops at its first solution. */
    constexpr double kAnyCost = 1e9;

    std::shared_ptr<const scene::SceneProblem> shelfProblem()
    {
        auto problem = std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        EXPECT_TRUE(problem) << "shelf_insertion should be a scene problem";
        return problem;
    }

    void setPose(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation, v1::Pose &pose)
    {
        pose.set_x(position.x());
        pose.set_y(position.y());
        pose.set_z(position.z());
        pose.set_qx(orientation.x());
        pose.set_qy(orientation.y());
        pose.set_qz(orientation.z());
        pose.set_qw(orientation.w());
    }

    /** The built-in scene's obstacles as a client would send them: one collision object per shape. */
    v1::Scene protoScene(const scene::Scene &library)
    {
        v1::Scene message;
        message.set_name("shelf-copy");
        for (const auto &object : library.objects())
        {
            for (const auto &shape : object.shapes)
            {
                auto *out = message.add_objects();
                out->set_id(object.name);
                const Eigen::Vector3d position = object.pose.position + object.pose.orientation * shape.pose.position;
                setPose(position, object.pose.orientation * shape.pose.orientation, *out->mutable_pose());
                if (const auto *box = std::get_if<scene::Box>(&shape.geometry))
                {
                    out->mutable_box()->set_size_x(box->size.x());
                    out->mutable_box()->set_size_y(box->size.y());
                    out->mutable_box()->set_size_z(box->size.z());
                }
                else if (const auto *cylinder = std::get_if<scene::Cylinder>(&shape.geometry))
                {
                    out->mutable_cylinder()->set_radius(cylinder->radius);
                    out->mutable_cylinder()->set_length(cylinder->length);
                }
                else if (const auto *halfspace = std::get_if<scene::Halfspace>(&shape.geometry))
                {
                    // A pose-free half-space keeps its world normal and offset.
                    out->clear_pose();
                    out->mutable_plane()->set_nx(halfspace->normal.x());
                    out->mutable_plane()->set_ny(halfspace->normal.y());
                    out->mutable_plane()->set_nz(halfspace->normal.z());
                    out->mutable_plane()->set_d(halfspace->offset + halfspace->normal.dot(position));
                }
                else
                {
                    ADD_FAILURE() << "object '" << object.name << "' has a shape this test does not convert";
                }
            }
        }
        return message;
    }

    void setPositions(const std::vector<double> &values, v1::JointState &state)
    {
        for (const double value : values)
        {
            state.add_positions(value);
        }
    }

    v1::LinearMotion motion(const std::string &link, const std::vector<double> &direction, double distance)
    {
        v1::LinearMotion result;
        result.set_link(link);
        for (const double value : direction)
        {
            result.add_direction(value);
        }
        result.set_distance(distance);
        return result;
    }

    /** The shelf scene inline with the built-in arm, the scene's start and goal, and the scene's own approach. */
    v1::PlanRequest inlineShelfRequest(const scene::SceneProblem &problem)
    {
        v1::PlanRequest request;
        *request.mutable_scene() = protoScene(*problem.file().scene);
        request.mutable_robot()->set_builtin(robot::builtinArmName);
        setPositions(problem.file().start, *request.mutable_start_state());
        auto *goal = request.add_goals();
        setPositions(problem.file().goal, *goal->mutable_joint_configuration());
        *goal->mutable_approach() = motion("panda_tcp", {1, 0, 0}, 0.08);
        request.set_planner_id("eitstar");
        request.set_allowed_planning_time(kBudget);
        request.set_cost_threshold(kAnyCost);
        request.set_seed(7);
        return request;
    }

    /** The final path runs from start to goal without a colliding motion in the library's copy of the scene. */
    void expectCollisionFreePath(const v1::PlanUpdate &final, const scene::SceneProblem &problem)
    {
        const auto setup = problem.makeSetup();
        const auto &si = setup->getSpaceInformation();
        const unsigned int n = si->getStateDimension();
        std::vector<ompl::base::ScopedState<>> states;
        for (const auto &waypoint : final.path().waypoints())
        {
            ASSERT_EQ(static_cast<unsigned int>(waypoint.positions_size()), n);
            ompl::base::ScopedState<> state(si->getStateSpace());
            problem.robot()->toState({waypoint.positions().begin(), waypoint.positions().end()}, *si, state.get());
            states.push_back(state);
        }
        ASSERT_GE(states.size(), 2u);
        for (unsigned int i = 0; i < n; ++i)
        {
            EXPECT_NEAR(states.front()[i], problem.file().start[i], 1e-9) << "start, joint " << i;
            EXPECT_NEAR(states.back()[i], problem.file().goal[i], 1e-6) << "goal, joint " << i;
        }
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(states[i].get(), states[i + 1].get())) << "motion " << i << " collides";
        }
    }

    v1::PlanUpdate planToTheEnd(ServerProcess &server, const v1::PlanRequest &request)
    {
        std::vector<v1::PlanUpdate> updates;
        const auto status = server.client().plan(request, updates);
        EXPECT_TRUE(status.ok()) << status.error_message();
        if (updates.empty())
        {
            ADD_FAILURE() << "no update";
            return {};
        }
        EXPECT_EQ(updates.back().kind(), v1::FINAL);
        return updates.back();
    }

    void expectRefused(ServerProcess &server, const v1::PlanRequest &request, const std::string &field)
    {
        std::vector<v1::PlanUpdate> updates;
        const auto status = server.client().plan(request, updates);
        EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
        EXPECT_EQ(status.error_message().rfind(field + ":", 0), 0u)
            << "'" << status.error_message() << "' should start with '" << field << ":'";
        EXPECT_TRUE(updates.empty());
    }
}  // namespace

TEST(ServiceSamplingGuide, TheBuiltinShelfProblemKeepsItsGuideAndSucceeds)
{
    const auto problem = shelfProblem();
    ASSERT_TRUE(problem);
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    auto request = problemRequest("shelf_insertion", 0, kBudget, "eitstar");
    request.set_cost_threshold(kAnyCost);
    request.set_seed(3);
    const auto final = planToTheEnd(server, request);
    ASSERT_EQ(final.code(), v1::SUCCESS) << final.message();
    expectCollisionFreePath(final, *problem);
}

TEST(ServiceSamplingGuide, AnInlineShelfWithTheBuiltinArmAndAGoalApproachSucceeds)
{
    const auto problem = shelfProblem();
    ASSERT_TRUE(problem);
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    const auto final = planToTheEnd(server, inlineShelfRequest(*problem));
    ASSERT_EQ(final.code(), v1::SUCCESS) << final.message();
    EXPECT_EQ(final.reached_goal_index(), 0);
    ASSERT_EQ(final.path().joint_names_size(), 7);
    expectCollisionFreePath(final, *problem);
}

TEST(ServiceSamplingGuide, BadApproachFieldsAreInvalidArgumentsNamingTheField)
{
    const auto problem = shelfProblem();
    ASSERT_TRUE(problem);
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case
    {
        const char *what;
        v1::LinearMotion approach;
        std::string field;
    };
    const std::vector<Case> cases{
        {"unknown link", motion("gripper", {1, 0, 0}, 0.08), "goals[0].approach.link"},
        {"empty link", motion("", {1, 0, 0}, 0.08), "goals[0].approach.link"},
        {"zero direction", motion("panda_tcp", {0, 0, 0}, 0.08), "goals[0].approach.direction"},
        {"two values", motion("panda_tcp", {1, 0}, 0.08), "goals[0].approach.direction"},
        {"NaN direction", motion("panda_tcp", {1, nan, 0}, 0.08), "goals[0].approach.direction"},
        {"distance 2", motion("panda_tcp", {1, 0, 0}, 2.0), "goals[0].approach.distance"},
        {"distance 0", motion("panda_tcp", {1, 0, 0}, 0.0), "goals[0].approach.distance"},
        {"NaN distance", motion("panda_tcp", {1, 0, 0}, nan), "goals[0].approach.distance"},
    };
    for (const auto &test : cases)
    {
        SCOPED_TRACE(test.what);
        auto request = inlineShelfRequest(*problem);
        *request.mutable_goals(0)->mutable_approach() = test.approach;
        expectRefused(server, request, test.field);
    }
    // The unknown link's message says which links there are.
    auto request = inlineShelfRequest(*problem);
    request.mutable_goals(0)->mutable_approach()->set_link("gripper");
    std::vector<v1::PlanUpdate> updates;
    const auto status = server.client().plan(request, updates);
    EXPECT_NE(status.error_message().find("no link 'gripper'"), std::string::npos) << status.error_message();
    EXPECT_NE(status.error_message().find("panda_tcp"), std::string::npos) << status.error_message();
    // A bad start_retreat is named as such.
    request = inlineShelfRequest(*problem);
    *request.mutable_start_retreat() = motion("panda_hand_nope", {-1, 0, 0}, 0.1);
    expectRefused(server, request, "start_retreat.link");
}

TEST(ServiceSamplingGuide, AnApproachFromAboveHitsTheSlotCeilingAndEndsInGoalInCollision)
{
    const auto problem = shelfProblem();
    ASSERT_TRUE(problem);
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    auto request = inlineShelfRequest(*problem);
    // Arriving downwards puts the line above the goal, where 5 mm of clearance end at the slot ceiling.
    *request.mutable_goals(0)->mutable_approach() = motion("panda_tcp", {0, 0, -1}, 0.05);
    const auto final = planToTheEnd(server, request);
    EXPECT_EQ(final.code(), v1::GOAL_IN_COLLISION) << final.message();
    EXPECT_EQ(final.message().rfind("goals[0].approach: the robot collides within ", 0), 0u) << final.message();
    EXPECT_NE(final.message().find("of the goal along the line"), std::string::npos) << final.message();
    EXPECT_EQ(final.path().waypoints_size(), 0);
    // The server is still fine: the same request with the scene's own approach plans.
    const auto next = planToTheEnd(server, inlineShelfRequest(*problem));
    EXPECT_EQ(next.code(), v1::SUCCESS) << next.message();
}

TEST(ServiceSamplingGuide, LinesThatCannotBeFollowedOrCollideEndThePlanNamingTheField)
{
    const auto problem = shelfProblem();
    ASSERT_TRUE(problem);
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());

    // A metre behind the slot is out of the arm's reach: a joint runs into its limit on the way.
    auto request = inlineShelfRequest(*problem);
    *request.mutable_goals(0)->mutable_approach() = motion("panda_tcp", {-1, 0, 0}, 1.0);
    auto final = planToTheEnd(server, request);
    EXPECT_EQ(final.code(), v1::GOAL_UNREACHABLE) << final.message();
    EXPECT_EQ(final.message().rfind("goals[0].approach: ", 0), 0u) << final.message();
    EXPECT_NE(final.message().find("along the line"), std::string::npos) << final.message();

    // The start's hand is inside the lower shelf: leaving upwards, it hits the shelf within a few centimetres.
    request = inlineShelfRequest(*problem);
    *request.mutable_start_retreat() = motion("panda_tcp", {0, 0, 1}, 0.05);
    final = planToTheEnd(server, request);
    EXPECT_EQ(final.code(), v1::START_IN_COLLISION) << final.message();
    EXPECT_EQ(final.message().rfind("start_retreat: the robot collides within ", 0), 0u) << final.message();
    EXPECT_NE(final.message().find("of the start along the line"), std::string::npos) << final.message();
    EXPECT_EQ(final.path().waypoints_size(), 0);
}

TEST(ServiceSamplingGuide, RobotsWithoutLinksRefuseApproachesAndRetreats)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    v1::PlanRequest point;
    auto *box = point.mutable_scene()->add_objects();
    box->set_id("box");
    box->mutable_box()->set_size_x(0.1);
    box->mutable_box()->set_size_y(0.1);
    box->mutable_box()->set_size_z(0.1);
    auto *workspace = point.mutable_scene()->mutable_workspace();
    workspace->set_min_x(-1);
    workspace->set_min_y(-1);
    workspace->set_min_z(-1);
    workspace->set_max_x(1);
    workspace->set_max_y(1);
    workspace->set_max_z(1);
    point.mutable_robot()->mutable_point()->set_dimension(3);
    point.mutable_robot()->mutable_point()->set_radius(0.01);
    setPositions({-0.5, 0, 0}, *point.mutable_start_state());
    setPositions({0.5, 0, 0}, *point.add_goals()->mutable_joint_configuration());
    point.set_allowed_planning_time(1.0);
    *point.mutable_start_retreat() = motion("base", {1, 0, 0}, 0.1);
    expectRefused(server, point, "start_retreat");
    point.clear_start_retreat();
    *point.mutable_goals(0)->mutable_approach() = motion("base", {1, 0, 0}, 0.1);
    expectRefused(server, point, "goals[0].approach");

    // A hypercube problem has no links either; that is known once the problem is resolved.
    auto hypercube = problemRequest("dividing_walls", 4, 1.0, "eitstar");
    *hypercube.mutable_start_retreat() = motion("base", {1, 0, 0}, 0.1);
    expectRefused(server, hypercube, "start_retreat");
}
