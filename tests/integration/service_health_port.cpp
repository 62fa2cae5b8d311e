// The plaintext health port for Kubernetes grpc probes, and the maximum connection age.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "tls_test_support.h"

using namespace gitstar;
using namespace gitstar::tlstest;
using Serving = grpc::health::v1::HealthCheckResponse;

TEST(ServiceHealthPort, ServesOnlyHealthInPlaintextBesideATlsServer)
{
    TestCertificates certificates;
    ASSERT_TRUE(certificates.ok());
    auto flags = tlsFlags(certificates);
    flags.insert(flags.end(), {"--token-file", certificates.path("token"), "--health-listen", "127.0.0.1:0"});
    Server server(flags);
    ASSERT_TRUE(server.started()) << server.log();
    ASSERT_NE(server.healthAddress(), "off");

    Serving::ServingStatus serving{};
    const auto status = checkHealth(server.healthAddress(), ConnectionOptions(), serving);
    ASSERT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(serving, Serving::SERVING);
    // The planning service is not on the health port: nothing but the status leaks through plaintext.
    const auto planning = callServerInfo(server.healthAddress(), ConnectionOptions());
    EXPECT_EQ(planning.error_code(), grpc::StatusCode::UNIMPLEMENTED) << planning.error_message();
}

TEST(ServiceHealthPort, MayBindEveryInterfaceWithoutInsecure)
{
    TestCertificates certificates;
    ASSERT_TRUE(certificates.ok());
    auto flags = tlsFlags(certificates);
    flags.insert(flags.end(), {"--listen", "0.0.0.0:0", "--health-listen", "0.0.0.0:0"});
    Server server(flags);
    ASSERT_TRUE(server.started()) << server.log();
    const std::string port = server.healthAddress().substr(server.healthAddress().rfind(':'));
    Serving::ServingStatus serving{};
    EXPECT_TRUE(checkHealth("127.0.0.1" + port, ConnectionOptions(), serving).ok());
    EXPECT_EQ(serving, Serving::SERVING);
}

TEST(ServiceHealthPort, NotServingDuringTheDrain)
{
    Server server({"--health-listen", "127.0.0.1:0", "--grace-period", "20"});
    ASSERT_TRUE(server.started()) << server.log();
    Client client(server.address());
    std::atomic<bool> streaming{false};
    std::vector<v1::PlanUpdate> updates;
    grpc::Status planStatus;
    std::thread plan(
        [&]
        {
            planStatus = client.plan(servicetest::problemRequest("dividing_walls", 4, 4.0, "rrtstar"),
                                     [&](const v1::PlanUpdate &update)
                                     {
                                         updates.push_back(update);
                                         streaming = true;
                                         return true;
                                     });
        });
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!streaming && std::chrono::steady_clock::now() < until)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(streaming);

    server.process().kill(SIGTERM);
    Client probe(server.healthAddress());
    Serving::ServingStatus serving = Serving::SERVING;
    while (serving == Serving::SERVING && std::chrono::steady_clock::now() < until)
    {
        ASSERT_TRUE(probe.health(serving, "", 5.0).ok());
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_EQ(serving, Serving::NOT_SERVING);
    plan.join();
    EXPECT_TRUE(planStatus.ok()) << planStatus.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().kind(), v1::FINAL);
    EXPECT_EQ(server.process().wait(60.0), 0);
}

TEST(ServiceConnectionAge, NegativeOrNonNumericAgeStopsTheStart)
{
    for (const std::string &age : {"-1", "nan"})
    {
        Server server({"--max-connection-age", age});
        EXPECT_FALSE(server.started());
        EXPECT_NE(server.process().wait(30.0), 0);
        if (age == "-1")
        {
            EXPECT_EQ(server.process().wait(30.0), 2);
            EXPECT_NE(server.log().find("--max-connection-age must be 0 (off) or a positive number"), std::string::npos)
                << server.log();
        }
    }
}

TEST(ServiceConnectionAge, ServerClosesOldConnectionsButLetsStreamsFinish)
{
    Server server({"--max-connection-age", "1", "--max-budget", "10"});
    ASSERT_TRUE(server.started()) << server.log();
    EXPECT_TRUE(server.logContains("max_connection_age=1")) << server.log();
    Client client(server.address());
    ASSERT_TRUE(client.waitForConnected(30.0));

    // A stream that outlives the age still ends with its FINAL update (the grace covers a whole budget).
    std::vector<v1::PlanUpdate> updates;
    const auto status = client.plan(servicetest::problemRequest("dividing_walls", 4, 3.0, "rrtstar"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().kind(), v1::FINAL);
    EXPECT_GE(updates.back().elapsed(), 2.5);

    // Once idle past the age, the server's GOAWAY sends the channel back to IDLE (the client would re-resolve).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (client.channel()->GetState(false) == GRPC_CHANNEL_READY && std::chrono::steady_clock::now() < until)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_NE(client.channel()->GetState(false), GRPC_CHANNEL_READY);
    v1::ServerInfo info;
    EXPECT_TRUE(client.serverInfo(info).ok());
}
