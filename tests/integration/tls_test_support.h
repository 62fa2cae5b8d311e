#pragma once
// Shared by the transport-security tests: throw-away certificates made with deploy/tls/make-test-certs.sh, and
// gitstar-server started with any flags, without the plaintext client that ServerProcess connects.

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "service_test_support.h"

namespace gitstar::tlstest
{
    /** A temporary directory with ca.crt, server.*, client.*, rogue-ca.crt, rogue-client.*, token, wrong-token;
        removed on destruction. */
    class TestCertificates
    {
    public:
        TestCertificates()
        {
            char pattern[] = "/tmp/gitstar-tls-test-XXXXXX";
            if (mkdtemp(pattern) == nullptr)
            {
                ADD_FAILURE() << "mkdtemp failed";
                return;
            }
            directory_ = pattern;
            const std::string command = std::string(GITSTAR_SOURCE_DIR) + "/deploy/tls/make-test-certs.sh " +
                                        directory_ + " >" + directory_ + "/make.log 2>&1";
            ok_ = std::system(command.c_str()) == 0;
            if (!ok_)
            {
                ADD_FAILURE() << "make-test-certs.sh failed; see " << directory_ << "/make.log";
            }
        }

        ~TestCertificates()
        {
            if (!directory_.empty() && !::testing::Test::HasFailure())
            {
                std::system(("rm -rf " + directory_).c_str());
            }
        }

        TestCertificates(const TestCertificates &) = delete;
        TestCertificates &operator=(const TestCertificates &) = delete;

        bool ok() const { return ok_; }
        std::string path(const std::string &name) const { return directory_ + "/" + name; }

        std::string read(const std::string &name) const
        {
            std::ifstream in(path(name));
            std::stringstream text;
            text << in.rdbuf();
            std::string value = text.str();
            while (!value.empty() && (value.back() == '\n' || value.back() == ' '))
            {
                value.pop_back();
            }
            return value;
        }

        /** Writes content to a new file in the directory and returns its path. */
        std::string write(const std::string &name, const std::string &content) const
        {
            std::ofstream(path(name)) << content;
            return path(name);
        }

        ConnectionOptions trusting(const std::string &ca = "ca.crt") const
        {
            ConnectionOptions options;
            options.tlsCa = path(ca);
            return options;
        }

        ConnectionOptions withClientCertificate(const std::string &stem = "client") const
        {
            ConnectionOptions options = trusting();
            options.tlsCert = path(stem + ".crt");
            options.tlsKey = path(stem + ".key");
            return options;
        }

    private:
        std::string directory_;
        bool ok_{false};
    };

    /** gitstar-server with the given flags (plus ephemeral loopback ports unless the flags name --listen). */
    class Server
    {
    public:
        explicit Server(std::vector<std::string> flags, const std::vector<std::string> &environment = {})
        {
            std::vector<std::string> argv{std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-server", "--metrics-listen",
                                          "off", "--workers", "2"};
            bool listenGiven = false;
            for (const auto &flag : flags)
            {
                listenGiven = listenGiven || flag == "--listen";
            }
            if (!listenGiven)
            {
                argv.insert(argv.end(), {"--listen", "127.0.0.1:0"});
            }
            argv.insert(argv.end(), flags.begin(), flags.end());
            logPath_ = "/tmp/gitstar-tls-test-" + std::to_string(getpid()) + "-" + std::to_string(counter()++) + ".log";
            process_ = std::make_unique<servicetest::ChildProcess>(argv, logPath_, environment);
            const std::string line = process_->readLine(60.0);
            address_ = field(line, "grpc=");
            healthAddress_ = field(line, "health=");
        }

        ~Server()
        {
            process_.reset();
            if (!::testing::Test::HasFailure())
            {
                std::remove(logPath_.c_str());
            }
        }

        /** True once the server printed its listening line. */
        bool started() const { return !address_.empty(); }
        const std::string &address() const { return address_; }
        /** "off" when no --health-listen was given. */
        const std::string &healthAddress() const { return healthAddress_; }
        servicetest::ChildProcess &process() { return *process_; }

        /** Waits until the server's log holds text: the log line may trail the stdout line that started() saw. */
        bool logContains(const std::string &text, double timeoutSeconds = 30.0) const
        {
            const auto until =
                std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(timeoutSeconds));
            while (log().find(text) == std::string::npos)
            {
                if (std::chrono::steady_clock::now() >= until)
                {
                    return false;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            return true;
        }

        std::string log() const
        {
            std::ifstream in(logPath_);
            std::stringstream text;
            text << in.rdbuf();
            return text.str();
        }

    private:
        static std::string field(const std::string &line, const std::string &key)
        {
            const auto at = line.find(key);
            if (at == std::string::npos)
            {
                return "";
            }
            const auto end = line.find(' ', at);
            return line.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
        }

        static int &counter()
        {
            static int value = 0;
            return value;
        }

        std::unique_ptr<servicetest::ChildProcess> process_;
        std::string address_;
        std::string healthAddress_;
        std::string logPath_;
    };

    inline std::vector<std::string> tlsFlags(const TestCertificates &certificates)
    {
        return {"--tls-cert", certificates.path("server.crt"), "--tls-key", certificates.path("server.key")};
    }

    /** The health status through a client with options; the gRPC status tells whether the call got through. */
    inline grpc::Status checkHealth(const std::string &address, const ConnectionOptions &options,
                                    grpc::health::v1::HealthCheckResponse::ServingStatus &serving)
    {
        Client client(address, options);
        return client.health(serving, "", 10.0);
    }

    inline grpc::Status callServerInfo(const std::string &address, const ConnectionOptions &options)
    {
        Client client(address, options);
        v1::ServerInfo info;
        return client.serverInfo(info, 10.0);
    }
}  // namespace gitstar::tlstest
