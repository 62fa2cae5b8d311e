// The DDS mirror through the real server: gitstar-server --dds plans over gRPC while `gitstar dds-echo` (the CLI,
// a separate process) subscribes like a robot controller. Every process pins Cyclone to loopback (the server
// with --dds-loopback, the echo through CYCLONEDDS_URI) and each test uses a domain of its own.
// Built only together with the DDS mirror; otherwise this file is empty.
#if __has_include("gitstar/dds/LoopbackConfig.h")
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/PlanStatus.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Reader.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/WaitSet.h"
#include "gitstar/planner/timing/RobotJointLimits.h"
#include "gitstar/planner/timing/StopAtWaypointsParameterization.h"
#include "gitstar/server/PlanMirrorBridge.h"
#include "service_test_support.h"
#include "trajectory_msgs/msg/JointTrajectory.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    /** A DDS domain per test and process, so that tests run in parallel never see each other's samples. */
    int testDomain(int salt)
    {
        return (static_cast<int>(getpid()) * 7 + salt) % 200 + 10;
    }

    /** Waits (up to 90 s, for a loaded machine) until the reader has matched a writer; whether it did. */
    bool waitForMatchedWriter(const dds::Reader &reader)
    {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
        while (reader.matchedWriters() <= 0 && std::chrono::steady_clock::now() < until)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return reader.matchedWriters() > 0;
    }

    std::vector<std::string> serverArguments(int domain)
    {
        return {"--dds",          "--dds-loopback", "--dds-domain", std::to_string(domain),
                "--dds-frame-id", "base_link",      "--workers",    "1"};
    }

    std::string scratchPath(const std::string &name)
    {
        return "/tmp/gitstar-dds-server-" + std::to_string(getpid()) + "-" + name;
    }

    /** `gitstar dds-echo --format json` on one topic, in its own process; its stderr goes to a log file. */
    class EchoProcess
    {
    public:
        EchoProcess(int domain, const std::string &topic, int count, const std::string &name)
            : logPath_(scratchPath(name + ".err")),
              process_(
                  {std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar", "dds-echo", "--domain", std::to_string(domain),
                   "--topic", topic, "--count", std::to_string(count), "--format", "json", "--timeout", "180"},
                  logPath_, {"CYCLONEDDS_URI=" + dds::loopbackConfig()})
        {
        }

        ~EchoProcess()
        {
            if (!::testing::Test::HasFailure())
            {
                std::remove(logPath_.c_str());
            }
        }

        /** Polls the echo's stderr for its "matched" line: a VOLATILE reader only gets what is written after. */
        bool waitUntilMatched(double seconds) const
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
            while (std::chrono::steady_clock::now() < until)
            {
                std::ifstream in(logPath_);
                const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                if (text.find("dds-echo: matched") != std::string::npos)
                {
                    return true;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            return false;
        }

        /** The next JSON sample, or null when none arrives in time. */
        nlohmann::json next(double seconds)
        {
            const std::string line = process_.readLine(seconds);
            return line.empty() ? nlohmann::json() : nlohmann::json::parse(line);
        }

        ChildProcess &process() { return process_; }
        const std::string &logPath() const { return logPath_; }

    private:
        std::string logPath_;
        ChildProcess process_;
    };

    std::vector<std::vector<double>> waypointsOf(const v1::PlanUpdate &update)
    {
        std::vector<std::vector<double>> waypoints;
        for (const auto &waypoint : update.path().waypoints())
        {
            waypoints.emplace_back(waypoint.positions().begin(), waypoint.positions().end());
        }
        return waypoints;
    }

    double scrapeCounter(const ServerProcess &server, const std::string &name)
    {
        const std::string text = runCommand("curl -s --max-time 10 http://" + server.metricsAddress() + "/metrics");
        const auto at = text.find("\n" + name + " ");
        return at == std::string::npos ? -1.0 : std::stod(text.substr(at + name.size() + 2));
    }

    /** An arm plan that succeeds quickly: RRT-Connect in the built-in cup scene. */
    v1::PlanRequest armRequest(const std::string &id)
    {
        v1::PlanRequest request = problemRequest("cup_placement", 0, 20.0, "rrtconnect");
        request.set_request_id(id);
        request.set_simplify(true);
        return request;
    }

    /** Plans copies of request until arrived(request id) says that the mirror's sample of one reached the
        subscriber. A reader that has matched the server's writer may still be unknown to that writer for a
        moment (discovery runs both ways), and samples written meanwhile never reach it; after one has arrived,
        every later one does. */
    template <typename Arrived>
    void warmUpUntilDelivered(ServerProcess &server, v1::PlanRequest request, Arrived arrived)
    {
        for (int attempt = 0; attempt < 10; ++attempt)
        {
            request.set_request_id("warm-up-" + std::to_string(attempt));
            std::vector<v1::PlanUpdate> ignored;
            ASSERT_TRUE(server.client().plan(request, ignored).ok());
            if (arrived(request.request_id()))
            {
                return;
            }
        }
        FAIL() << "no warm-up sample reached the subscriber";
    }

    /** Warm-up for a JSON echo: its trajectories carry no request id, so any sample will do. */
    void warmUpEcho(ServerProcess &server, EchoProcess &echo, const v1::PlanRequest &request)
    {
        warmUpUntilDelivered(server, request, [&](const std::string &) { return !echo.next(10.0).is_null(); });
    }

    /** Takes samples of type T from reader for up to seconds, until visit returns true; whether it did. */
    template <typename T, typename Visit>
    bool takeUntil(const dds::Participant &participant, const dds::Reader &reader, double seconds, Visit visit)
    {
        dds::WaitSet waitSet(participant);
        waitSet.attachDataAvailable(reader);
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < until)
        {
            waitSet.wait(std::chrono::milliseconds(100));
            const dds::LoanedSamples samples = reader.take();
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                if (samples.info(i).valid_data && visit(samples.sample<T>(i)))
                {
                    return true;
                }
            }
        }
        return false;
    }
}  // namespace

TEST(DdsServerMirror, CliSubscriberGetsEveryImprovementAndTheFinalAsTheGrpcStream)
{
    const int domain = testDomain(1);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    EchoProcess echo(domain, "gitstar/plan_updates", 0, "updates");
    ASSERT_TRUE(echo.waitUntilMatched(90.0)) << "no match; echo log " << echo.logPath();
    ASSERT_NO_FATAL_FAILURE(warmUpUntilDelivered(
        server, problemRequest("dividing_walls", 4, 0.2, "rrtconnect"),
        [&](const std::string &id)
        {
            for (nlohmann::json sample = echo.next(10.0); !sample.is_null(); sample = echo.next(10.0))
            {
                if (sample.at("request_id") == id && sample.at("kind") == "FINAL")
                {
                    return true;
                }
            }
            return false;
        }));

    // GIT* on DW-R4 improves several times within its budget; every improvement is streamed.
    v1::PlanRequest request = problemRequest("dividing_walls", 4, 1.5, "gitstar");
    request.set_request_id("dds-updates-" + std::to_string(getpid()));
    request.set_seed(7);
    std::vector<v1::PlanUpdate> streamed;
    const grpc::Status status = server.client().plan(request, streamed);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_GE(streamed.size(), 2u);
    ASSERT_EQ(streamed.back().kind(), v1::FINAL);
    ASSERT_EQ(streamed.back().code(), v1::SUCCESS);

    std::vector<nlohmann::json> mirrored;
    while (mirrored.empty() || mirrored.back().at("kind") != "FINAL")
    {
        nlohmann::json sample = echo.next(120.0);
        ASSERT_FALSE(sample.is_null()) << "the subscriber stopped after " << mirrored.size() << " samples";
        ASSERT_EQ(sample.at("request_id"), request.request_id());
        mirrored.push_back(std::move(sample));
    }
    // The mirror sees every update the planner thread sends; the gRPC stream may coalesce superseded
    // improvements for a slow reader (its sequence then has gaps), so compare by sequence number.
    ASSERT_EQ(mirrored.size(), static_cast<std::size_t>(streamed.back().sequence()));
    for (std::size_t i = 0; i < mirrored.size(); ++i)
    {
        EXPECT_EQ(mirrored[i].at("seq").get<std::uint64_t>(), i + 1) << "samples must arrive in stream order";
    }
    for (const v1::PlanUpdate &update : streamed)
    {
        const nlohmann::json &sample = mirrored.at(update.sequence() - 1);
        EXPECT_EQ(sample.at("kind"), v1::UpdateKind_Name(update.kind()));
        EXPECT_EQ(sample.at("cost").get<double>(), update.cost()) << "seq " << update.sequence();
        EXPECT_EQ(sample.at("elapsed").get<double>(), update.elapsed());
        EXPECT_EQ(sample.at("joint_names").get<std::vector<std::string>>(),
                  std::vector<std::string>(update.path().joint_names().begin(), update.path().joint_names().end()));
        EXPECT_EQ(sample.at("waypoints").get<std::vector<std::vector<double>>>(), waypointsOf(update))
            << "seq " << update.sequence();
    }
    EXPECT_EQ(mirrored.back().at("code"), "SUCCESS");
    EXPECT_EQ(scrapeCounter(server, "gitstar_dds_publish_errors_total"), 0.0);
}

TEST(DdsServerMirror, RosTypedReaderGetsTheFinalTrajectoryWithinTheScaledLimits)
{
    const int domain = testDomain(2);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    // The echo reads with the ROS 2 type name trajectory_msgs::msg::dds_::JointTrajectory_ and QoS (RELIABLE,
    // VOLATILE, KEEP_LAST 1), as a joint_trajectory_controller does.
    EchoProcess echo(domain, "rt/gitstar/joint_trajectory", 0, "trajectory");
    ASSERT_TRUE(echo.waitUntilMatched(90.0)) << "no match; echo log " << echo.logPath();
    ASSERT_NO_FATAL_FAILURE(warmUpEcho(server, echo, armRequest("")));

    const double velocityScaling = 0.3;
    v1::PlanRequest request = armRequest("dds-trajectory-" + std::to_string(getpid()));
    request.mutable_trajectory()->set_velocity_scaling(velocityScaling);
    request.mutable_trajectory()->set_acceleration_scaling(0.5);
    std::vector<v1::PlanUpdate> streamed;
    const grpc::Status status = server.client().plan(request, streamed);
    ASSERT_TRUE(status.ok()) << status.error_message();
    const v1::PlanUpdate &final = streamed.back();
    ASSERT_EQ(final.code(), v1::SUCCESS) << final.message();

    const nlohmann::json trajectory = echo.next(120.0);
    ASSERT_FALSE(trajectory.is_null()) << "no trajectory; echo log " << echo.logPath();
    EXPECT_EQ(trajectory.at("type"), "trajectory_msgs::msg::dds_::JointTrajectory_");
    EXPECT_EQ(trajectory.at("frame_id"), "base_link");
    const auto jointNames = trajectory.at("joint_names").get<std::vector<std::string>>();
    ASSERT_EQ(jointNames,
              std::vector<std::string>(final.path().joint_names().begin(), final.path().joint_names().end()));
    const auto waypoints = waypointsOf(final);
    const nlohmann::json &points = trajectory.at("points");
    ASSERT_GE(points.size(), waypoints.size());
    EXPECT_EQ(points.front().at("positions").get<std::vector<double>>(), waypoints.front());
    // Timing merges a waypoint within 1e-12 of the previous one into it (simplified paths can end with such a
    // repeat), so the last point may be that previous one.
    const auto last = points.back().at("positions").get<std::vector<double>>();
    ASSERT_EQ(last.size(), waypoints.back().size());
    for (std::size_t j = 0; j < last.size(); ++j)
    {
        EXPECT_NEAR(last[j], waypoints.back()[j], 1e-12) << "joint " << j;
    }

    const timing::JointLimitTable limits = server::builtinRobotLimits();
    std::int64_t previousNs = -1;
    std::vector<double> previous;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        const nlohmann::json &tfs = points[i].at("time_from_start");
        const std::int64_t ns = tfs.at("sec").get<std::int64_t>() * 1000000000 + tfs.at("nanosec").get<std::int64_t>();
        ASSERT_GT(ns, previousNs) << "time_from_start must strictly increase at point " << i;
        const auto positions = points[i].at("positions").get<std::vector<double>>();
        const auto velocities = points[i].at("velocities").get<std::vector<double>>();
        ASSERT_EQ(positions.size(), jointNames.size());
        for (std::size_t j = 0; j < jointNames.size(); ++j)
        {
            const double limit = limits.at(jointNames[j]).maxVelocity * velocityScaling;
            EXPECT_LE(std::abs(velocities[j]), limit * (1.0 + 1e-9)) << jointNames[j] << " at point " << i;
            if (i > 0)
            {
                // Between samples of one straight segment the average speed cannot beat the peak; 1 ns of
                // rounding in the stamps is the only slack.
                const double dt = static_cast<double>(ns - previousNs) * 1e-9;
                EXPECT_LE(std::abs(positions[j] - previous[j]) / dt, limit * (1.0 + 1e-6))
                    << jointNames[j] << " too fast between points " << i - 1 << " and " << i;
            }
        }
        previousNs = ns;
        previous = positions;
    }
    EXPECT_EQ(scrapeCounter(server, "gitstar_dds_publish_errors_total"), 0.0);
}

namespace
{
    /** The rest points of a stop-at-waypoints trajectory (every velocity 0) are the path's waypoints. */
    std::vector<std::vector<double>> restPoints(const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory)
    {
        std::vector<std::vector<double>> rest;
        for (std::uint32_t i = 0; i < trajectory.points._length; ++i)
        {
            const auto &point = trajectory.points._buffer[i];
            bool still = true;
            for (std::uint32_t j = 0; j < point.velocities._length; ++j)
            {
                still = still && point.velocities._buffer[j] == 0.0;
            }
            if (still)
            {
                rest.emplace_back(point.positions._buffer, point.positions._buffer + point.positions._length);
            }
        }
        return rest;
    }

    /** The path as timing sees it: a waypoint within 1e-12 of the previous one in every joint is merged. */
    std::vector<std::vector<double>> withoutRepeats(const std::vector<std::vector<double>> &path)
    {
        std::vector<std::vector<double>> kept;
        for (const auto &waypoint : path)
        {
            bool repeat = !kept.empty();
            for (std::size_t j = 0; repeat && j < waypoint.size(); ++j)
            {
                repeat = std::abs(waypoint[j] - kept.back()[j]) <= 1e-12;
            }
            if (!repeat)
            {
                kept.push_back(waypoint);
            }
        }
        return kept;
    }

    bool samePath(const std::vector<std::vector<double>> &a, const std::vector<std::vector<double>> &b)
    {
        if (a.size() != b.size())
        {
            return false;
        }
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            for (std::size_t j = 0; j < a[i].size(); ++j)
            {
                if (b[i].size() != a[i].size() || std::abs(a[i][j] - b[i][j]) > 1e-9)
                {
                    return false;
                }
            }
        }
        return true;
    }
}  // namespace

TEST(DdsServerMirror, ImprovementsGetTrajectoriesOnlyWhenTheRequestAsks)
{
    const int domain = testDomain(5);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    // A reader in this process with the ROS 2 type, but a deeper history than a controller's KEEP_LAST 1, so that
    // an improvement's trajectory is not replaced by the FINAL's before this test takes it.
    setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    const dds::Participant participant(static_cast<std::uint32_t>(domain));
    const dds::Topic topic(participant, trajectory_msgs_msg_dds__JointTrajectory__desc, "rt/gitstar/joint_trajectory");
    dds::Qos qos = dds::qos::rosTrajectoryReader();
    qos.keepLast(32);
    const dds::Reader reader(participant, topic, qos);
    ASSERT_TRUE(waitForMatchedWriter(reader)) << "the server's writer never matched this reader";
    ASSERT_NO_FATAL_FAILURE(warmUpUntilDelivered(server, armRequest(""),
                                                 [&](const std::string &)
                                                 {
                                                     return takeUntil<trajectory_msgs_msg_dds__JointTrajectory_>(
                                                         participant, reader, 10.0, [](const auto &) { return true; });
                                                 }));

    // Plan A does not ask for improvements, plan B does: expected, in order, A's FINAL, B's IMPROVED, B's FINAL.
    std::vector<std::vector<std::vector<double>>> expected;
    for (const bool improvements : {false, true})
    {
        v1::PlanRequest request = armRequest(std::string("dds-improvements-") + (improvements ? "on" : "off"));
        request.set_seed(improvements ? 11 : 5);
        request.mutable_trajectory()->set_publish_improvements(improvements);
        std::vector<v1::PlanUpdate> streamed;
        ASSERT_TRUE(server.client().plan(request, streamed).ok());
        ASSERT_EQ(streamed.back().code(), v1::SUCCESS) << streamed.back().message();
        // Only a path with the full set of updates tells the two modes apart; gRPC coalescing would hide some.
        ASSERT_EQ(streamed.size(), static_cast<std::size_t>(streamed.back().sequence()));
        for (const v1::PlanUpdate &update : streamed)
        {
            if (improvements || update.kind() == v1::FINAL)
            {
                expected.push_back(withoutRepeats(waypointsOf(update)));
            }
        }
    }
    ASSERT_GE(expected.size(), 3u);

    std::vector<std::vector<std::vector<double>>> received;
    dds::WaitSet waitSet(participant);
    waitSet.attachDataAvailable(reader);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (received.size() < expected.size() && std::chrono::steady_clock::now() < until)
    {
        waitSet.wait(std::chrono::milliseconds(100));
        const dds::LoanedSamples samples = reader.take();
        for (std::size_t i = 0; i < samples.size(); ++i)
        {
            if (samples.info(i).valid_data)
            {
                received.push_back(restPoints(samples.sample<trajectory_msgs_msg_dds__JointTrajectory_>(i)));
            }
        }
    }
    ASSERT_EQ(received.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        EXPECT_TRUE(samePath(received[i], expected[i]))
            << "trajectory " << i << " stops at " << received[i].size() << " points, expected the "
            << expected[i].size() << " waypoints of update " << i << " (A final, then B's updates)";
    }
}

namespace
{
    /** What a trajectory sample shows of how it was timed. */
    struct TimedSample
    {
        std::vector<std::string> jointNames;
        std::vector<std::vector<double>> rest;
        double seconds;
    };

    /** Takes count trajectories (every one this reader has) within seconds; fewer when they do not come. */
    std::vector<TimedSample> takeTrajectories(const dds::Participant &participant, const dds::Reader &reader,
                                              std::size_t count, double seconds)
    {
        std::vector<TimedSample> taken;
        dds::WaitSet waitSet(participant);
        waitSet.attachDataAvailable(reader);
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (taken.size() < count && std::chrono::steady_clock::now() < until)
        {
            waitSet.wait(std::chrono::milliseconds(100));
            const dds::LoanedSamples samples = reader.take();
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                if (!samples.info(i).valid_data)
                {
                    continue;
                }
                const auto &trajectory = samples.sample<trajectory_msgs_msg_dds__JointTrajectory_>(i);
                TimedSample sample;
                for (std::uint32_t j = 0; j < trajectory.joint_names._length; ++j)
                {
                    sample.jointNames.emplace_back(trajectory.joint_names._buffer[j]);
                }
                sample.rest = restPoints(trajectory);
                const auto &end = trajectory.points._buffer[trajectory.points._length - 1].time_from_start;
                sample.seconds = static_cast<double>(end.sec) + 1e-9 * static_cast<double>(end.nanosec);
                taken.push_back(std::move(sample));
            }
        }
        return taken;
    }

    /** How long the server's timing takes for this trajectory's path at these scaling factors. */
    double secondsAt(const TimedSample &sample, double velocityScaling, double accelerationScaling)
    {
        const timing::JointLimitTable table = server::builtinRobotLimits();
        timing::JointLimits limits;
        for (const std::string &name : sample.jointNames)
        {
            limits.maxVelocity.push_back(table.at(name).maxVelocity);
            limits.maxAcceleration.push_back(table.at(name).maxAcceleration);
        }
        return timing::StopAtWaypointsParameterization()
            .compute(sample.rest, limits, {velocityScaling, accelerationScaling})
            .timeFromStart.back();
    }

    /** The last JSON line of a client's output that is a FINAL update, or null. */
    nlohmann::json finalLine(const std::string &output)
    {
        std::istringstream lines(output);
        nlohmann::json final;
        for (std::string line; std::getline(lines, line);)
        {
            const nlohmann::json parsed = nlohmann::json::parse(line, nullptr, false);
            if (!parsed.is_discarded() && parsed.is_object() && parsed.value("kind", "") == "FINAL")
            {
                final = parsed;
            }
        }
        return final;
    }
}  // namespace

TEST(DdsServerMirror, ClientTrajectoryFlagsReachTheServer)
{
    const int domain = testDomain(12);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    const dds::Participant participant(static_cast<std::uint32_t>(domain));
    const dds::Topic topic(participant, trajectory_msgs_msg_dds__JointTrajectory__desc, "rt/gitstar/joint_trajectory");
    dds::Qos qos = dds::qos::rosTrajectoryReader();
    qos.keepLast(32);  // every improvement's trajectory, not only the latest
    const dds::Reader reader(participant, topic, qos);
    ASSERT_TRUE(waitForMatchedWriter(reader)) << "the server's writer never matched this reader";
    ASSERT_NO_FATAL_FAILURE(warmUpUntilDelivered(server, armRequest(""),
                                                 [&](const std::string &)
                                                 { return !takeTrajectories(participant, reader, 1, 10.0).empty(); }));

    const std::string cli = std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar --server " + server.address() +
                            " plan --problem cup_placement --planner rrtconnect --time 20 --simplify --format json";

    // Half the velocity and a quarter of the acceleration make every rest-to-rest segment, trapezoid or
    // triangle, exactly twice as long: the whole trajectory takes twice the unscaled time of the same path.
    const std::string scaled = runCommand(
        cli + " --request-id dds-cli-scaled --velocity-scaling 0.5 --acceleration-scaling 0.25; echo exit=$?");
    ASSERT_NE(scaled.find("exit=0"), std::string::npos) << scaled;
    std::vector<TimedSample> taken = takeTrajectories(participant, reader, 1, 60.0);
    ASSERT_EQ(taken.size(), 1u) << "the FINAL's trajectory only: --publish-improvements was not given";
    EXPECT_NEAR(taken[0].seconds, secondsAt(taken[0], 0.5, 0.25), 1e-6);
    EXPECT_NEAR(taken[0].seconds / secondsAt(taken[0], 1.0, 1.0), 2.0, 1e-6);

    // --publish-improvements: one trajectory per update the server sent (the gRPC stream may coalesce some, the
    // mirror sees them all), each at full speed.
    const std::string improvements =
        runCommand(cli + " --request-id dds-cli-improvements --publish-improvements; echo exit=$?");
    ASSERT_NE(improvements.find("exit=0"), std::string::npos) << improvements;
    const nlohmann::json final = finalLine(improvements);
    ASSERT_FALSE(final.is_null()) << improvements;
    const std::size_t updates = final.at("seq").get<std::size_t>();
    ASSERT_GE(updates, 2u) << "a plan with an improvement before its FINAL tells the flag apart";
    taken = takeTrajectories(participant, reader, updates, 60.0);
    ASSERT_EQ(taken.size(), updates);
    for (const TimedSample &sample : taken)
    {
        EXPECT_NEAR(sample.seconds, secondsAt(sample, 1.0, 1.0), 1e-6) << "unset scaling is 1.0";
    }

    // Out of (0, 1]: refused by the client before anything is sent, naming the flag.
    for (const std::string bad : {" --velocity-scaling 1.5", " --acceleration-scaling 0", " --velocity-scaling -0.2"})
    {
        const std::string refused = runCommand(cli + bad + " 2>&1; echo exit=$?");
        EXPECT_NE(refused.find("exit=2"), std::string::npos) << bad << ": " << refused;
        EXPECT_NE(refused.find("error: " + bad.substr(1, bad.find(' ', 1) - 1) + ": "), std::string::npos) << refused;
        EXPECT_NE(refused.find("is not in (0, 1]"), std::string::npos) << refused;
    }

    // The Python example client takes the same flags.
    const std::string pythonDir = std::string(GITSTAR_BINARY_DIR) + "/python";
    if (access("/usr/bin/python3", X_OK) == 0 && access((pythonDir + "/gitstar_client.py").c_str(), R_OK) == 0)
    {
        const std::string python = "PYTHONPATH=" + pythonDir + " timeout 120 /usr/bin/python3 " + pythonDir +
                                   "/gitstar_client.py --server " + server.address() +
                                   " --problem cup_placement --dim 0 --planner rrtconnect --time 20 --json";
        const std::string output =
            runCommand(python +
                       " --request-id dds-python-scaled --velocity-scaling 0.5 --acceleration-scaling 0.25"
                       "; echo exit=$?");
        ASSERT_NE(output.find("exit=0"), std::string::npos) << output;
        taken = takeTrajectories(participant, reader, 1, 60.0);
        ASSERT_EQ(taken.size(), 1u);
        EXPECT_NEAR(taken[0].seconds / secondsAt(taken[0], 1.0, 1.0), 2.0, 1e-6);
        const std::string refused = runCommand(python + " --acceleration-scaling 1.5 2>&1; echo exit=$?");
        EXPECT_NE(refused.find("exit=2"), std::string::npos) << refused;
        EXPECT_NE(refused.find("--acceleration-scaling: 1.5 is not in (0, 1]"), std::string::npos) << refused;
    }
    else
    {
        std::cerr << "no /usr/bin/python3 or no generated Python client in " << pythonDir << "; its part skipped\n";
    }
}

TEST(DdsServerMirror, JointLimitsFileTightensTheTrajectory)
{
    const int domain = testDomain(6);
    const std::string limitsPath = scratchPath("joint_limits.yaml");
    const double tightVelocity = 0.4;
    {
        std::ofstream out(limitsPath);
        out << "joint_limits:\n";
        for (int j = 1; j <= 7; ++j)
        {
            out << "  panda_joint" << j << ": {has_velocity_limits: true, max_velocity: " << tightVelocity << "}\n";
        }
    }
    std::vector<std::string> arguments = serverArguments(domain);
    arguments.insert(arguments.end(), {"--dds-joint-limits", limitsPath});
    ServerProcess server(arguments);
    ASSERT_TRUE(server.started());
    EchoProcess echo(domain, "rt/gitstar/joint_trajectory", 0, "tight");
    ASSERT_TRUE(echo.waitUntilMatched(90.0)) << "no match; echo log " << echo.logPath();
    ASSERT_NO_FATAL_FAILURE(warmUpEcho(server, echo, armRequest("")));

    std::vector<v1::PlanUpdate> streamed;
    ASSERT_TRUE(server.client().plan(armRequest("dds-tight-" + std::to_string(getpid())), streamed).ok());
    ASSERT_EQ(streamed.back().code(), v1::SUCCESS) << streamed.back().message();
    const nlohmann::json trajectory = echo.next(120.0);
    ASSERT_FALSE(trajectory.is_null()) << "no trajectory; echo log " << echo.logPath();
    double fastest = 0.0;
    for (const nlohmann::json &point : trajectory.at("points"))
    {
        for (const double v : point.at("velocities").get<std::vector<double>>())
        {
            fastest = std::max(fastest, std::abs(v));
        }
    }
    EXPECT_LE(fastest, tightVelocity * (1.0 + 1e-9)) << "the file's limit, not the URDF's 2.175 rad/s";
    EXPECT_GT(fastest, 0.0);
    std::remove(limitsPath.c_str());
}

TEST(DdsServerMirror, UrdfRobotsAreTimedWithTheirUrdfVelocitiesAndTheFilesAccelerations)
{
    // Two revolute joints about z, links along x; the URDF allows 1 rad/s for both.
    const std::string urdf = R"(<?xml version="1.0"?>
<robot name="planar_arm">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.04 0.04"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.04 0.04"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/></joint>
</robot>)";
    const std::string limitsPath = scratchPath("urdf_limits.yaml");
    {
        std::ofstream out(limitsPath);
        out << "joint_limits:\n"
            << "  shoulder: {has_acceleration_limits: true, max_acceleration: 2.0}\n"
            << "  elbow: {has_velocity_limits: true, max_velocity: 0.6, has_acceleration_limits: true, "
               "max_acceleration: 2.0}\n";
    }
    const int domain = testDomain(8);
    std::vector<std::string> arguments = serverArguments(domain);
    arguments.insert(arguments.end(), {"--dds-joint-limits", limitsPath});
    ServerProcess server(arguments);
    ASSERT_TRUE(server.started());
    EchoProcess echo(domain, "rt/gitstar/joint_trajectory", 0, "urdf");
    ASSERT_TRUE(echo.waitUntilMatched(90.0)) << "no match; echo log " << echo.logPath();

    v1::PlanRequest request;
    request.set_request_id("dds-urdf-" + std::to_string(getpid()));
    request.mutable_scene()->set_name("empty");
    request.mutable_robot()->set_urdf(urdf);
    request.mutable_start_state()->add_positions(0.0);
    request.mutable_start_state()->add_positions(0.0);
    auto *goal = request.add_goals()->mutable_joint_configuration();
    goal->add_positions(1.5);
    goal->add_positions(-1.0);
    request.set_allowed_planning_time(5.0);
    request.set_planner_id("rrtconnect");
    ASSERT_NO_FATAL_FAILURE(warmUpEcho(server, echo, request));
    std::vector<v1::PlanUpdate> streamed;
    const grpc::Status status = server.client().plan(request, streamed);
    ASSERT_TRUE(status.ok()) << status.error_message();
    ASSERT_EQ(streamed.back().code(), v1::SUCCESS) << streamed.back().message();

    const nlohmann::json trajectory = echo.next(120.0);
    ASSERT_FALSE(trajectory.is_null()) << "no trajectory; echo log " << echo.logPath();
    EXPECT_EQ(trajectory.at("joint_names").get<std::vector<std::string>>(),
              (std::vector<std::string>{"shoulder", "elbow"}));
    const double limits[2] = {1.0, 0.6};
    double fastest[2] = {0.0, 0.0};
    for (const nlohmann::json &point : trajectory.at("points"))
    {
        const auto velocities = point.at("velocities").get<std::vector<double>>();
        ASSERT_EQ(velocities.size(), 2u);
        for (int j = 0; j < 2; ++j)
        {
            fastest[j] = std::max(fastest[j], std::abs(velocities[j]));
            EXPECT_LE(std::abs(velocities[j]), limits[j] * (1.0 + 1e-9)) << "joint " << j;
        }
    }
    EXPECT_GT(fastest[0] + fastest[1], 0.0);
    const auto end = trajectory.at("points").back().at("positions").get<std::vector<double>>();
    ASSERT_EQ(end.size(), 2u);
    EXPECT_NEAR(end[0], 1.5, 1e-12);
    EXPECT_NEAR(end[1], -1.0, 1e-12);
    std::remove(limitsPath.c_str());
}

TEST(DdsServerMirror, MalformedJointLimitsFileStopsTheServerWithAClearError)
{
    const std::string limitsPath = scratchPath("bad_limits.yaml");
    {
        std::ofstream out(limitsPath);
        out << "joint_limits:\n  panda_joint3: {has_velocity_limits: true, max_velocity: -1}\n";
    }
    const std::string logPath = scratchPath("bad_limits.log");
    std::vector<std::string> argv{std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-server", "--listen", "127.0.0.1:0",
                                  "--metrics-listen", "off"};
    const std::vector<std::string> dds = serverArguments(testDomain(7));
    argv.insert(argv.end(), dds.begin(), dds.end());
    argv.insert(argv.end(), {"--dds-joint-limits", limitsPath});
    ChildProcess process(argv, logPath);
    EXPECT_EQ(process.wait(60.0), 2);
    std::ifstream in(logPath);
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(log.find("--dds-joint-limits"), std::string::npos) << log;
    EXPECT_NE(log.find("panda_joint3"), std::string::npos) << log;
    std::remove(limitsPath.c_str());
    std::remove(logPath.c_str());
}

TEST(DdsServerMirror, StatusShowsAPlanRunningBeforeItsFirstSolution)
{
    const int domain = testDomain(9);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    // A deeper history than the controllers' KEEP_LAST 1, so that the test sees every state, not only the latest.
    setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    const dds::Participant participant(static_cast<std::uint32_t>(domain));
    const dds::Topic topic(participant, gitstar_dds_PlanStatus_desc, "gitstar/plan_status");
    dds::Qos qos = dds::qos::planStatusReader();
    qos.keepLast(1000);  // every update of a 2 s RRT* plan, taken only after it ended
    const dds::Reader reader(participant, topic, qos);
    ASSERT_TRUE(waitForMatchedWriter(reader)) << "the server's writer never matched this reader";
    ASSERT_NO_FATAL_FAILURE(warmUpUntilDelivered(server, problemRequest("dividing_walls", 4, 0.2, "rrtconnect"),
                                                 [&](const std::string &id)
                                                 {
                                                     return takeUntil<gitstar_dds_PlanStatus>(
                                                         participant, reader, 10.0,
                                                         [&](const gitstar_dds_PlanStatus &status) {
                                                             return id == status.request_id &&
                                                                    status.state == gitstar_dds_PLAN_STATE_SUCCEEDED;
                                                         });
                                                 }));

    v1::PlanRequest request = problemRequest("dividing_walls", 4, 2.0, "rrtstar");
    request.set_request_id("dds-running-" + std::to_string(getpid()));
    std::vector<v1::PlanUpdate> streamed;
    ASSERT_TRUE(server.client().plan(request, streamed).ok());
    ASSERT_EQ(streamed.back().code(), v1::SUCCESS);

    struct State
    {
        int state;
        std::uint32_t updates;
        std::string planner;
    };
    std::vector<State> seen;
    dds::WaitSet waitSet(participant);
    waitSet.attachDataAvailable(reader);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while ((seen.empty() || seen.back().state != gitstar_dds_PLAN_STATE_SUCCEEDED) &&
           std::chrono::steady_clock::now() < until)
    {
        waitSet.wait(std::chrono::milliseconds(100));
        const dds::LoanedSamples samples = reader.take();
        for (std::size_t i = 0; i < samples.size(); ++i)
        {
            if (samples.info(i).valid_data)
            {
                const auto &status = samples.sample<gitstar_dds_PlanStatus>(i);
                if (std::string(status.request_id) != request.request_id())
                {
                    continue;  // a warm-up's
                }
                seen.push_back({static_cast<int>(status.state), status.updates, status.planner});
            }
        }
    }
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen[0].state, gitstar_dds_PLAN_STATE_QUEUED) << "admitted to the worker queue";
    EXPECT_EQ(seen[0].updates, 0u);
    EXPECT_EQ(seen[0].planner, "rrtstar");
    EXPECT_EQ(seen[1].state, gitstar_dds_PLAN_STATE_RUNNING);
    EXPECT_EQ(seen[1].updates, 0u) << "the worker's start comes before any solution";
    EXPECT_EQ(seen[1].planner, "rrtstar");
    EXPECT_EQ(seen.back().state, gitstar_dds_PLAN_STATE_SUCCEEDED);
    EXPECT_EQ(seen.back().updates, streamed.back().sequence());
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(streamed.back().sequence()) + 2)
        << "one per update, plus the queueing and the start";
}

namespace
{
    /** A plan streaming on a thread of its own, which the test cancels as a client would (TryCancel). */
    class BackgroundPlan
    {
    public:
        BackgroundPlan(const std::shared_ptr<grpc::Channel> &channel, const v1::PlanRequest &request,
                       double deadlineSeconds)
            : stub_(v1::PlanningService::NewStub(channel))
        {
            context_.set_deadline(std::chrono::system_clock::now() +
                                  std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                      std::chrono::duration<double>(deadlineSeconds)));
            thread_ = std::thread(
                [this, request]
                {
                    auto reader = stub_->Plan(&context_, request);
                    v1::PlanUpdate update;
                    while (reader->Read(&update))
                    {
                        ++updates_;
                    }
                    status_ = reader->Finish();
                });
        }

        ~BackgroundPlan()
        {
            context_.TryCancel();
            if (thread_.joinable())
            {
                thread_.join();
            }
        }

        BackgroundPlan(const BackgroundPlan &) = delete;
        BackgroundPlan &operator=(const BackgroundPlan &) = delete;

        int updates() const { return updates_.load(); }
        void cancel() { context_.TryCancel(); }

        /** Waits for the call to end and returns its gRPC status. */
        grpc::Status finish()
        {
            thread_.join();
            return status_;
        }

    private:
        std::unique_ptr<v1::PlanningService::Stub> stub_;
        grpc::ClientContext context_;
        std::atomic<int> updates_{0};
        grpc::Status status_;
        std::thread thread_;
    };

    struct SeenStatus
    {
        int state;
        std::string code;
        std::uint32_t updates;
        std::string planner;
    };
}  // namespace

TEST(DdsServerMirror, QueuedPlansAreQueuedOnStatusAndOnesThatNeverRunEndCancelled)
{
    const int domain = testDomain(11);
    ServerProcess server(serverArguments(domain));  // one worker
    ASSERT_TRUE(server.started());
    const std::string tag = std::to_string(getpid());

    // The long plan occupies the only worker until the test cancels it.
    v1::PlanRequest longRequest = problemRequest("dividing_walls", 4, 55.0, "rrtstar");
    longRequest.set_request_id("dds-long-" + tag);
    BackgroundPlan longPlan(server.client().channel(), longRequest, 300.0);
    const auto runningUntil = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (longPlan.updates() == 0 && std::chrono::steady_clock::now() < runningUntil)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_GT(longPlan.updates(), 0) << "the long plan never started";

    // Three plans wait behind it. The budget counts from receipt (the server allows 60 s at most), so the one
    // that is to run gets plenty.
    v1::PlanRequest runRequest = problemRequest("dividing_walls", 4, 55.0, "rrtconnect");
    runRequest.set_request_id("dds-queued-run-" + tag);
    v1::PlanRequest cancelRequest = problemRequest("dividing_walls", 4, 55.0, "rrtconnect");
    cancelRequest.set_request_id("dds-queued-cancel-" + tag);
    v1::PlanRequest expireRequest = problemRequest("dividing_walls", 4, 55.0, "rrtconnect");
    expireRequest.set_request_id("dds-queued-expire-" + tag);
    BackgroundPlan runPlan(server.client().channel(), runRequest, 300.0);
    BackgroundPlan cancelPlan(server.client().channel(), cancelRequest, 300.0);
    // Its client deadline passes while it waits: gRPC cancels the call, and the server withdraws the plan.
    BackgroundPlan expirePlan(server.client().channel(), expireRequest, 15.0);

    // A status reader that joins only now, in this process (the server is another): TRANSIENT_LOCAL hands it
    // the latest state of each plan, so it needs no warm-up. A deep history keeps every later state.
    setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    const dds::Participant participant(static_cast<std::uint32_t>(domain));
    const dds::Topic topic(participant, gitstar_dds_PlanStatus_desc, "gitstar/plan_status");
    dds::Qos qos = dds::qos::planStatusReader();
    qos.keepLast(64);
    const dds::Reader reader(participant, topic, qos);
    std::map<std::string, std::vector<SeenStatus>> seen;
    auto lastState = [&](const std::string &id) { return seen[id].empty() ? -1 : seen[id].back().state; };
    dds::WaitSet waitSet(participant);
    waitSet.attachDataAvailable(reader);
    // Records every status taken (all plans' alike) until the plan id reaches state; whether it did in time.
    auto takeUntilState = [&](const std::string &id, int state, double seconds)
    {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (lastState(id) != state && std::chrono::steady_clock::now() < until)
        {
            waitSet.wait(std::chrono::milliseconds(100));
            const dds::LoanedSamples samples = reader.take();
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                if (samples.info(i).valid_data)
                {
                    const auto &status = samples.sample<gitstar_dds_PlanStatus>(i);
                    seen[status.request_id].push_back(
                        {static_cast<int>(status.state), status.result_code, status.updates, status.planner});
                }
            }
        }
        return lastState(id) == state;
    };

    ASSERT_TRUE(takeUntilState(runRequest.request_id(), gitstar_dds_PLAN_STATE_QUEUED, 60.0))
        << "the late joiner never saw the waiting plan as QUEUED";
    ASSERT_TRUE(takeUntilState(cancelRequest.request_id(), gitstar_dds_PLAN_STATE_QUEUED, 60.0));
    ASSERT_TRUE(takeUntilState(expireRequest.request_id(), gitstar_dds_PLAN_STATE_QUEUED, 10.0))
        << "seen before its deadline passes";
    ASSERT_TRUE(takeUntilState(longRequest.request_id(), gitstar_dds_PLAN_STATE_RUNNING, 60.0))
        << "the long plan runs meanwhile";

    // Cancelled while queued: it never runs, and the status says so.
    cancelPlan.cancel();
    EXPECT_EQ(cancelPlan.finish().error_code(), grpc::StatusCode::CANCELLED);
    ASSERT_TRUE(takeUntilState(cancelRequest.request_id(), gitstar_dds_PLAN_STATE_CANCELLED, 60.0))
        << "a plan cancelled in the queue must not stay QUEUED on plan_status";
    // Expired while queued: the same.
    EXPECT_EQ(expirePlan.finish().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
    ASSERT_TRUE(takeUntilState(expireRequest.request_id(), gitstar_dds_PLAN_STATE_CANCELLED, 60.0))
        << "a plan whose deadline passed in the queue must not stay QUEUED on plan_status";
    EXPECT_EQ(lastState(runRequest.request_id()), gitstar_dds_PLAN_STATE_QUEUED) << "still waiting";

    // Free the worker: the waiting plan runs and succeeds.
    longPlan.cancel();
    ASSERT_TRUE(takeUntilState(runRequest.request_id(), gitstar_dds_PLAN_STATE_SUCCEEDED, 120.0));
    EXPECT_TRUE(runPlan.finish().ok());
    EXPECT_EQ(longPlan.finish().error_code(), grpc::StatusCode::CANCELLED);
    EXPECT_TRUE(takeUntilState(longRequest.request_id(), gitstar_dds_PLAN_STATE_CANCELLED, 60.0));

    // The waiting plan: QUEUED (what the late joiner got first), then RUNNING, then SUCCEEDED, never backwards.
    const std::vector<SeenStatus> &run = seen[runRequest.request_id()];
    ASSERT_GE(run.size(), 3u);
    EXPECT_EQ(run.front().state, gitstar_dds_PLAN_STATE_QUEUED);
    EXPECT_EQ(run.front().updates, 0u);
    EXPECT_EQ(run.front().planner, "rrtconnect");
    EXPECT_EQ(run[1].state, gitstar_dds_PLAN_STATE_RUNNING);
    EXPECT_EQ(run[1].updates, 0u) << "RUNNING when the worker takes it, before any solution";
    EXPECT_EQ(run.back().state, gitstar_dds_PLAN_STATE_SUCCEEDED);
    EXPECT_EQ(run.back().code, "SUCCESS");
    for (std::size_t i = 1; i < run.size(); ++i)
    {
        EXPECT_LE(run[i - 1].state, run[i].state) << "status " << i << " went back";
    }
    for (const std::string &id : {cancelRequest.request_id(), expireRequest.request_id()})
    {
        const std::vector<SeenStatus> &never = seen[id];
        ASSERT_EQ(never.size(), 2u) << id << ": QUEUED then CANCELLED, nothing in between";
        EXPECT_EQ(never[0].state, gitstar_dds_PLAN_STATE_QUEUED) << id;
        EXPECT_EQ(never[1].state, gitstar_dds_PLAN_STATE_CANCELLED) << id;
        EXPECT_EQ(never[1].code, "CANCELLED") << id;
        EXPECT_EQ(never[1].updates, 0u) << id;
        EXPECT_EQ(never[1].planner, "rrtconnect") << id;
    }
}

TEST(DdsServerMirror, LateJoiningStatusReaderGetsTheLatestStatus)
{
    const int domain = testDomain(3);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    v1::PlanRequest request = problemRequest("dividing_walls", 4, 0.5, "rrtconnect");
    request.set_request_id("dds-status-" + std::to_string(getpid()));
    std::vector<v1::PlanUpdate> streamed;
    ASSERT_TRUE(server.client().plan(request, streamed).ok());
    const v1::PlanUpdate &final = streamed.back();
    ASSERT_EQ(final.kind(), v1::FINAL);

    // The subscriber starts only after the plan has ended; TRANSIENT_LOCAL keeps the latest status for it.
    EchoProcess echo(domain, "gitstar/plan_status", 1, "status");
    const nlohmann::json status = echo.next(120.0);
    ASSERT_FALSE(status.is_null()) << "the late joiner got no status; echo log " << echo.logPath();
    EXPECT_EQ(status.at("request_id"), request.request_id());
    EXPECT_EQ(status.at("state"), final.code() == v1::SUCCESS ? "SUCCEEDED" : "FAILED") << "only the latest state";
    EXPECT_EQ(status.at("code"), v1::ResultCode_Name(final.code()));
    EXPECT_EQ(status.at("updates").get<std::uint64_t>(), final.sequence());
    EXPECT_EQ(status.at("planner"), final.planner_id());
    EXPECT_EQ(echo.process().wait(30.0), 0);
}

TEST(DdsServerMirror, LoadToolTakesEveryUpdateThroughAWaitSetOrAListener)
{
    const int domain = testDomain(13);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    // A functional check of both ways of taking samples, not a measurement: two short plans each, and every
    // update of the gRPC stream must be found on DDS (the tool exits 2 when one is missing).
    for (const std::string mode : {"", " --listener"})
    {
        const std::string output =
            runCommand(std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-load-dds --server " + server.address() +
                       " --loopback --domain " + std::to_string(domain) + " --requests 2 --time 0.2 --planner rrtstar" +
                       mode + " latency 2>&1; echo exit=$?");
        EXPECT_NE(output.find("exit=0"), std::string::npos) << mode << ": " << output;
        EXPECT_NE(output.find(mode.empty() ? "taken by a wait set; 0 updates never seen"
                                           : "taken by a listener; 0 updates never seen"),
                  std::string::npos)
            << output;
    }
}

TEST(DdsServerMirror, PlanningWithoutAnyReaderIsUnaffected)
{
    const int domain = testDomain(4);
    ServerProcess server(serverArguments(domain));
    ASSERT_TRUE(server.started());
    for (int i = 0; i < 3; ++i)
    {
        v1::PlanRequest request = i == 0 ? armRequest("dds-noreader-arm") : problemRequest("dividing_walls", 4, 0.3);
        if (i != 0)
        {
            request.set_request_id("dds-noreader-" + std::to_string(i));
        }
        request.mutable_trajectory()->set_publish_improvements(true);
        std::vector<v1::PlanUpdate> streamed;
        const grpc::Status status = server.client().plan(request, streamed);
        ASSERT_TRUE(status.ok()) << status.error_message();
        ASSERT_FALSE(streamed.empty());
        EXPECT_EQ(streamed.back().kind(), v1::FINAL);
        EXPECT_EQ(streamed.back().code(), v1::SUCCESS) << request.request_id() << ": " << streamed.back().message();
    }
    EXPECT_EQ(scrapeCounter(server, "gitstar_dds_publish_errors_total"), 0.0);

    // A bad scaling factor is the request's fault, refused before any planning or publishing.
    v1::PlanRequest bad = armRequest("dds-bad-scaling");
    bad.mutable_trajectory()->set_velocity_scaling(1.5);
    std::vector<v1::PlanUpdate> none;
    const grpc::Status refused = server.client().plan(bad, none);
    EXPECT_EQ(refused.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(refused.error_message().rfind("trajectory.velocity_scaling", 0), 0u) << refused.error_message();
}

#endif  // __has_include("gitstar/dds/LoopbackConfig.h")
