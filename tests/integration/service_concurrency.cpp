// 4×N concurrent clients: every request is answered (served or RESOURCE_EXHAUSTED), none hangs, and the
// server stays healthy.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

TEST(ServiceConcurrency, FourTimesWorkersClientsAreAllAnswered)
{
    constexpr unsigned int kWorkers = 2;
    ServerProcess server({"--workers", std::to_string(kWorkers), "--queue-depth", "2"});
    ASSERT_TRUE(server.started());
    constexpr unsigned int kClients = 4 * kWorkers;
    constexpr int kRounds = 3;
    std::atomic<int> served{0};
    std::atomic<int> refused{0};
    std::atomic<int> other{0};
    std::vector<std::thread> clients;
    for (unsigned int c = 0; c < kClients; ++c)
    {
        clients.emplace_back(
            [&, c]
            {
                // Each client has its own channel, as separate processes would.
                Client client(server.address());
                for (int round = 0; round < kRounds; ++round)
                {
                    auto request = problemRequest("dividing_walls", 4, 0.3, c % 2 ? "rrtstar" : "rrtconnect");
                    request.set_request_id("c" + std::to_string(c) + "r" + std::to_string(round));
                    std::vector<v1::PlanUpdate> updates;
                    Client::PlanOptions options;
                    options.deadlineSeconds = 60.0;  // a hang fails the test instead of blocking it
                    const auto status = client.plan(request, updates, options);
                    if (status.ok() && !updates.empty() && updates.back().kind() == v1::FINAL)
                    {
                        ++served;
                    }
                    else if (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED)
                    {
                        ++refused;
                    }
                    else
                    {
                        ++other;
                        ADD_FAILURE() << statusCodeName(status.error_code()) << ": " << status.error_message();
                    }
                }
            });
    }
    for (auto &client : clients)
    {
        client.join();
    }
    EXPECT_EQ(served + refused, static_cast<int>(kClients * kRounds));
    EXPECT_EQ(other, 0);
    EXPECT_GE(served, static_cast<int>(kWorkers));
    grpc::health::v1::HealthCheckResponse::ServingStatus serving{};
    ASSERT_TRUE(server.client().health(serving).ok());
    EXPECT_EQ(serving, grpc::health::v1::HealthCheckResponse::SERVING);
    EXPECT_TRUE(server.process().running());
    // And it still plans.
    std::vector<v1::PlanUpdate> updates;
    ASSERT_TRUE(server.client().plan(problemRequest("dividing_walls", 4, 0.2, "rrtconnect"), updates).ok());
}
