// Bearer token: every call but the health service needs "authorization: Bearer <token>", over TLS (call
// credentials) and over plaintext loopback (per-call metadata).
#include <gtest/gtest.h>

#include "tls_test_support.h"

using namespace gitstar;
using namespace gitstar::tlstest;
using Serving = grpc::health::v1::HealthCheckResponse;

namespace
{
    class ServiceToken : public ::testing::TestWithParam<bool>
    {
    protected:
        static void SetUpTestSuite() { certificates_ = new TestCertificates(); }
        static void TearDownTestSuite()
        {
            delete certificates_;
            certificates_ = nullptr;
        }
        void SetUp() override { ASSERT_TRUE(certificates_->ok()); }

        static TestCertificates &certificates() { return *certificates_; }

        bool overTls() const { return GetParam(); }

        std::vector<std::string> serverFlags() const
        {
            std::vector<std::string> flags{"--token-file", certificates().path("token")};
            if (overTls())
            {
                const auto tls = tlsFlags(certificates());
                flags.insert(flags.end(), tls.begin(), tls.end());
            }
            return flags;
        }

        ConnectionOptions client() const { return overTls() ? certificates().trusting() : ConnectionOptions(); }

    private:
        static TestCertificates *certificates_;
    };

    TestCertificates *ServiceToken::certificates_ = nullptr;
}  // namespace

TEST_P(ServiceToken, MissingOrWrongTokenIsUnauthenticated)
{
    Server server(serverFlags());
    ASSERT_TRUE(server.started()) << server.log();
    EXPECT_TRUE(server.logContains("token=required")) << server.log();

    const auto missing = callServerInfo(server.address(), client());
    EXPECT_EQ(missing.error_code(), grpc::StatusCode::UNAUTHENTICATED) << missing.error_message();
    EXPECT_NE(missing.error_message().find("missing authorization metadata"), std::string::npos)
        << missing.error_message();

    auto wrong = client();
    wrong.tokenFile = certificates().path("wrong-token");
    const auto wrongStatus = callServerInfo(server.address(), wrong);
    EXPECT_EQ(wrongStatus.error_code(), grpc::StatusCode::UNAUTHENTICATED) << wrongStatus.error_message();
    EXPECT_NE(wrongStatus.error_message().find("invalid bearer token"), std::string::npos)
        << wrongStatus.error_message();

    // A prefix of the right token is still wrong.
    auto prefix = client();
    prefix.token = certificates().read("token").substr(0, 10);
    EXPECT_EQ(callServerInfo(server.address(), prefix).error_code(), grpc::StatusCode::UNAUTHENTICATED);

    // Plans are refused too, before any planning starts.
    Client unauthenticated(server.address(), client());
    std::vector<v1::PlanUpdate> updates;
    const auto plan =
        unauthenticated.plan(servicetest::problemRequest("dividing_walls", 4, 0.5, "rrtconnect"), updates);
    EXPECT_EQ(plan.error_code(), grpc::StatusCode::UNAUTHENTICATED) << plan.error_message();
    EXPECT_TRUE(updates.empty());
}

TEST_P(ServiceToken, RightTokenPlans)
{
    Server server(serverFlags());
    ASSERT_TRUE(server.started()) << server.log();
    auto right = client();
    right.tokenFile = certificates().path("token");
    EXPECT_TRUE(callServerInfo(server.address(), right).ok());
    Client client(server.address(), right);
    std::vector<v1::PlanUpdate> updates;
    const auto status = client.plan(servicetest::problemRequest("dividing_walls", 4, 0.5, "rrtconnect"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().kind(), v1::FINAL);
}

TEST_P(ServiceToken, HealthNeedsNoToken)
{
    Server server(serverFlags());
    ASSERT_TRUE(server.started()) << server.log();
    Serving::ServingStatus serving{};
    const auto status = checkHealth(server.address(), client(), serving);
    ASSERT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(serving, Serving::SERVING);
}

INSTANTIATE_TEST_SUITE_P(Transport, ServiceToken, ::testing::Values(true, false),
                         [](const auto &info) { return info.param ? "OverTls" : "OverPlaintextLoopback"; });

TEST(ServiceTokenFile, EmptyOrMissingTokenFileStopsTheStart)
{
    TestCertificates certificates;
    ASSERT_TRUE(certificates.ok());
    const std::string empty = certificates.write("empty-token", "  \n");
    for (const auto &[file, message] : std::vector<std::pair<std::string, std::string>>{
             {empty, "--token-file: '" + empty + "' is empty"},
             {certificates.path("no-such-token"), "--token-file: cannot read"}})
    {
        Server server({"--token-file", file});
        EXPECT_FALSE(server.started());
        EXPECT_EQ(server.process().wait(30.0), 2);
        EXPECT_NE(server.log().find(message), std::string::npos) << server.log();
    }
    // A token would cross the network in clear: plaintext plus token is loopback only, even with --insecure.
    Server routable({"--listen", "0.0.0.0:0", "--insecure", "--token-file", certificates.path("token")});
    EXPECT_EQ(routable.process().wait(30.0), 2);
    EXPECT_TRUE(routable.logContains("--token-file over plaintext needs a loopback --listen")) << routable.log();
}

TEST(ServiceTokenPython, PythonClientPlansWithMutualTlsAndToken)
{
    const std::string pythonDir = std::string(GITSTAR_BINARY_DIR) + "/python";
    if (access("/usr/bin/python3", X_OK) != 0 || access((pythonDir + "/gitstar_client.py").c_str(), R_OK) != 0)
    {
        GTEST_SKIP() << "no /usr/bin/python3 or no generated Python client in " << pythonDir;
    }
    TestCertificates certificates;
    ASSERT_TRUE(certificates.ok());
    auto flags = tlsFlags(certificates);
    flags.insert(flags.end(),
                 {"--tls-client-ca", certificates.path("ca.crt"), "--token-file", certificates.path("token")});
    Server server(flags);
    ASSERT_TRUE(server.started()) << server.log();
    const std::string base = "PYTHONPATH=" + pythonDir + " timeout 60 /usr/bin/python3 " + pythonDir +
                             "/gitstar_client.py --server " + server.address() + " --tls-ca " +
                             certificates.path("ca.crt") + " --tls-cert " + certificates.path("client.crt") +
                             " --tls-key " + certificates.path("client.key");
    const std::string planned =
        servicetest::runCommand(base + " --token-file " + certificates.path("token") +
                                " --problem dividing_walls --dim 4 --time 0.5 --planner rrtconnect --json 2>&1; "
                                "echo exit=$?");
    EXPECT_NE(planned.find("\"kind\": \"FINAL\""), std::string::npos) << planned;
    EXPECT_NE(planned.find("exit=0"), std::string::npos) << planned;
    const std::string refused = servicetest::runCommand(base + " --token-file " + certificates.path("wrong-token") +
                                                        " --info 2>&1; echo exit=$?");
    EXPECT_NE(refused.find("UNAUTHENTICATED: invalid bearer token"), std::string::npos) << refused;
    EXPECT_NE(refused.find("exit=1"), std::string::npos) << refused;
}
