// Request validation: every bad input is INVALID_ARGUMENT with a message that starts with the field's path.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "gitstar/server/Validation.h"

using namespace gitstar::server;
namespace v1 = gitstar::v1;

namespace
{
    v1::PlanRequest validPointRequest()
    {
        v1::PlanRequest request;
        request.set_request_id("r1");
        request.set_scene_id(std::string(64, 'a'));
        request.mutable_robot()->mutable_point()->set_dimension(2);
        request.mutable_start_state()->add_positions(0.1);
        request.mutable_start_state()->add_positions(0.1);
        auto *goal = request.add_goals()->mutable_joint_configuration();
        goal->add_positions(0.9);
        goal->add_positions(0.9);
        request.set_allowed_planning_time(1.0);
        return request;
    }

    void expectInvalid(const v1::PlanRequest &request, const std::string &fieldPrefix)
    {
        RequestLimits limits;
        limits.maxBudget = 10.0;
        const auto status = validatePlanRequest(request, limits);
        EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
        EXPECT_EQ(status.error_message().rfind(fieldPrefix, 0), 0u)
            << "message '" << status.error_message() << "' should start with '" << fieldPrefix << "'";
    }
}  // namespace

TEST(ServiceValidation, ValidRequestsPass)
{
    RequestLimits limits;
    EXPECT_TRUE(validatePlanRequest(validPointRequest(), limits).ok());

    v1::PlanRequest problem;
    problem.mutable_problem()->set_name("dividing_walls");
    problem.mutable_problem()->set_dimension(4);
    problem.set_allowed_planning_time(1.0);
    EXPECT_TRUE(validatePlanRequest(problem, limits).ok());
}

TEST(ServiceValidation, NaNAndInfinityNameTheirField)
{
    auto request = validPointRequest();
    request.mutable_start_state()->set_positions(1, std::nan(""));
    expectInvalid(request, "start_state.positions[1]");

    request = validPointRequest();
    request.mutable_goals(0)->mutable_joint_configuration()->set_positions(0, INFINITY);
    expectInvalid(request, "goals[0].joint_configuration.positions[0]");

    request = validPointRequest();
    request.set_cost_threshold(std::nan(""));
    expectInvalid(request, "cost_threshold");

    request = validPointRequest();
    request.set_min_update_interval(-1.0);
    expectInvalid(request, "min_update_interval");
}

TEST(ServiceValidation, TrajectoryScalingIsAFractionOfTheLimitsOrUnset)
{
    RequestLimits limits;
    auto request = validPointRequest();
    request.mutable_trajectory()->set_velocity_scaling(0.25);
    request.mutable_trajectory()->set_acceleration_scaling(1.0);
    EXPECT_TRUE(validatePlanRequest(request, limits).ok());
    request.mutable_trajectory()->set_velocity_scaling(0.0);  // unset: full speed
    EXPECT_TRUE(validatePlanRequest(request, limits).ok());

    for (const double bad : {std::nan(""), -0.5, 1.0000001, std::numeric_limits<double>::infinity()})
    {
        request = validPointRequest();
        request.mutable_trajectory()->set_velocity_scaling(bad);
        expectInvalid(request, "trajectory.velocity_scaling");
        request = validPointRequest();
        request.mutable_trajectory()->set_acceleration_scaling(bad);
        expectInvalid(request, "trajectory.acceleration_scaling");
    }
}

TEST(ServiceValidation, WrongDimension)
{
    auto request = validPointRequest();
    request.mutable_start_state()->add_positions(0.5);
    expectInvalid(request, "start_state.positions");

    request = validPointRequest();
    request.mutable_goals(0)->mutable_joint_configuration()->clear_positions();
    request.mutable_goals(0)->mutable_joint_configuration()->add_positions(0.5);
    expectInvalid(request, "goals[0].joint_configuration.positions");
}

TEST(ServiceValidation, EmptyGoalList)
{
    auto request = validPointRequest();
    request.clear_goals();
    expectInvalid(request, "goals");
}

TEST(ServiceValidation, Budget)
{
    auto request = validPointRequest();
    request.set_allowed_planning_time(0.0);
    expectInvalid(request, "allowed_planning_time");
    request.set_allowed_planning_time(-1.0);
    expectInvalid(request, "allowed_planning_time");
    request.set_allowed_planning_time(11.0);
    expectInvalid(request, "allowed_planning_time");
    request.set_allowed_planning_time(std::nan(""));
    expectInvalid(request, "allowed_planning_time");
}

TEST(ServiceValidation, SceneSourceAndRobot)
{
    auto request = validPointRequest();
    request.clear_scene_id();
    expectInvalid(request, "scene_source");

    request = validPointRequest();
    request.set_scene_id("not-a-hash");
    expectInvalid(request, "scene_id");

    request = validPointRequest();
    request.clear_robot();
    expectInvalid(request, "robot");

    request = validPointRequest();
    request.mutable_robot()->mutable_point()->set_dimension(0);
    expectInvalid(request, "robot.point.dimension");

    v1::PlanRequest problem;
    problem.mutable_problem()->set_name("dividing_walls");
    problem.mutable_robot()->set_builtin("panda");
    problem.set_allowed_planning_time(1.0);
    expectInvalid(problem, "robot");
}

TEST(ServiceValidation, InlineSceneShapes)
{
    auto request = validPointRequest();
    auto *object = request.mutable_scene()->add_objects();
    object->mutable_box()->set_size_x(1.0);
    object->mutable_box()->set_size_y(-1.0);
    object->mutable_box()->set_size_z(1.0);
    expectInvalid(request, "scene.objects[0].box.size_y");

    request = validPointRequest();
    auto *mesh = request.mutable_scene()->add_objects()->mutable_mesh();
    for (double v : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0})
    {
        mesh->add_vertices(v);
    }
    mesh->add_triangles(0);
    mesh->add_triangles(1);
    mesh->add_triangles(7);
    expectInvalid(request, "scene.objects[0].mesh.triangles[2]");

    request = validPointRequest();
    auto *sphere = request.mutable_scene()->add_objects();
    sphere->mutable_sphere()->set_radius(1.0);
    sphere->mutable_pose()->set_qw(2.0);
    expectInvalid(request, "scene.objects[0].pose");

    request = validPointRequest();
    request.mutable_scene()->add_objects();
    expectInvalid(request, "scene.objects[0]");
}

TEST(ServiceValidation, JointNamesMapOntoTheRobot)
{
    const std::vector<std::string> joints{"a", "b", "c"};
    v1::JointState state;
    for (double q : {3.0, 1.0, 2.0})
    {
        state.add_positions(q);
    }
    std::vector<double> positions;
    EXPECT_TRUE(mapJointState(state, joints, "start_state", positions).ok());
    EXPECT_EQ(positions, (std::vector<double>{3.0, 1.0, 2.0}));

    state.add_names("c");
    state.add_names("a");
    state.add_names("b");
    EXPECT_TRUE(mapJointState(state, joints, "start_state", positions).ok());
    EXPECT_EQ(positions, (std::vector<double>{1.0, 2.0, 3.0}));

    state.set_names(1, "elbow");
    const auto status = mapJointState(state, joints, "start_state", positions);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(status.error_message().rfind("start_state.names[1]", 0), 0u) << status.error_message();
    EXPECT_NE(status.error_message().find("elbow"), std::string::npos);
}

TEST(ServiceValidation, DuplicateJointNames)
{
    auto request = validPointRequest();
    request.mutable_start_state()->add_names("x");
    request.mutable_start_state()->add_names("x");
    expectInvalid(request, "start_state.names[1]");
}

TEST(ServiceValidation, PlannerIdSplitsOffTheHeuristic)
{
    std::string name, heuristic;
    splitPlannerId("gitstar:paper", name, heuristic);
    EXPECT_EQ(name, "gitstar");
    EXPECT_EQ(heuristic, "paper");
    splitPlannerId("rrtconnect", name, heuristic);
    EXPECT_EQ(name, "rrtconnect");
    EXPECT_TRUE(heuristic.empty());
}
