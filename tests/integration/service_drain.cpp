// SIGTERM: health goes NOT_SERVING, new plans get UNAVAILABLE, running plans each get a FINAL update, exit 0.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

TEST(ServiceDrain, SigtermDuringThreeRunningPlans)
{
    ServerProcess server({"--workers", "3", "--queue-depth", "0", "--grace-period", "1.5"});
    ASSERT_TRUE(server.started());
    constexpr int kPlans = 3;
    std::atomic<int> streaming{0};
    std::vector<grpc::Status> statuses(kPlans);
    std::vector<std::vector<v1::PlanUpdate>> updates(kPlans);
    std::vector<std::thread> plans;
    for (int i = 0; i < kPlans; ++i)
    {
        plans.emplace_back(
            [&, i]
            {
                bool counted = false;
                statuses[i] = server.client().plan(problemRequest("dividing_walls", 4, 30.0, "rrtstar"),
                                                   [&](const v1::PlanUpdate &update)
                                                   {
                                                       updates[i].push_back(update);
                                                       if (!counted)
                                                       {
                                                           counted = true;
                                                           ++streaming;
                                                       }
                                                       return true;
                                                   });
            });
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (streaming < kPlans && std::chrono::steady_clock::now() < until)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(streaming, kPlans);

    server.process().kill(SIGTERM);
    // During the grace period: NOT_SERVING, and new plans are refused with UNAVAILABLE.
    grpc::health::v1::HealthCheckResponse::ServingStatus serving = grpc::health::v1::HealthCheckResponse::SERVING;
    for (int attempt = 0; attempt < 100 && serving == grpc::health::v1::HealthCheckResponse::SERVING; ++attempt)
    {
        auto status = server.client().health(serving, "", 2.0);
        ASSERT_TRUE(status.ok()) << status.error_message();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_EQ(serving, grpc::health::v1::HealthCheckResponse::NOT_SERVING);
    std::vector<v1::PlanUpdate> refused;
    const auto status = server.client().plan(problemRequest("dividing_walls", 4, 0.5, "rrtconnect"), refused);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE) << status.error_message();

    for (auto &plan : plans)
    {
        plan.join();
    }
    for (int i = 0; i < kPlans; ++i)
    {
        EXPECT_TRUE(statuses[i].ok()) << i << ": " << statuses[i].error_message();
        ASSERT_FALSE(updates[i].empty());
        EXPECT_EQ(updates[i].back().kind(), v1::FINAL);
        EXPECT_EQ(updates[i].back().code(), v1::CANCELLED);
        EXPECT_GE(updates[i].back().path().waypoints_size(), 2) << "the best path so far comes with the FINAL";
    }
    EXPECT_EQ(server.process().wait(30.0), 0);
}
