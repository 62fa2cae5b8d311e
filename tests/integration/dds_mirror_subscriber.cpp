// DdsMirror in this process, a subscriber (gitstar-dds-echo) in another: what a robot controller on the same
// host would receive. Each test pins Cyclone to loopback and uses a domain of its own.
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/DdsMirror.h")
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gitstar/dds/DdsMirror.h"
#include "gitstar/dds/LoopbackConfig.h"

extern char **environ;

using namespace gitstar::dds;

namespace
{
    class LoopbackEnvironment : public ::testing::Environment
    {
    public:
        void SetUp() override { setenv("CYCLONEDDS_URI", loopbackConfig().c_str(), 1); }
    };
    const auto *const kEnvironment = ::testing::AddGlobalTestEnvironment(new LoopbackEnvironment);

    /** A child process whose stdout goes to a file; killed on destruction if still running, so a failing test
        never leaves subscribers behind. */
    class ChildProcess
    {
    public:
        ChildProcess(const std::vector<std::string> &args, const std::string &stdoutPath)
            : stderrPath_(stdoutPath + ".err")
        {
            std::vector<char *> argv;
            for (const std::string &arg : args)
            {
                argv.push_back(const_cast<char *>(arg.c_str()));
            }
            argv.push_back(nullptr);
            posix_spawn_file_actions_t actions;
            posix_spawn_file_actions_init(&actions);
            posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                             0644);
            posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                             0644);
            const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
            posix_spawn_file_actions_destroy(&actions);
            if (rc != 0)
            {
                pid_ = -1;
            }
        }

        ~ChildProcess()
        {
            if (pid_ > 0 && !exited_)
            {
                kill(pid_, SIGKILL);
                waitpid(pid_, nullptr, 0);
            }
            std::remove(stderrPath_.c_str());
        }

        /** True once the child has said on stderr that its reader matched a writer (see runDdsEcho). */
        bool waitUntilMatched(std::chrono::seconds timeout) const
        {
            const auto deadline = std::chrono::steady_clock::now() + timeout;
            while (std::chrono::steady_clock::now() < deadline)
            {
                std::ifstream in(stderrPath_);
                const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                if (text.find("dds-echo: matched") != std::string::npos)
                {
                    return true;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            return false;
        }

        bool started() const { return pid_ > 0; }

        /** Waits for the exit code; -1 if the process is still running after timeout (it is then killed). */
        int wait(std::chrono::seconds timeout)
        {
            const auto deadline = std::chrono::steady_clock::now() + timeout;
            while (std::chrono::steady_clock::now() < deadline)
            {
                int status = 0;
                if (waitpid(pid_, &status, WNOHANG) == pid_)
                {
                    exited_ = true;
                    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            return -1;
        }

    private:
        std::string stderrPath_;
        pid_t pid_{-1};
        bool exited_{false};
    };

    std::string echoBinary()
    {
        return std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-dds-echo";
    }

    std::string scratchFile(const std::string &name)
    {
        const char *tmp = std::getenv("TMPDIR");
        return std::string(tmp != nullptr ? tmp : "/tmp") + "/gitstar_dds_" + std::to_string(getpid()) + "_" + name;
    }

    std::vector<nlohmann::json> readJsonLines(const std::string &path)
    {
        std::vector<nlohmann::json> lines;
        std::ifstream in(path);
        std::string line;
        while (std::getline(in, line))
        {
            if (!line.empty())
            {
                lines.push_back(nlohmann::json::parse(line));
            }
        }
        return lines;
    }

    /** A fresh domain per test, so that tests running in parallel (ctest -j) never see each other. */
    MirrorOptions testOptions(int salt)
    {
        MirrorOptions options;
        options.domainId = static_cast<std::uint32_t>((getpid() * 7 + salt) % 200) + 10;
        options.frameId = "base_link";
        return options;
    }

    std::vector<std::string> echoArgs(const MirrorOptions &options, const std::string &topic, int count)
    {
        return {echoBinary(),
                "--domain",
                std::to_string(options.domainId),
                "--topic",
                topic,
                "--count",
                std::to_string(count),
                "--format",
                "json",
                "--timeout",
                "120"};
    }

    /** A 7-joint path of n waypoints with values no JSON printer could round-trip by accident. */
    std::vector<std::vector<double>> randomPath(std::size_t n, std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> angle(-2.8, 2.8);
        std::vector<std::vector<double>> path(n, std::vector<double>(7));
        for (auto &waypoint : path)
        {
            for (double &value : waypoint)
            {
                value = angle(rng);
            }
        }
        return path;
    }

    const std::vector<std::string> kJoints{"j1", "j2", "j3", "j4", "j5", "j6", "j7"};
    // Panda-like limits; the request asks for 40 % speed and 30 % acceleration.
    const TrajectoryTiming kTiming{
        {{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61}, {15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0}}, {0.4, 0.3}};
}  // namespace

namespace
{
    /** The echo (waking through a wait set, or taking in a listener) gets every update in order, intact. */
    void expectEveryUpdateInOrder(int salt, bool listener)
    {
        const MirrorOptions options = testOptions(salt);
        DdsMirror mirror(options);
        const std::string out = scratchFile(listener ? "updates_listener.jsonl" : "updates.jsonl");
        const int improvements = 8;
        std::vector<std::string> args = echoArgs(options, options.planUpdatesTopic, improvements + 1);
        if (listener)
        {
            args.push_back("--listener");
        }
        ChildProcess echo(args, out);
        ASSERT_TRUE(echo.started()) << echoBinary();
        ASSERT_TRUE(mirror.waitForSubscribers(MirrorTopic::PlanUpdates, 1, std::chrono::seconds(60)));
        ASSERT_TRUE(echo.waitUntilMatched(std::chrono::seconds(60)));

        std::mt19937 rng(42);
        std::vector<UpdateRecord> sent;
        double cost = 100.0;
        for (int i = 0; i <= improvements; ++i)
        {
            UpdateRecord update;
            update.requestId = "req-" + std::to_string(getpid());
            update.sequence = static_cast<std::uint32_t>(i + 1);
            update.kind = i == improvements ? UpdateKind::Final : UpdateKind::Improved;
            update.resultCode = "SUCCESS";
            cost *= 0.9 - 0.01 * i;
            update.cost = cost;
            update.elapsedSeconds = 0.05 * (i + 1) + 1.0 / 3.0;
            update.jointNames = kJoints;
            update.waypoints = randomPath(10 + 10 * static_cast<std::size_t>(i), rng);
            mirror.publish(update);
            sent.push_back(std::move(update));
        }
        ASSERT_EQ(echo.wait(std::chrono::seconds(120)), 0) << "the subscriber did not get every update";
        EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();

        const std::vector<nlohmann::json> received = readJsonLines(out);
        ASSERT_EQ(received.size(), sent.size());
        for (std::size_t i = 0; i < sent.size(); ++i)
        {
            const nlohmann::json &got = received[i];
            const UpdateRecord &want = sent[i];
            EXPECT_EQ(got.at("request_id"), want.requestId);
            EXPECT_EQ(got.at("seq").get<std::uint32_t>(), want.sequence) << "updates must arrive in order";
            EXPECT_EQ(got.at("kind"), toString(want.kind));
            EXPECT_EQ(got.at("code"), want.resultCode);
            EXPECT_EQ(got.at("cost").get<double>(), want.cost);
            EXPECT_EQ(got.at("elapsed").get<double>(), want.elapsedSeconds);
            EXPECT_EQ(got.at("joint_names").get<std::vector<std::string>>(), kJoints);
            EXPECT_EQ(got.at("waypoints").get<std::vector<std::vector<double>>>(), want.waypoints);
        }
        EXPECT_EQ(received.back().at("kind"), "FINAL");
        std::remove(out.c_str());
    }
}  // namespace

TEST(DdsMirrorSubscriber, EveryUpdateArrivesInOrderWithTheSameCostsAndWaypoints)
{
    expectEveryUpdateInOrder(1, false);
}

TEST(DdsMirrorSubscriber, ListenerEchoGetsEveryUpdateInOrderToo)
{
    expectEveryUpdateInOrder(6, true);
}

TEST(DdsMirrorSubscriber, ListenerEchoStillTimesOutAndStopsAtItsCount)
{
    const MirrorOptions options = testOptions(7);
    const std::string out = scratchFile("listener_timeout.jsonl");
    // Nobody publishes: the echo's own thread still watches the clock while the listener waits.
    std::vector<std::string> args = echoArgs(options, options.planStatusTopic, 1);
    args.back() = "1";  // --timeout 1
    args.push_back("--listener");
    ChildProcess idle(args, out);
    ASSERT_TRUE(idle.started());
    EXPECT_EQ(idle.wait(std::chrono::seconds(60)), 2) << "timed out without a sample";

    // A late joiner with --count 2 on the TRANSIENT_LOCAL status topic: both plans' latest status arrive from
    // the writer's history, taken in the listener, and the echo exits 0 with exactly two lines.
    DdsMirror mirror(options);
    for (const char *id : {"listener-a", "listener-b"})
    {
        StatusRecord status;
        status.requestId = id;
        status.state = PlanState::Queued;
        status.planner = "rrtconnect";
        ASSERT_EQ(mirror.publishStatus(status), 0u) << mirror.lastError();
    }
    args = echoArgs(options, options.planStatusTopic, 2);
    args.push_back("--listener");
    ChildProcess late(args, out);
    ASSERT_TRUE(late.started());
    ASSERT_EQ(late.wait(std::chrono::seconds(120)), 0);
    const std::vector<nlohmann::json> received = readJsonLines(out);
    ASSERT_EQ(received.size(), 2u);
    for (const nlohmann::json &status : received)
    {
        EXPECT_EQ(status.at("state"), "QUEUED");
        EXPECT_EQ(status.at("planner"), "rrtconnect");
    }
    std::remove(out.c_str());
}

TEST(DdsMirrorSubscriber, RosTypedReaderReceivesATrajectoryWithinTheLimits)
{
    const MirrorOptions options = testOptions(2);
    DdsMirror mirror(options);
    const std::string out = scratchFile("trajectory.jsonl");
    ChildProcess echo(echoArgs(options, options.trajectoryTopic, 1), out);
    ASSERT_TRUE(echo.started());
    ASSERT_TRUE(mirror.waitForSubscribers(MirrorTopic::JointTrajectory, 1, std::chrono::seconds(60)));
    ASSERT_TRUE(echo.waitUntilMatched(std::chrono::seconds(60)));

    std::mt19937 rng(7);
    UpdateRecord final;
    final.requestId = "traj-" + std::to_string(getpid());
    final.sequence = 1;
    final.kind = UpdateKind::Final;
    final.resultCode = "SUCCESS";
    final.cost = 3.0;
    final.jointNames = kJoints;
    final.waypoints = randomPath(12, rng);
    final.timing = kTiming;
    mirror.publish(final);
    ASSERT_EQ(echo.wait(std::chrono::seconds(120)), 0) << "the ROS-typed reader got no trajectory";
    EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();
    EXPECT_EQ(mirror.trajectoriesPublished(), 1u);

    const std::vector<nlohmann::json> received = readJsonLines(out);
    ASSERT_EQ(received.size(), 1u);
    const nlohmann::json &trajectory = received[0];
    EXPECT_EQ(trajectory.at("type"), "trajectory_msgs::msg::dds_::JointTrajectory_");
    EXPECT_EQ(trajectory.at("topic"), "rt/gitstar/joint_trajectory");
    EXPECT_EQ(trajectory.at("frame_id"), "base_link");
    EXPECT_EQ(trajectory.at("joint_names").get<std::vector<std::string>>(), kJoints);
    const nlohmann::json &points = trajectory.at("points");
    ASSERT_GT(points.size(), final.waypoints.size());
    EXPECT_EQ(points.front().at("positions").get<std::vector<double>>(), final.waypoints.front());
    EXPECT_EQ(points.back().at("positions").get<std::vector<double>>(), final.waypoints.back());

    std::int64_t previousNs = -1;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        const nlohmann::json &tfs = points[i].at("time_from_start");
        const std::int64_t ns = tfs.at("sec").get<std::int64_t>() * 1000000000 + tfs.at("nanosec").get<std::int64_t>();
        EXPECT_LT(tfs.at("nanosec").get<std::int64_t>(), 1000000000);
        EXPECT_GT(ns, previousNs) << "time_from_start must strictly increase at point " << i;
        if (i > 0)
        {
            const double dt = (ns - previousNs) * 1e-9;
            const auto now = points[i].at("positions").get<std::vector<double>>();
            const auto before = points[i - 1].at("positions").get<std::vector<double>>();
            for (std::size_t j = 0; j < kJoints.size(); ++j)
            {
                const double limit = kTiming.limits.maxVelocity[j] * kTiming.scaling.velocity;
                // 1 ns of rounding in dt is the only slack.
                EXPECT_LE(std::abs(now[j] - before[j]) / dt, limit * (1.0 + 1e-6))
                    << "joint " << j << " too fast between points " << i - 1 << " and " << i;
            }
        }
        previousNs = ns;
    }
    std::remove(out.c_str());
}

TEST(DdsMirrorSubscriber, LateJoiningStatusReaderGetsTheLatestStatus)
{
    const MirrorOptions options = testOptions(3);
    DdsMirror mirror(options);
    const std::string id = "status-" + std::to_string(getpid());
    for (const PlanState state : {PlanState::Queued, PlanState::Running, PlanState::Succeeded})
    {
        StatusRecord status;
        status.requestId = id;
        status.state = state;
        status.resultCode = state == PlanState::Succeeded ? "SUCCESS" : "";
        status.planner = "rrtconnect";
        status.updates = state == PlanState::Succeeded ? 5 : 0;
        status.bestCost = 1.5;
        mirror.publishStatus(status);
    }
    StatusRecord other;
    other.requestId = id + "-b";
    other.state = PlanState::Running;
    mirror.publishStatus(other);
    ASSERT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();

    // The subscriber starts only now, after every status was written.
    const std::string out = scratchFile("status.jsonl");
    ChildProcess echo(echoArgs(options, options.planStatusTopic, 2), out);
    ASSERT_TRUE(echo.started());
    ASSERT_EQ(echo.wait(std::chrono::seconds(120)), 0) << "the late joiner did not get the retained status";

    const std::vector<nlohmann::json> received = readJsonLines(out);
    ASSERT_EQ(received.size(), 2u);
    for (const nlohmann::json &status : received)
    {
        if (status.at("request_id") == id)
        {
            EXPECT_EQ(status.at("state"), "SUCCEEDED") << "only the latest state is retained";
            EXPECT_EQ(status.at("code"), "SUCCESS");
            EXPECT_EQ(status.at("updates"), 5);
            EXPECT_EQ(status.at("planner"), "rrtconnect");
        }
        else
        {
            EXPECT_EQ(status.at("request_id"), id + "-b");
            EXPECT_EQ(status.at("state"), "RUNNING");
        }
    }
    std::remove(out.c_str());
}

TEST(DdsMirrorSubscriber, PublishingWithoutReadersNeverFails)
{
    const MirrorOptions options = testOptions(4);
    DdsMirror mirror(options);
    std::mt19937 rng(3);
    const std::vector<std::vector<double>> path = randomPath(100, rng);
    const int plans = 50;
    const int updatesPerPlan = 20;
    for (int plan = 0; plan < plans; ++plan)
    {
        for (int i = 1; i <= updatesPerPlan; ++i)
        {
            UpdateRecord update;
            update.requestId = "noreader-" + std::to_string(plan);
            update.sequence = static_cast<std::uint32_t>(i);
            update.kind = i == updatesPerPlan ? UpdateKind::Final : UpdateKind::Improved;
            update.resultCode = "SUCCESS";
            update.cost = 100.0 / i;
            update.jointNames = kJoints;
            update.waypoints = path;
            update.timing = kTiming;
            mirror.publish(update);
        }
        StatusRecord status;
        status.requestId = "noreader-" + std::to_string(plan);
        status.state = PlanState::Succeeded;
        mirror.publishStatus(status);
    }
    EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();
    // One sample per update, one trajectory per plan's FINAL, one status per plan.
    EXPECT_EQ(mirror.samplesPublished(), static_cast<std::uint64_t>(plans * (updatesPerPlan + 2)));
    EXPECT_EQ(mirror.trajectoriesPublished(), static_cast<std::uint64_t>(plans));
}

#endif  // __has_include("gitstar/dds/DdsMirror.h")
