// The RAII wrappers and the generated types: what a ROS 2 node needs to match (type names, keys) and how
// DDS failures surface.
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/DdsMirror.h")
#include <gtest/gtest.h>

#include <unistd.h>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gitstar/dds/DataAvailableListener.h"
#include "gitstar/dds/DdsError.h"
#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/PlanStatus.h"
#include "gitstar/dds/PlanUpdate.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Reader.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/WaitSet.h"
#include "gitstar/dds/Writer.h"
#include "trajectory_msgs/msg/JointTrajectory.h"

using namespace gitstar::dds;

namespace
{
    /** Pins Cyclone to loopback before the first participant of this process. */
    class LoopbackEnvironment : public ::testing::Environment
    {
    public:
        void SetUp() override { setenv("CYCLONEDDS_URI", loopbackConfig().c_str(), 1); }
    };
    const auto *const kEnvironment = ::testing::AddGlobalTestEnvironment(new LoopbackEnvironment);

    std::uint32_t testDomain()
    {
        return static_cast<std::uint32_t>(getpid() % 200) + 10;
    }
}  // namespace

TEST(DdsTypes, RosTypeNamesAreExactlyWhatRmwCycloneddsExpects)
{
    EXPECT_STREQ(trajectory_msgs_msg_dds__JointTrajectory__desc.m_typename,
                 "trajectory_msgs::msg::dds_::JointTrajectory_");
    EXPECT_STREQ(trajectory_msgs_msg_dds__JointTrajectoryPoint__desc.m_typename,
                 "trajectory_msgs::msg::dds_::JointTrajectoryPoint_");
    EXPECT_STREQ(std_msgs_msg_dds__Header__desc.m_typename, "std_msgs::msg::dds_::Header_");
    EXPECT_STREQ(builtin_interfaces_msg_dds__Time__desc.m_typename, "builtin_interfaces::msg::dds_::Time_");
    EXPECT_STREQ(builtin_interfaces_msg_dds__Duration__desc.m_typename, "builtin_interfaces::msg::dds_::Duration_");
    // ROS 2 topics are keyless.
    EXPECT_EQ(trajectory_msgs_msg_dds__JointTrajectory__desc.m_nkeys, 0u);
}

TEST(DdsTypes, OurTopicsAreKeyedByRequestId)
{
    EXPECT_STREQ(gitstar_dds_PlanUpdate_desc.m_typename, "gitstar::dds::PlanUpdate");
    EXPECT_STREQ(gitstar_dds_PlanStatus_desc.m_typename, "gitstar::dds::PlanStatus");
    ASSERT_EQ(gitstar_dds_PlanUpdate_desc.m_nkeys, 1u);
    EXPECT_STREQ(gitstar_dds_PlanUpdate_desc.m_keys[0].m_name, "request_id");
    ASSERT_EQ(gitstar_dds_PlanStatus_desc.m_nkeys, 1u);
    EXPECT_STREQ(gitstar_dds_PlanStatus_desc.m_keys[0].m_name, "request_id");
}

TEST(DdsWrappers, ErrorsCarryTheOperationAndCycloneText)
{
    try
    {
        throwIfError(DDS_RETCODE_TIMEOUT, "write sample");
        FAIL() << "a negative code must throw";
    }
    catch (const DdsError &e)
    {
        EXPECT_EQ(e.code(), DDS_RETCODE_TIMEOUT);
        EXPECT_EQ(std::string(e.what()), std::string("write sample: ") + dds_strretcode(DDS_RETCODE_TIMEOUT));
    }
    EXPECT_EQ(throwIfError(7, "not an error"), 7);
}

TEST(DdsWrappers, ImpossibleDomainFailsAtConstruction)
{
    // Cyclone's default port mapping cannot place domain 300 (ports above 65535).
    try
    {
        const Participant participant(300);
        FAIL() << "domain 300 must be rejected";
    }
    catch (const DdsError &e)
    {
        EXPECT_NE(std::string(e.what()).find("create participant on domain 300"), std::string::npos) << e.what();
        EXPECT_LT(e.code(), 0);
    }
}

TEST(DdsWrappers, WriterAndReaderExchangeASampleInProcess)
{
    const Participant participant(testDomain());
    const Topic topic(participant, gitstar_dds_PlanStatus_desc, "test/wrappers_status_" + std::to_string(getpid()));
    const Writer writer(participant, topic, qos::planStatusWriter(std::chrono::milliseconds(100)));
    const Reader reader(participant, topic, qos::planStatusReader());
    ASSERT_TRUE(writer.waitForReaders(1, std::chrono::seconds(20)));

    gitstar_dds_PlanStatus sample{};
    std::string id = "wrapper-test";
    std::string empty;
    sample.request_id = id.data();
    sample.result_code = empty.data();
    sample.planner = empty.data();
    sample.state = gitstar_dds_PLAN_STATE_RUNNING;
    sample.updates = 3;
    ASSERT_EQ(writer.write(&sample), DDS_RETCODE_OK);

    WaitSet waitSet(participant);
    waitSet.attachDataAvailable(reader);
    EXPECT_GT(waitSet.wait(std::chrono::seconds(20)), 0);
    const LoanedSamples samples = reader.take();
    ASSERT_EQ(samples.size(), 1u);
    ASSERT_TRUE(samples.info(0).valid_data);
    EXPECT_STREQ(samples.sample<gitstar_dds_PlanStatus>(0).request_id, "wrapper-test");
    EXPECT_EQ(samples.sample<gitstar_dds_PlanStatus>(0).updates, 3u);
    EXPECT_EQ(samples.sample<gitstar_dds_PlanStatus>(0).state, gitstar_dds_PLAN_STATE_RUNNING);
    EXPECT_GE(reader.matchedWriters(), 1);
}

TEST(DdsWrappers, ListenerTakesEverySampleWithoutAWaitSet)
{
    const Participant participant(testDomain());
    const Topic topic(participant, gitstar_dds_PlanStatus_desc, "test/wrappers_listener_" + std::to_string(getpid()));
    const Writer writer(participant, topic, qos::planStatusWriter(std::chrono::milliseconds(100)));

    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::string> taken;
    const DataAvailableListener listener(
        [&](dds_entity_t handle)
        {
            const LoanedSamples samples = LoanedSamples::take(handle);
            std::lock_guard<std::mutex> lock(mutex);
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                if (samples.info(i).valid_data)
                {
                    taken.emplace_back(samples.sample<gitstar_dds_PlanStatus>(i).request_id);
                }
            }
            changed.notify_all();
        });
    const Reader reader(participant, topic, qos::planStatusReader(), listener);
    ASSERT_TRUE(writer.waitForReaders(1, std::chrono::seconds(20)));

    std::string empty;
    const std::vector<std::string> ids{"listener-1", "listener-2", "listener-3"};
    for (const std::string &id : ids)
    {
        std::string key = id;
        gitstar_dds_PlanStatus sample{};
        sample.request_id = key.data();
        sample.result_code = empty.data();
        sample.planner = empty.data();
        ASSERT_EQ(writer.write(&sample), DDS_RETCODE_OK);
    }
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, std::chrono::seconds(20), [&] { return taken.size() >= ids.size(); }))
        << "the listener took " << taken.size() << " samples";
    EXPECT_EQ(taken, ids) << "in write order, with nothing taken twice";
    // Which thread: in one process Cyclone delivers on the writer's thread (here the test's); a remote writer's
    // samples are delivered on Cyclone's receive thread (the dds-echo --listener integration test).
}

TEST(DdsWrappers, MovedFromEntitiesOwnNothing)
{
    Participant participant(testDomain());
    const dds_entity_t handle = participant.handle();
    Participant moved(std::move(participant));
    EXPECT_FALSE(static_cast<bool>(participant));
    EXPECT_EQ(moved.handle(), handle);
}

#endif  // __has_include("gitstar/dds/DdsMirror.h")
