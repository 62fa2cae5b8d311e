#pragma once
// Shared by the service integration tests: runs the real gitstar-server on loopback with ephemeral ports and
// always stops it (by PID) when the test ends, whether it passed or not.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "gitstar/client/Client.h"

namespace gitstar
{
    namespace servicetest
    {
        /** A child process started with fork/exec; SIGKILLed and reaped on destruction if still running. */
        class ChildProcess
        {
        public:
            /** Starts argv[0] with the arguments; its stdout goes to a pipe this object reads, stderr to logPath. */
            ChildProcess(const std::vector<std::string> &argv, const std::string &logPath,
                         const std::vector<std::string> &environment = {})
            {
                int pipeFds[2];
                if (pipe(pipeFds) != 0)
                {
                    return;
                }
                pid_ = fork();
                if (pid_ == 0)
                {
                    // Die with the test, even if it crashes.
                    prctl(PR_SET_PDEATHSIG, SIGKILL);
                    dup2(pipeFds[1], STDOUT_FILENO);
                    const int log = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                    if (log >= 0)
                    {
                        dup2(log, STDERR_FILENO);
                    }
                    close(pipeFds[0]);
                    close(pipeFds[1]);
                    for (const auto &variable : environment)
                    {
                        putenv(const_cast<char *>(variable.c_str()));
                    }
                    std::vector<char *> args;
                    for (const auto &arg : argv)
                    {
                        args.push_back(const_cast<char *>(arg.c_str()));
                    }
                    args.push_back(nullptr);
                    execv(args[0], args.data());
                    _exit(127);
                }
                close(pipeFds[1]);
                out_ = pipeFds[0];
            }

            ~ChildProcess()
            {
                kill(SIGKILL);
                wait(10.0);
                if (out_ >= 0)
                {
                    close(out_);
                }
            }

            ChildProcess(const ChildProcess &) = delete;
            ChildProcess &operator=(const ChildProcess &) = delete;

            pid_t pid() const { return pid_; }

            void kill(int signal)
            {
                if (pid_ > 0 && !exited_)
                {
                    ::kill(pid_, signal);
                }
            }

            /** Reads one stdout line; empty on timeout or end of output. */
            std::string readLine(double timeoutSeconds)
            {
                const auto until =
                    std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                           std::chrono::duration<double>(timeoutSeconds));
                for (;;)
                {
                    const auto newline = buffer_.find('\n');
                    if (newline != std::string::npos)
                    {
                        std::string line = buffer_.substr(0, newline);
                        buffer_.erase(0, newline + 1);
                        return line;
                    }
                    const auto left =
                        std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now())
                            .count();
                    if (left <= 0 || out_ < 0)
                    {
                        return "";
                    }
                    pollfd fd{out_, POLLIN, 0};
                    if (poll(&fd, 1, static_cast<int>(left)) <= 0)
                    {
                        return "";
                    }
                    char chunk[4096];
                    const ssize_t n = read(out_, chunk, sizeof chunk);
                    if (n <= 0)
                    {
                        return "";
                    }
                    buffer_.append(chunk, static_cast<std::size_t>(n));
                }
            }

            /** Waits for the process to end; returns its exit code, 128+signal if killed, -1 on timeout. */
            int wait(double timeoutSeconds)
            {
                if (pid_ <= 0)
                {
                    return -1;
                }
                if (exited_)
                {
                    return exitCode_;
                }
                const auto until =
                    std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                           std::chrono::duration<double>(timeoutSeconds));
                for (;;)
                {
                    int status = 0;
                    const pid_t done = waitpid(pid_, &status, WNOHANG);
                    if (done == pid_)
                    {
                        exited_ = true;
                        exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                        return exitCode_;
                    }
                    if (done < 0 || std::chrono::steady_clock::now() >= until)
                    {
                        return -1;
                    }
                    std::this_thread::sleep_for(std::chrono::milliseconds(10));
                }
            }

            bool running()
            {
                if (exited_ || pid_ <= 0)
                {
                    return false;
                }
                return wait(0.0) == -1;
            }

        private:
            pid_t pid_{-1};
            int out_{-1};
            std::string buffer_;
            bool exited_{false};
            int exitCode_{-1};
        };

        /** A TCP port on 127.0.0.1 that was free a moment ago. */
        inline int freeLoopbackPort()
        {
            const int fd = socket(AF_INET, SOCK_STREAM, 0);
            sockaddr_in address{};
            address.sin_family = AF_INET;
            address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            address.sin_port = 0;
            socklen_t length = sizeof address;
            int port = 0;
            if (bind(fd, reinterpret_cast<sockaddr *>(&address), sizeof address) == 0 &&
                getsockname(fd, reinterpret_cast<sockaddr *>(&address), &length) == 0)
            {
                port = ntohs(address.sin_port);
            }
            close(fd);
            return port;
        }

        /** gitstar-server on 127.0.0.1 with ephemeral gRPC and metrics ports. */
        class ServerProcess
        {
        public:
            explicit ServerProcess(const std::vector<std::string> &extraArguments = {})
            {
                std::vector<std::string> argv{std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-server",
                                              "--listen",
                                              "127.0.0.1:0",
                                              "--metrics-listen",
                                              "127.0.0.1:0",
                                              "--log-level",
                                              "info"};
                argv.insert(argv.end(), extraArguments.begin(), extraArguments.end());
                logPath_ = "/tmp/gitstar-service-test-" + std::to_string(getpid()) + "-" + std::to_string(counter()++) +
                           ".log";
                process_ = std::make_unique<ChildProcess>(argv, logPath_);
                const std::string line = process_->readLine(60.0);
                const auto grpcAt = line.find("grpc=");
                const auto metricsAt = line.find(" metrics=");
                const auto workersAt = line.find(" workers=");
                if (grpcAt == std::string::npos || metricsAt == std::string::npos || workersAt == std::string::npos)
                {
                    ADD_FAILURE() << "gitstar-server did not report its ports; got '" << line << "'; log " << logPath_;
                    return;
                }
                address_ = line.substr(grpcAt + 5, metricsAt - grpcAt - 5);
                metricsAddress_ = line.substr(metricsAt + 9, workersAt - metricsAt - 9);
                client_ = std::make_unique<Client>(address_);
                if (!client_->waitForConnected(30.0))
                {
                    ADD_FAILURE() << "could not connect to " << address_;
                }
            }

            ~ServerProcess()
            {
                if (process_ && process_->running())
                {
                    process_->kill(SIGKILL);
                }
                process_.reset();
                if (!::testing::Test::HasFailure())
                {
                    std::remove(logPath_.c_str());
                }
            }

            bool started() const { return client_ != nullptr; }
            const std::string &address() const { return address_; }
            const std::string &metricsAddress() const { return metricsAddress_; }
            const std::string &logPath() const { return logPath_; }
            Client &client() { return *client_; }
            ChildProcess &process() { return *process_; }

        private:
            static int &counter()
            {
                static int value = 0;
                return value;
            }

            std::unique_ptr<ChildProcess> process_;
            std::unique_ptr<Client> client_;
            std::string address_;
            std::string metricsAddress_;
            std::string logPath_;
        };

        /** A plan on a built-in problem. */
        inline v1::PlanRequest problemRequest(const std::string &name, unsigned int dimension, double budget,
                                              const std::string &planner = "")
        {
            v1::PlanRequest request;
            request.mutable_problem()->set_name(name);
            request.mutable_problem()->set_dimension(dimension);
            request.set_allowed_planning_time(budget);
            request.set_planner_id(planner);
            return request;
        }

        /** Runs a shell command and returns its stdout. */
        inline std::string runCommand(const std::string &command)
        {
            std::string output;
            FILE *pipe = popen(command.c_str(), "r");
            if (pipe == nullptr)
            {
                return output;
            }
            char chunk[4096];
            std::size_t n = 0;
            while ((n = fread(chunk, 1, sizeof chunk, pipe)) > 0)
            {
                output.append(chunk, n);
            }
            pclose(pipe);
            return output;
        }
    }  // namespace servicetest
}  // namespace gitstar
