// DdsMirror in one process: what it writes on each topic, when it writes trajectories, and that failures are
// counted instead of thrown.
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/DdsMirror.h")
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "gitstar/dds/DdsError.h"
#include "gitstar/dds/DdsMirror.h"
#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/PlanStatus.h"
#include "gitstar/dds/PlanUpdate.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Reader.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/WaitSet.h"
#include "trajectory_msgs/msg/JointTrajectory.h"

using namespace gitstar::dds;

namespace
{
    class LoopbackEnvironment : public ::testing::Environment
    {
    public:
        void SetUp() override { setenv("CYCLONEDDS_URI", loopbackConfig().c_str(), 1); }
    };
    const auto *const kEnvironment = ::testing::AddGlobalTestEnvironment(new LoopbackEnvironment);

    /** Options with topic names unique to this process, so parallel test processes never mix samples. */
    MirrorOptions testOptions()
    {
        MirrorOptions options;
        options.domainId = static_cast<std::uint32_t>(getpid() % 200) + 10;
        const std::string suffix = "_" + std::to_string(getpid());
        options.planUpdatesTopic += suffix;
        options.planStatusTopic += suffix;
        options.trajectoryTopic += suffix;
        options.frameId = "world";
        return options;
    }

    UpdateRecord makeUpdate(std::uint32_t sequence, UpdateKind kind, double cost)
    {
        UpdateRecord update;
        update.requestId = "mirror-test";
        update.sequence = sequence;
        update.kind = kind;
        update.resultCode = "SUCCESS";
        update.cost = cost;
        update.elapsedSeconds = 0.01 * sequence;
        update.jointNames = {"j1", "j2"};
        update.waypoints = {{0.0, 0.0}, {0.5, -0.25}, {1.0, 0.5 + sequence}};
        update.timing = TrajectoryTiming{{{1.0, 2.0}, {2.0, 4.0}}, {0.5, 0.5}};
        return update;
    }

    /** Takes every valid sample of type T from reader until count have arrived or 20 s passed. */
    template <typename T, typename Visit>
    std::size_t collect(const Participant &participant, const Reader &reader, std::size_t count, Visit visit)
    {
        WaitSet waitSet(participant);
        waitSet.attachDataAvailable(reader);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        std::size_t received = 0;
        while (received < count && std::chrono::steady_clock::now() < deadline)
        {
            waitSet.wait(std::chrono::milliseconds(100));
            const LoanedSamples samples = reader.take();
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                if (samples.info(i).valid_data)
                {
                    visit(samples.sample<T>(i));
                    ++received;
                }
            }
        }
        return received;
    }
}  // namespace

TEST(DdsMirror, PlanUpdatesCarryEveryField)
{
    DdsMirror mirror(testOptions());
    const Participant participant(mirror.options().domainId);
    const Topic topic(participant, gitstar_dds_PlanUpdate_desc, mirror.options().planUpdatesTopic);
    const Reader reader(participant, topic, qos::planUpdatesReader(100));
    ASSERT_TRUE(mirror.waitForSubscribers(MirrorTopic::PlanUpdates, 1, std::chrono::seconds(20)));

    mirror.publish(makeUpdate(1, UpdateKind::Improved, 3.5));
    mirror.publish(makeUpdate(2, UpdateKind::Final, 2.25));
    std::vector<std::uint32_t> sequences;
    const std::size_t received = collect<gitstar_dds_PlanUpdate>(
        participant, reader, 2,
        [&](const gitstar_dds_PlanUpdate &update)
        {
            sequences.push_back(update.sequence_number);
            EXPECT_STREQ(update.request_id, "mirror-test");
            EXPECT_STREQ(update.result_code, "SUCCESS");
            ASSERT_EQ(update.joint_names._length, 2u);
            EXPECT_STREQ(update.joint_names._buffer[1], "j2");
            ASSERT_EQ(update.waypoints._length, 3u);
            ASSERT_EQ(update.waypoints._buffer[2].positions._length, 2u);
            EXPECT_EQ(update.waypoints._buffer[2].positions._buffer[1], 0.5 + update.sequence_number);
            EXPECT_GT(update.stamp_ns, 0);
            if (update.sequence_number == 2)
            {
                EXPECT_EQ(update.kind, gitstar_dds_UPDATE_KIND_FINAL);
                EXPECT_EQ(update.cost, 2.25);
                EXPECT_DOUBLE_EQ(update.elapsed_seconds, 0.02);
            }
            else
            {
                EXPECT_EQ(update.kind, gitstar_dds_UPDATE_KIND_IMPROVED);
            }
        });
    EXPECT_EQ(received, 2u);
    EXPECT_EQ(sequences, (std::vector<std::uint32_t>{1, 2}));
    EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();
}

TEST(DdsMirror, TrajectoryOnlyForTheFinalUnlessAskedFor)
{
    DdsMirror mirror(testOptions());
    const Participant participant(mirror.options().domainId);
    const Topic topic(participant, trajectory_msgs_msg_dds__JointTrajectory__desc, mirror.options().trajectoryTopic);
    const Reader reader(participant, topic, qos::rosTrajectoryReader());
    ASSERT_TRUE(mirror.waitForSubscribers(MirrorTopic::JointTrajectory, 1, std::chrono::seconds(20)));

    mirror.publish(makeUpdate(1, UpdateKind::Improved, 3.0));
    EXPECT_EQ(mirror.trajectoriesPublished(), 0u);
    UpdateRecord asked = makeUpdate(2, UpdateKind::Improved, 2.0);
    asked.publishTrajectoryForImprovements = true;
    mirror.publish(asked);
    EXPECT_EQ(mirror.trajectoriesPublished(), 1u);
    UpdateRecord failed = makeUpdate(3, UpdateKind::Final, 2.0);
    failed.resultCode = "CANCELLED";
    mirror.publish(failed);
    EXPECT_EQ(mirror.trajectoriesPublished(), 1u) << "a cancelled plan must not send a command";
    UpdateRecord untimed = makeUpdate(3, UpdateKind::Final, 2.0);
    untimed.timing.reset();
    mirror.publish(untimed);
    EXPECT_EQ(mirror.trajectoriesPublished(), 1u) << "without limits there is no trajectory";
    mirror.publish(makeUpdate(4, UpdateKind::Final, 1.0));
    EXPECT_EQ(mirror.trajectoriesPublished(), 2u);
    EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();

    // KEEP_LAST 1 like a controller: the last trajectory (of the final, whose goal is at j2 = 4.5) remains.
    const std::size_t received = collect<trajectory_msgs_msg_dds__JointTrajectory_>(
        participant, reader, 1,
        [&](const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory)
        {
            EXPECT_STREQ(trajectory.header.frame_id, "world");
            EXPECT_EQ(trajectory.header.stamp.sec, 0);
            ASSERT_EQ(trajectory.joint_names._length, 2u);
            ASSERT_GT(trajectory.points._length, 3u);
            const auto &last = trajectory.points._buffer[trajectory.points._length - 1];
            ASSERT_EQ(last.positions._length, 2u);
            EXPECT_GT(last.time_from_start.sec * 1e9 + last.time_from_start.nanosec, 0.0);
            EXPECT_EQ(last.velocities._buffer[0], 0.0);
            EXPECT_EQ(last.effort._length, 0u);
        });
    EXPECT_EQ(received, 1u);
}

TEST(DdsMirror, BadTimingIsCountedNotThrown)
{
    DdsMirror mirror(testOptions());
    UpdateRecord update = makeUpdate(1, UpdateKind::Final, 1.0);
    update.timing->scaling.velocity = 1.5;
    std::uint32_t failures = 0;
    EXPECT_NO_THROW(failures = mirror.publish(update));
    EXPECT_EQ(failures, 1u) << "the caller learns of the failure too (it counts it in Prometheus)";
    EXPECT_EQ(mirror.publishErrors(), 1u);
    EXPECT_NE(mirror.lastError().find("velocity_scaling"), std::string::npos) << mirror.lastError();
    // The update itself still went out.
    EXPECT_EQ(mirror.samplesPublished(), 1u);

    UpdateRecord mismatched = makeUpdate(2, UpdateKind::Final, 1.0);
    mismatched.jointNames.push_back("j3");
    EXPECT_EQ(mirror.publish(mismatched), 1u);
    EXPECT_EQ(mirror.publishErrors(), 2u);
    EXPECT_EQ(mirror.publish(makeUpdate(3, UpdateKind::Improved, 0.5)), 0u);
    EXPECT_NE(mirror.lastError().find("3 joint names"), std::string::npos) << mirror.lastError();
}

TEST(DdsMirror, StatusKeepsOnlyTheLatestPerPlan)
{
    MirrorOptions options = testOptions();
    options.retainedPlans = 4;
    DdsMirror mirror(options);
    // Many plans through a small retention window: old instances get unregistered without errors.
    for (int plan = 0; plan < 20; ++plan)
    {
        for (const PlanState state : {PlanState::Queued, PlanState::Running, PlanState::Succeeded})
        {
            StatusRecord status;
            status.requestId = "plan-" + std::to_string(plan);
            status.state = state;
            status.planner = "rrtconnect";
            mirror.publishStatus(status);
        }
    }
    EXPECT_EQ(mirror.publishErrors(), 0u) << mirror.lastError();
    EXPECT_EQ(mirror.samplesPublished(), 60u);

    // A late joiner sees the latest state of the retained plans only.
    const Participant participant(options.domainId);
    const Topic topic(participant, gitstar_dds_PlanStatus_desc, options.planStatusTopic);
    const Reader reader(participant, topic, qos::planStatusReader());
    std::vector<std::string> ids;
    collect<gitstar_dds_PlanStatus>(participant, reader, 4,
                                    [&](const gitstar_dds_PlanStatus &status)
                                    {
                                        ids.emplace_back(status.request_id);
                                        EXPECT_EQ(status.state, gitstar_dds_PLAN_STATE_SUCCEEDED);
                                    });
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::string>{"plan-16", "plan-17", "plan-18", "plan-19"}));
}

TEST(DdsMirror, InvalidOptionsAreRejectedAtConstruction)
{
    MirrorOptions options = testOptions();
    options.planUpdatesTopic.clear();
    EXPECT_THROW(DdsMirror{options}, std::invalid_argument);
    options = testOptions();
    options.domainId = 300;
    EXPECT_THROW(DdsMirror{options}, DdsError);
}

#endif  // __has_include("gitstar/dds/DdsMirror.h")
