// Every bad input gets its gRPC status and a message naming the field; domain failures are OK streams.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    struct Outcome
    {
        grpc::Status status;
        std::vector<v1::PlanUpdate> updates;
    };

    Outcome plan(ServerProcess &server, const v1::PlanRequest &request)
    {
        Outcome outcome;
        outcome.status = server.client().plan(request, outcome.updates);
        return outcome;
    }

    void expectRefused(ServerProcess &server, const v1::PlanRequest &request, grpc::StatusCode code,
                       const std::string &field)
    {
        const auto outcome = plan(server, request);
        EXPECT_EQ(outcome.status.error_code(), code)
            << statusCodeName(outcome.status.error_code()) << ": " << outcome.status.error_message();
        EXPECT_NE(outcome.status.error_message().find(field), std::string::npos)
            << "message '" << outcome.status.error_message() << "' does not name " << field;
        EXPECT_TRUE(outcome.updates.empty());
    }

    /** A unit-cube scene with a box obstacle in the middle, for a 3-D point robot. */
    v1::Scene boxScene()
    {
        v1::Scene scene;
        scene.set_name("box");
        auto *workspace = scene.mutable_workspace();
        workspace->set_max_x(1.0);
        workspace->set_max_y(1.0);
        workspace->set_max_z(1.0);
        auto *box = scene.add_objects();
        box->set_id("box");
        box->mutable_pose()->set_x(0.5);
        box->mutable_pose()->set_y(0.5);
        box->mutable_pose()->set_z(0.5);
        box->mutable_box()->set_size_x(0.4);
        box->mutable_box()->set_size_y(0.4);
        box->mutable_box()->set_size_z(0.4);
        return scene;
    }

    v1::PlanRequest sceneRequest(const std::string &sceneId, std::vector<double> start, std::vector<double> goal)
    {
        v1::PlanRequest request;
        request.set_scene_id(sceneId);
        request.mutable_robot()->mutable_point()->set_dimension(3);
        for (double q : start)
        {
            request.mutable_start_state()->add_positions(q);
        }
        auto *g = request.add_goals()->mutable_joint_configuration();
        for (double q : goal)
        {
            g->add_positions(q);
        }
        request.set_allowed_planning_time(0.5);
        request.set_planner_id("rrtconnect");
        return request;
    }
}  // namespace

class ServiceBadRequests : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        server_ = new ServerProcess(
            {"--workers", "1", "--queue-depth", "4", "--max-budget", "10", "--max-message-bytes", "65536"});
        ASSERT_TRUE(server_->started());
        v1::SceneRef ref;
        ASSERT_TRUE(server_->client().putScene(boxScene(), ref).ok());
        sceneId_ = ref.id();
    }
    static void TearDownTestSuite()
    {
        delete server_;
        server_ = nullptr;
    }

    static ServerProcess *server_;
    static std::string sceneId_;
};

ServerProcess *ServiceBadRequests::server_ = nullptr;
std::string ServiceBadRequests::sceneId_;

TEST_F(ServiceBadRequests, NaNIsInvalidArgument)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9});
    request.mutable_start_state()->set_positions(2, std::nan(""));
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "start_state.positions[2]");
}

TEST_F(ServiceBadRequests, WrongDimensionIsInvalidArgument)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1}, {0.9, 0.9, 0.9});
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "start_state.positions");
    auto problem = problemRequest("dividing_walls", 4, 0.5);
    for (double q : {0.1, 0.1})
    {
        problem.mutable_start_state()->add_positions(q);
    }
    expectRefused(*server_, problem, grpc::StatusCode::INVALID_ARGUMENT, "start_state.positions");
}

TEST_F(ServiceBadRequests, UnknownJointNameIsInvalidArgument)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9});
    for (const char *name : {"x", "y", "elbow"})
    {
        request.mutable_start_state()->add_names(name);
    }
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "start_state.names[2]");
}

TEST_F(ServiceBadRequests, EmptyGoalListIsInvalidArgument)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9});
    request.clear_goals();
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "goals");
}

TEST_F(ServiceBadRequests, BudgetOutOfRangeIsInvalidArgument)
{
    auto request = problemRequest("dividing_walls", 4, 0.0);
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "allowed_planning_time");
    request.set_allowed_planning_time(-2.0);
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "allowed_planning_time");
    request.set_allowed_planning_time(11.0);
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "allowed_planning_time");
}

TEST_F(ServiceBadRequests, UnknownHeuristicTextIsInvalidArgument)
{
    auto request = problemRequest("dividing_walls", 4, 0.5, "eitstar");
    request.set_heuristic("((g_t +");
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "heuristic");
    request.set_heuristic("no_such_heuristic_name");
    expectRefused(*server_, request, grpc::StatusCode::INVALID_ARGUMENT, "heuristic");
}

TEST_F(ServiceBadRequests, UnknownSceneIsNotFound)
{
    auto request = sceneRequest(std::string(64, '0'), {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9});
    expectRefused(*server_, request, grpc::StatusCode::NOT_FOUND, "scene_id");
    auto problem = problemRequest("no_such_problem", 4, 0.5);
    expectRefused(*server_, problem, grpc::StatusCode::NOT_FOUND, "problem.name");
}

TEST_F(ServiceBadRequests, UnknownPlannerIsNotFound)
{
    expectRefused(*server_, problemRequest("dividing_walls", 4, 0.5, "no_such_planner"), grpc::StatusCode::NOT_FOUND,
                  "planner_id");
}

TEST_F(ServiceBadRequests, UnknownRobotIsNotFound)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9});
    request.mutable_robot()->set_builtin("no_such_robot");
    expectRefused(*server_, request, grpc::StatusCode::NOT_FOUND, "robot");
}

TEST_F(ServiceBadRequests, OversizedMessageIsResourceExhausted)
{
    v1::PlanRequest request = problemRequest("dividing_walls", 4, 0.5);
    request.set_request_id(std::string(100000, 'x'));
    const auto outcome = plan(*server_, request);
    EXPECT_EQ(outcome.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << outcome.status.error_message();
}

TEST(ServiceFullQueue, FullQueueIsResourceExhausted)
{
    // One worker and no queue: while a long plan runs, the next one is refused at once.
    auto server = std::make_unique<ServerProcess>(std::vector<std::string>{"--workers", "1", "--queue-depth", "0"});
    ServerProcess *server_ = server.get();
    ASSERT_TRUE(server_->started());
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    std::atomic<bool> holding{false};
    std::atomic<bool> release{false};
    std::thread holder(
        [&]
        {
            server_->client().plan(problemRequest("dividing_walls", 4, 8.0, "rrtstar"),
                                   [&](const v1::PlanUpdate &)
                                   {
                                       holding = true;
                                       return !release.load();
                                   });
        });
    while (!holding && std::chrono::steady_clock::now() < until)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (holding)
    {
        expectRefused(*server_, problemRequest("dividing_walls", 4, 0.5, "rrtconnect"),
                      grpc::StatusCode::RESOURCE_EXHAUSTED, "queue");
    }
    release = true;
    holder.join();
    EXPECT_TRUE(holding);
}

TEST_F(ServiceBadRequests, StartInCollisionIsADomainCodeInAnOkStream)
{
    const auto outcome = plan(*server_, sceneRequest(sceneId_, {0.5, 0.5, 0.5}, {0.9, 0.9, 0.9}));
    ASSERT_TRUE(outcome.status.ok()) << statusCodeName(outcome.status.error_code()) << ": "
                                     << outcome.status.error_message();
    ASSERT_EQ(outcome.updates.size(), 1u);
    EXPECT_EQ(outcome.updates[0].kind(), v1::FINAL);
    EXPECT_EQ(outcome.updates[0].code(), v1::START_IN_COLLISION);
}

TEST_F(ServiceBadRequests, GoalInCollisionAndOutOfBoundsAreDomainCodes)
{
    auto outcome = plan(*server_, sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.5, 0.5, 0.5}));
    ASSERT_TRUE(outcome.status.ok()) << statusCodeName(outcome.status.error_code()) << ": "
                                     << outcome.status.error_message();
    ASSERT_FALSE(outcome.updates.empty());
    EXPECT_EQ(outcome.updates.back().code(), v1::GOAL_IN_COLLISION);

    outcome = plan(*server_, sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {5.0, 0.5, 0.5}));
    ASSERT_TRUE(outcome.status.ok()) << statusCodeName(outcome.status.error_code()) << ": "
                                     << outcome.status.error_message();
    ASSERT_FALSE(outcome.updates.empty());
    EXPECT_EQ(outcome.updates.back().code(), v1::GOAL_UNREACHABLE);

    outcome = plan(*server_, sceneRequest(sceneId_, {-1.0, 0.1, 0.1}, {0.9, 0.9, 0.9}));
    ASSERT_TRUE(outcome.status.ok()) << statusCodeName(outcome.status.error_code()) << ": "
                                     << outcome.status.error_message();
    ASSERT_FALSE(outcome.updates.empty());
    EXPECT_EQ(outcome.updates.back().code(), v1::START_OUT_OF_BOUNDS);
}

TEST_F(ServiceBadRequests, PlanAroundTheBoxSucceedsWithAnyOfGoals)
{
    auto request = sceneRequest(sceneId_, {0.1, 0.1, 0.1}, {0.5, 0.5, 0.5});  // goal 0 is inside the box
    auto *second = request.add_goals()->mutable_joint_configuration();
    for (double q : {0.9, 0.9, 0.9})
    {
        second->add_positions(q);
    }
    const auto outcome = plan(*server_, request);
    ASSERT_TRUE(outcome.status.ok()) << statusCodeName(outcome.status.error_code()) << ": "
                                     << outcome.status.error_message();
    ASSERT_FALSE(outcome.updates.empty());
    const auto &final = outcome.updates.back();
    EXPECT_EQ(final.code(), v1::SUCCESS) << final.message();
    EXPECT_EQ(final.reached_goal_index(), 1);
    ASSERT_GE(final.path().waypoints_size(), 2);
    const auto &last = final.path().waypoints(final.path().waypoints_size() - 1);
    EXPECT_NEAR(last.positions(0), 0.9, 1e-6);
}
