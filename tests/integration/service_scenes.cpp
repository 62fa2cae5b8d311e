// PutScene is idempotent and content-addressed; Get, List and Delete; eviction under a small byte budget.
#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    v1::Scene sphereScene(double radius)
    {
        v1::Scene scene;
        scene.set_name("sphere");
        auto *sphere = scene.add_objects();
        sphere->set_id("ball");
        sphere->mutable_pose()->set_x(0.5);
        sphere->mutable_pose()->set_y(0.5);
        sphere->mutable_pose()->set_z(0.5);
        sphere->mutable_sphere()->set_radius(radius);
        auto *workspace = scene.mutable_workspace();
        workspace->set_max_x(1.0);
        workspace->set_max_y(1.0);
        workspace->set_max_z(1.0);
        return scene;
    }
}  // namespace

TEST(ServiceScenes, PutGetListDelete)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    auto &client = server.client();
    v1::SceneRef first, second;
    ASSERT_TRUE(client.putScene(sphereScene(0.2), first).ok());
    ASSERT_TRUE(client.putScene(sphereScene(0.2), second).ok());
    EXPECT_EQ(first.id(), second.id());
    EXPECT_EQ(first.id().size(), 64u);
    EXPECT_FALSE(first.already_present());
    EXPECT_TRUE(second.already_present());

    v1::SceneRef other;
    ASSERT_TRUE(client.putScene(sphereScene(0.3), other).ok());
    EXPECT_NE(other.id(), first.id());

    v1::Scene fetched;
    ASSERT_TRUE(client.getScene(first.id(), fetched).ok());
    EXPECT_EQ(fetched.objects(0).sphere().radius(), 0.2);

    v1::ListScenesResponse listed;
    ASSERT_TRUE(client.listScenes(listed).ok());
    EXPECT_EQ(listed.scenes_size(), 2);

    ASSERT_TRUE(client.deleteScene(first.id()).ok());
    EXPECT_EQ(client.deleteScene(first.id()).error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_EQ(client.getScene(first.id(), fetched).error_code(), grpc::StatusCode::NOT_FOUND);

    v1::Scene bad = sphereScene(-1.0);
    v1::SceneRef refused;
    const auto status = client.putScene(bad, refused);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(status.error_message().find("scene.objects[0].sphere.radius"), std::string::npos)
        << status.error_message();
}

TEST(ServiceScenes, PlanOnAStoredSceneWithAPointRobotAndInlineScene)
{
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    v1::SceneRef ref;
    ASSERT_TRUE(server.client().putScene(sphereScene(0.3), ref).ok());
    v1::PlanRequest request;
    request.set_scene_id(ref.id());
    request.mutable_robot()->mutable_point()->set_dimension(3);
    request.mutable_robot()->mutable_point()->set_radius(0.02);
    for (double q : {0.05, 0.05, 0.05})
    {
        request.mutable_start_state()->add_positions(q);
    }
    auto *region = request.add_goals()->mutable_joint_region();
    for (double q : {0.95, 0.95, 0.95})
    {
        region->mutable_center()->add_positions(q);
    }
    region->set_tolerance(0.05);
    request.set_allowed_planning_time(0.5);
    request.set_planner_id("rrtstar");
    std::vector<v1::PlanUpdate> updates;
    ASSERT_TRUE(server.client().plan(request, updates).ok());
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().code(), v1::SUCCESS) << updates.back().message();
    EXPECT_EQ(updates.back().path().joint_names(0), "x");

    // The same scene inline hits the cache entry PutScene made.
    request.clear_scene_id();
    *request.mutable_scene() = sphereScene(0.3);
    updates.clear();
    ASSERT_TRUE(server.client().plan(request, updates).ok());
    EXPECT_EQ(updates.back().code(), v1::SUCCESS);
    v1::ListScenesResponse listed;
    ASSERT_TRUE(server.client().listScenes(listed).ok());
    EXPECT_EQ(listed.scenes_size(), 1);
}

TEST(ServiceScenes, SmallCacheEvictsTheLeastRecentlyUsedScene)
{
    // A budget that holds about one scene: each PutScene evicts the previous one.
    ServerProcess server({"--workers", "1", "--scene-cache-bytes", "3000"});
    ASSERT_TRUE(server.started());
    std::vector<std::string> ids;
    for (int i = 0; i < 5; ++i)
    {
        v1::SceneRef ref;
        auto status = server.client().putScene(sphereScene(0.1 + 0.01 * i), ref);
        ASSERT_TRUE(status.ok()) << status.error_message();
        ids.push_back(ref.id());
    }
    v1::ListScenesResponse listed;
    ASSERT_TRUE(server.client().listScenes(listed).ok());
    EXPECT_LT(listed.scenes_size(), 5);
    v1::Scene fetched;
    EXPECT_TRUE(server.client().getScene(ids.back(), fetched).ok());
    EXPECT_EQ(server.client().getScene(ids.front(), fetched).error_code(), grpc::StatusCode::NOT_FOUND);
    const std::string scrape = runCommand("curl -s --max-time 10 http://" + server.metricsAddress() +
                                          "/metrics | grep ^gitstar_scene_cache_evictions_total");
    EXPECT_NE(scrape.find("gitstar_scene_cache_evictions_total"), std::string::npos);
    EXPECT_EQ(scrape.find("gitstar_scene_cache_evictions_total 0"), std::string::npos) << scrape;
}
