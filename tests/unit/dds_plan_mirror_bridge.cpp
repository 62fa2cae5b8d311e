// PlanMirrorBridge: what the server hands the DDS mirror for each gRPC update, and how it treats a mirror that
// fails at run time (counted in gitstar_dds_publish_errors_total, logged, never thrown). The mirror is injected:
// a recording fake that fails on demand stands in for Cyclone.
// Built only together with the DDS mirror; otherwise this file is empty.
#if __has_include("gitstar/dds/PlanMirror.h")
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <prometheus/metric_family.h>

#include "gitstar/server/PlanMirrorBridge.h"

using namespace gitstar;
using namespace gitstar::server;

namespace
{
    /** Remembers every record; each call reports failuresPerCall failed samples. */
    class RecordingMirror : public dds::PlanMirror
    {
    public:
        std::uint32_t publish(const dds::UpdateRecord &update) noexcept override
        {
            updates.push_back(update);
            return failuresPerCall;
        }

        std::uint32_t publishStatus(const dds::StatusRecord &status) noexcept override
        {
            statuses.push_back(status);
            return failuresPerCall;
        }

        std::string lastError() const override { return failuresPerCall != 0 ? "write: Timeout" : ""; }

        std::uint32_t failuresPerCall{0};
        std::vector<dds::UpdateRecord> updates;
        std::vector<dds::StatusRecord> statuses;
    };

    Metrics makeMetrics()
    {
        return Metrics([] { return CacheStatistics{}; });
    }

    const std::vector<std::string> kArmJoints{"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                              "panda_joint5", "panda_joint6", "panda_joint7"};

    v1::PlanUpdate makeUpdate(v1::UpdateKind kind, v1::ResultCode code, const std::vector<std::string> &joints)
    {
        v1::PlanUpdate update;
        update.set_request_id("r-1");
        update.set_sequence(kind == v1::FINAL ? 3 : 2);
        update.set_kind(kind);
        update.set_code(code);
        update.set_cost(1.25);
        update.set_elapsed(0.5);
        update.set_planner_id("gitstar");
        for (const auto &name : joints)
        {
            update.mutable_path()->add_joint_names(name);
        }
        for (int i = 0; i < 3; ++i)
        {
            auto *waypoint = update.mutable_path()->add_waypoints();
            for (std::size_t j = 0; j < joints.size(); ++j)
            {
                waypoint->add_positions(0.1 * i + 0.01 * static_cast<double>(j));
            }
        }
        return update;
    }

    PlanJob makeJob(double velocityScaling, double accelerationScaling, bool improvements)
    {
        PlanJob job;
        job.request.set_request_id("r-1");
        job.request.mutable_trajectory()->set_velocity_scaling(velocityScaling);
        job.request.mutable_trajectory()->set_acceleration_scaling(accelerationScaling);
        job.request.mutable_trajectory()->set_publish_improvements(improvements);
        return job;
    }

    double scrapedCounter(const Metrics &metrics, const std::string &name)
    {
        for (const auto &weak : metrics.collectables())
        {
            if (const auto collectable = weak.lock())
            {
                for (const auto &family : collectable->Collect())
                {
                    if (family.name == name && !family.metric.empty())
                    {
                        return family.metric.front().counter.value;
                    }
                }
            }
        }
        return -1.0;
    }
}  // namespace

TEST(PlanMirrorBridge, ArmPlansCarryTheRobotLimitsAndTheRequestsScaling)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, builtinRobotLimits());
    bridge.onUpdate(makeJob(0.4, 0.0, true), makeUpdate(v1::FINAL, v1::SUCCESS, kArmJoints));

    ASSERT_EQ(mirror.updates.size(), 1u);
    const dds::UpdateRecord &record = mirror.updates.front();
    EXPECT_EQ(record.requestId, "r-1");
    EXPECT_EQ(record.sequence, 3u);
    EXPECT_EQ(record.kind, dds::UpdateKind::Final);
    EXPECT_EQ(record.resultCode, "SUCCESS");
    EXPECT_EQ(record.cost, 1.25);
    EXPECT_EQ(record.jointNames, kArmJoints);
    ASSERT_EQ(record.waypoints.size(), 3u);
    EXPECT_DOUBLE_EQ(record.waypoints[2][6], 0.26);
    EXPECT_TRUE(record.publishTrajectoryForImprovements);
    ASSERT_TRUE(record.timing.has_value());
    // The Panda's URDF velocities and published accelerations, joint 1 and 7.
    EXPECT_EQ(record.timing->limits.maxVelocity.front(), 2.175);
    EXPECT_EQ(record.timing->limits.maxVelocity.back(), 2.61);
    EXPECT_EQ(record.timing->limits.maxAcceleration.front(), 15.0);
    EXPECT_EQ(record.timing->limits.maxAcceleration.back(), 20.0);
    EXPECT_EQ(record.timing->scaling.velocity, 0.4);
    EXPECT_EQ(record.timing->scaling.acceleration, 1.0) << "0 (unset) means full acceleration";

    ASSERT_EQ(mirror.statuses.size(), 1u);
    EXPECT_EQ(mirror.statuses.front().state, dds::PlanState::Succeeded);
    EXPECT_EQ(mirror.statuses.front().planner, "gitstar");
    EXPECT_EQ(mirror.statuses.front().updates, 3u);
    EXPECT_EQ(metrics.ddsPublishErrors(), 0.0);
}

TEST(PlanMirrorBridge, RobotsWithoutKnownLimitsGetNoTiming)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, builtinRobotLimits());
    bridge.onUpdate(makeJob(0.0, 0.0, false), makeUpdate(v1::IMPROVED, v1::RESULT_CODE_UNSPECIFIED, {"x", "y"}));
    ASSERT_EQ(mirror.updates.size(), 1u);
    EXPECT_FALSE(mirror.updates.front().timing.has_value());
    EXPECT_EQ(mirror.updates.front().resultCode, "") << "IMPROVED updates carry no result code";
    EXPECT_FALSE(mirror.updates.front().publishTrajectoryForImprovements);
    EXPECT_EQ(mirror.statuses.front().state, dds::PlanState::Running);

    // One joint the robot model does not know is enough to withhold the trajectory.
    std::vector<std::string> mixed = kArmJoints;
    mixed.back() = "gripper";
    EXPECT_FALSE(bridge.timingFor(mixed, {}).has_value());
    EXPECT_TRUE(bridge.timingFor(kArmJoints, {}).has_value());
}

TEST(PlanMirrorBridge, UrdfRobotsUseTheirUrdfVelocitiesAndTheOverridesAccelerations)
{
    const std::string urdf = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/><link name="a"/><link name="b"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1.5"/></joint>
  <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="0.75"/></joint>
</robot>)";
    v1::PlanRequest request;
    request.mutable_robot()->set_urdf(urdf);
    request.mutable_trajectory()->set_velocity_scaling(0.5);
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();

    // URDF cannot state accelerations: without overrides there is nothing to time the path with.
    PlanMirrorBridge withoutOverrides(mirror, metrics, builtinRobotLimits());
    EXPECT_FALSE(withoutOverrides.timingFor({"shoulder", "elbow"}, request).has_value());

    timing::JointLimitTable overrides;
    overrides["shoulder"] = {0.0, 4.0};
    overrides["elbow"] = {0.5, 3.0};
    PlanMirrorBridge bridge(mirror, metrics, builtinRobotLimits(), overrides);
    const auto timing = bridge.timingFor({"shoulder", "elbow"}, request);
    ASSERT_TRUE(timing.has_value());
    EXPECT_EQ(timing->limits.maxVelocity, (std::vector<double>{1.5, 0.5})) << "the URDF's, tightened by the file";
    EXPECT_EQ(timing->limits.maxAcceleration, (std::vector<double>{4.0, 3.0}));
    EXPECT_EQ(timing->scaling.velocity, 0.5);
    // The built-in arm's table is not consulted for a request's own URDF.
    EXPECT_FALSE(bridge.timingFor(kArmJoints, request).has_value());
}

TEST(PlanMirrorBridge, StartPublishesRunningWithoutUpdates)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, {});
    PlanJob job = makeJob(0, 0, false);
    job.plannerId = "eitstar";
    bridge.onStart(job);
    EXPECT_TRUE(mirror.updates.empty());
    ASSERT_EQ(mirror.statuses.size(), 1u);
    EXPECT_EQ(mirror.statuses[0].requestId, "r-1");
    EXPECT_EQ(mirror.statuses[0].state, dds::PlanState::Running);
    EXPECT_EQ(mirror.statuses[0].updates, 0u);
    EXPECT_EQ(mirror.statuses[0].planner, "eitstar");
}

TEST(PlanMirrorBridge, QueuedPlansAreQueuedAndWithdrawnOnesCancelledWithoutUpdates)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, builtinRobotLimits());
    PlanJob job = makeJob(0, 0, false);
    job.plannerId = "rrtstar";
    job.received = SteadyClock::now();
    PlanQueueObserver &observer = bridge;  // what the service holds
    observer.onQueued(job);
    observer.onWithdrawn(job);
    EXPECT_TRUE(mirror.updates.empty()) << "queueing sends no update and no trajectory";
    ASSERT_EQ(mirror.statuses.size(), 2u);
    EXPECT_EQ(mirror.statuses[0].requestId, "r-1");
    EXPECT_EQ(mirror.statuses[0].state, dds::PlanState::Queued);
    EXPECT_EQ(mirror.statuses[0].resultCode, "");
    EXPECT_EQ(mirror.statuses[0].planner, "rrtstar");
    EXPECT_EQ(mirror.statuses[0].updates, 0u);
    EXPECT_GE(mirror.statuses[0].elapsedSeconds, 0.0);
    EXPECT_EQ(mirror.statuses[1].state, dds::PlanState::Cancelled);
    EXPECT_EQ(mirror.statuses[1].resultCode, "CANCELLED");
    EXPECT_EQ(mirror.statuses[1].planner, "rrtstar");
    EXPECT_EQ(mirror.statuses[1].updates, 0u);
    EXPECT_GE(mirror.statuses[1].elapsedSeconds, mirror.statuses[0].elapsedSeconds);

    mirror.failuresPerCall = 1;
    EXPECT_NO_THROW(observer.onQueued(job));
    EXPECT_NO_THROW(observer.onWithdrawn(job));
    EXPECT_EQ(scrapedCounter(metrics, "gitstar_dds_publish_errors_total"), 2.0);
}

TEST(PlanMirrorBridge, FinalStatesFollowTheResultCode)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, {});
    bridge.onUpdate(makeJob(0, 0, false), makeUpdate(v1::FINAL, v1::CANCELLED, {"x"}));
    bridge.onUpdate(makeJob(0, 0, false), makeUpdate(v1::FINAL, v1::NO_SOLUTION_IN_TIME, {"x"}));
    ASSERT_EQ(mirror.statuses.size(), 2u);
    EXPECT_EQ(mirror.statuses[0].state, dds::PlanState::Cancelled);
    EXPECT_EQ(mirror.statuses[1].state, dds::PlanState::Failed);
    EXPECT_EQ(mirror.statuses[1].resultCode, "NO_SOLUTION_IN_TIME");
}

TEST(PlanMirrorBridge, RunTimeFailuresAreCountedInPrometheusAndNeverThrown)
{
    RecordingMirror mirror;
    Metrics metrics = makeMetrics();
    PlanMirrorBridge bridge(mirror, metrics, builtinRobotLimits());
    EXPECT_EQ(scrapedCounter(metrics, "gitstar_dds_publish_errors_total"), 0.0) << "exported before any failure";

    mirror.failuresPerCall = 2;  // e.g. the update and its trajectory both timed out
    EXPECT_NO_THROW(bridge.onUpdate(makeJob(1.0, 1.0, false), makeUpdate(v1::FINAL, v1::SUCCESS, kArmJoints)));
    // publish() and publishStatus() each reported 2 failed samples.
    EXPECT_EQ(metrics.ddsPublishErrors(), 4.0);
    EXPECT_EQ(scrapedCounter(metrics, "gitstar_dds_publish_errors_total"), 4.0);

    mirror.failuresPerCall = 0;
    bridge.onUpdate(makeJob(1.0, 1.0, false), makeUpdate(v1::IMPROVED, v1::RESULT_CODE_UNSPECIFIED, kArmJoints));
    EXPECT_EQ(metrics.ddsPublishErrors(), 4.0) << "successful samples are not errors";
    EXPECT_EQ(mirror.updates.size(), 2u) << "a failure does not stop later updates";
}

TEST(PlanMirrorBridge, BuiltinLimitsCoverEveryArmJoint)
{
    const timing::JointLimitTable limits = builtinRobotLimits();
    for (const auto &name : kArmJoints)
    {
        ASSERT_EQ(limits.count(name), 1u) << name;
        EXPECT_GT(limits.at(name).maxVelocity, 0.0) << name;
        EXPECT_GT(limits.at(name).maxAcceleration, 0.0) << name;
    }
}

TEST(PlanMirrorBridge, OverridesReplaceOnlyTheFieldsTheyState)
{
    timing::JointLimitTable overrides;
    overrides["panda_joint2"] = {0.5, 0.0};
    overrides["gripper"] = {0.1, 1.0};
    const timing::JointLimitTable limits = withOverrides(builtinRobotLimits(), overrides);
    EXPECT_EQ(limits.at("panda_joint2").maxVelocity, 0.5);
    EXPECT_EQ(limits.at("panda_joint2").maxAcceleration, 7.5) << "a zero field keeps the model's value";
    EXPECT_EQ(limits.at("panda_joint1").maxVelocity, 2.175);
    EXPECT_EQ(limits.at("gripper").maxVelocity, 0.1);
}

TEST(PlanMirrorBridge, JointLimitsFileIsMoveItYamlAndErrorsNameTheFile)
{
    const std::string path = "/tmp/gitstar-joint-limits-" + std::to_string(getpid()) + ".yaml";
    {
        std::ofstream out(path);
        out << "joint_limits:\n  panda_joint7: {has_velocity_limits: true, max_velocity: 1.25}\n";
    }
    EXPECT_EQ(readJointLimitOverrides(path).at("panda_joint7").maxVelocity, 1.25);
    {
        std::ofstream out(path);
        out << "joint_limits:\n  panda_joint7: {has_velocity_limits: true, max_velocity: -2}\n";
    }
    try
    {
        readJointLimitOverrides(path);
        ADD_FAILURE() << "a malformed file must be refused";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("panda_joint7"), std::string::npos) << error.what();
    }
    std::remove(path.c_str());
    EXPECT_THROW(readJointLimitOverrides(path), std::invalid_argument);
}

#endif  // __has_include("gitstar/dds/PlanMirror.h")
