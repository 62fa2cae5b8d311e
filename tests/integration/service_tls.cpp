// TLS, mutual TLS and certificate checks against the real gitstar-server, with certificates made at test time.
#include <gtest/gtest.h>

#include "tls_test_support.h"

using namespace gitstar;
using namespace gitstar::tlstest;
using Serving = grpc::health::v1::HealthCheckResponse;

namespace
{
    class ServiceTls : public ::testing::Test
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

    private:
        static TestCertificates *certificates_;
    };

    TestCertificates *ServiceTls::certificates_ = nullptr;

    std::vector<std::string> plus(std::vector<std::string> flags, const std::vector<std::string> &more)
    {
        flags.insert(flags.end(), more.begin(), more.end());
        return flags;
    }
}  // namespace

TEST_F(ServiceTls, TlsClientPlansWithStreamedFinalUpdate)
{
    Server server(tlsFlags(certificates()));
    ASSERT_TRUE(server.started()) << server.log();
    EXPECT_TRUE(server.logContains("transport=tls")) << server.log();
    Client client(server.address(), certificates().trusting());
    std::vector<v1::PlanUpdate> updates;
    const auto status = client.plan(servicetest::problemRequest("dividing_walls", 4, 0.5, "rrtconnect"), updates);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().kind(), v1::FINAL);
    EXPECT_EQ(updates.back().code(), v1::SUCCESS) << updates.back().message();
}

TEST_F(ServiceTls, CertificateNameOverrideIsChecked)
{
    Server server(tlsFlags(certificates()));
    ASSERT_TRUE(server.started()) << server.log();
    auto options = certificates().trusting();
    options.serverNameOverride = "localhost";
    Serving::ServingStatus serving{};
    EXPECT_TRUE(checkHealth(server.address(), options, serving).ok());
    // The certificate names 127.0.0.1, ::1 and localhost only.
    options.serverNameOverride = "planner.example.com";
    EXPECT_EQ(checkHealth(server.address(), options, serving).error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST_F(ServiceTls, PlaintextClientAgainstTlsServerFails)
{
    Server server(tlsFlags(certificates()));
    ASSERT_TRUE(server.started()) << server.log();
    Serving::ServingStatus serving{};
    const auto status = checkHealth(server.address(), ConnectionOptions(), serving);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE) << status.error_message();
}

TEST_F(ServiceTls, ClientTrustingAnotherCaFails)
{
    Server server(tlsFlags(certificates()));
    ASSERT_TRUE(server.started()) << server.log();
    Serving::ServingStatus serving{};
    const auto status = checkHealth(server.address(), certificates().trusting("rogue-ca.crt"), serving);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE) << status.error_message();
}

TEST_F(ServiceTls, MutualTlsRequiresATrustedClientCertificate)
{
    Server server(plus(tlsFlags(certificates()), {"--tls-client-ca", certificates().path("ca.crt")}));
    ASSERT_TRUE(server.started()) << server.log();
    EXPECT_TRUE(server.logContains("transport=mtls")) << server.log();
    Serving::ServingStatus serving{};

    const auto withoutCertificate = checkHealth(server.address(), certificates().trusting(), serving);
    EXPECT_EQ(withoutCertificate.error_code(), grpc::StatusCode::UNAVAILABLE) << withoutCertificate.error_message();

    const auto rogue = checkHealth(server.address(), certificates().withClientCertificate("rogue-client"), serving);
    EXPECT_EQ(rogue.error_code(), grpc::StatusCode::UNAVAILABLE) << rogue.error_message();

    serving = Serving::UNKNOWN;
    const auto trusted = checkHealth(server.address(), certificates().withClientCertificate(), serving);
    ASSERT_TRUE(trusted.ok()) << trusted.error_message();
    EXPECT_EQ(serving, Serving::SERVING);
    EXPECT_TRUE(callServerInfo(server.address(), certificates().withClientCertificate()).ok());
}

TEST_F(ServiceTls, BadCertificateFilesStopTheStartWithExitTwo)
{
    struct Case
    {
        std::vector<std::string> flags;
        std::string message;
    };
    const std::string missing = certificates().path("no-such.crt");
    const std::string notPem = certificates().write("not-pem.crt", "hello\n");
    const std::vector<Case> cases{
        {{"--tls-cert", missing, "--tls-key", certificates().path("server.key")}, "--tls-cert: cannot read"},
        {{"--tls-cert", certificates().path("server.crt"), "--tls-key", missing}, "--tls-key: cannot read"},
        {{"--tls-cert", notPem, "--tls-key", certificates().path("server.key")}, "holds no PEM certificate"},
        {{"--tls-cert", certificates().path("server.crt"), "--tls-key", certificates().path("client.key")},
         "does not match the certificate"},
        {{"--tls-cert", certificates().path("server.crt")}, "--tls-cert needs --tls-key"},
        {{"--tls-client-ca", certificates().path("ca.crt")}, "--tls-client-ca needs --tls-cert"},
        {plus(tlsFlags(certificates()), {"--tls-client-ca", missing}), "--tls-client-ca: cannot read"},
    };
    for (const auto &testCase : cases)
    {
        Server server(testCase.flags);
        EXPECT_FALSE(server.started());
        EXPECT_EQ(server.process().wait(30.0), 2) << testCase.message;
        EXPECT_NE(server.log().find(testCase.message), std::string::npos)
            << "expected '" << testCase.message << "' in:\n"
            << server.log();
    }
}

TEST_F(ServiceTls, PlaintextOnlyOnLoopbackUnlessInsecure)
{
    {
        Server refused({"--listen", "0.0.0.0:0"});
        EXPECT_FALSE(refused.started());
        EXPECT_EQ(refused.process().wait(30.0), 2);
        EXPECT_TRUE(refused.logContains("--listen 0.0.0.0:0 is not a loopback address")) << refused.log();
    }
    {
        Server insecure({"--listen", "0.0.0.0:0", "--insecure"});
        ASSERT_TRUE(insecure.started()) << insecure.log();
        EXPECT_TRUE(insecure.logContains("warn")) << insecure.log();
        EXPECT_TRUE(insecure.logContains("--insecure: serving plaintext")) << insecure.log();
        const std::string port = insecure.address().substr(insecure.address().rfind(':'));
        Serving::ServingStatus serving{};
        EXPECT_TRUE(checkHealth("127.0.0.1" + port, ConnectionOptions(), serving).ok());
    }
    {
        // The environment equivalent, as the container image and compose use it.
        Server fromEnvironment({"--listen", "0.0.0.0:0"}, {"GITSTAR_INSECURE=true"});
        EXPECT_TRUE(fromEnvironment.started()) << fromEnvironment.log();
    }
    {
        // TLS needs no --insecure on any address.
        Server tls(plus(tlsFlags(certificates()), {"--listen", "0.0.0.0:0"}));
        ASSERT_TRUE(tls.started()) << tls.log();
        const std::string port = tls.address().substr(tls.address().rfind(':'));
        Serving::ServingStatus serving{};
        EXPECT_TRUE(checkHealth("127.0.0.1" + port, certificates().trusting(), serving).ok());
    }
}

TEST_F(ServiceTls, CliHealthOverTls)
{
    Server server(plus(tlsFlags(certificates()), {"--tls-client-ca", certificates().path("ca.crt")}));
    ASSERT_TRUE(server.started()) << server.log();
    const std::string cli = std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar";
    const std::string tls = " --tls-ca " + certificates().path("ca.crt") + " --tls-cert " +
                            certificates().path("client.crt") + " --tls-key " + certificates().path("client.key");
    // Flags before the subcommand, and after it.
    for (const std::string &arguments : {tls + " health", std::string(" health") + tls})
    {
        const std::string command = cli + " --server " + server.address() + arguments + "; echo exit=$?";
        EXPECT_EQ(servicetest::runCommand(command), "SERVING\nexit=0\n") << command;
    }
    // The same from the environment, as the container HEALTHCHECK runs it.
    const std::string environment = "GITSTAR_TLS_CA=" + certificates().path("ca.crt") +
                                    " GITSTAR_CLIENT_CERT=" + certificates().path("client.crt") +
                                    " GITSTAR_CLIENT_KEY=" + certificates().path("client.key") +
                                    " GITSTAR_SERVER=" + server.address() + " ";
    EXPECT_EQ(servicetest::runCommand(environment + cli + " health; echo exit=$?"), "SERVING\nexit=0\n");
    // Without the client certificate the CLI fails with a non-zero exit.
    const std::string refused =
        servicetest::runCommand(cli + " --server " + server.address() + " --tls-ca " + certificates().path("ca.crt") +
                                " health --timeout 5 2>&1; echo exit=$?");
    EXPECT_NE(refused.find("UNAVAILABLE"), std::string::npos) << refused;
    EXPECT_NE(refused.find("exit=1"), std::string::npos) << refused;
    const std::string unreadable =
        servicetest::runCommand(cli + " --tls-ca " + certificates().path("nothing.crt") + " health 2>&1; echo exit=$?");
    EXPECT_NE(unreadable.find("cannot read"), std::string::npos) << unreadable;
    EXPECT_NE(unreadable.find("exit=2"), std::string::npos) << unreadable;
}
