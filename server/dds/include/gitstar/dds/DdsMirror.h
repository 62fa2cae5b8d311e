#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "gitstar/dds/MirrorOptions.h"
#include "gitstar/dds/PlanMirror.h"
#include "gitstar/dds/UpdateRecord.h"

namespace gitstar
{
    namespace dds
    {
        /** The topics a mirror writes. */
        enum class MirrorTopic
        {
            PlanUpdates,
            PlanStatus,
            JointTrajectory
        };

        /** Mirrors plan updates and status onto DDS topics that robot controllers, including ROS 2 nodes, can read
            without any code of ours:
            - plan_updates (gitstar::dds::PlanUpdate, keyed by request id; RELIABLE, VOLATILE): every update;
            - the trajectory topic (trajectory_msgs::msg::dds_::JointTrajectory_, keyless; RELIABLE, VOLATILE,
              KEEP_LAST 1, as a joint_trajectory_controller subscribes): the FINAL solution of a successful plan,
              and each improvement when the request asks for it;
            - plan_status (gitstar::dds::PlanStatus, keyed; RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1): the latest
              state of each plan, so a late joiner sees it.

            Thread safety: publish() and publishStatus() may be called from any number of threads. There is one
            writer per topic, each guarded by its own mutex: the samples of one plan then leave in call order,
            and a worker publishing a trajectory does not hold up status updates. Building samples and timing
            the trajectory happen outside the locks. */
        class DdsMirror : public PlanMirror
        {
        public:
            /** Creates the participant, topics and writers. Throws DdsError (with dds_strretcode text) when DDS
                cannot start, so that a misconfigured server fails at start-up with a clear message. */
            explicit DdsMirror(MirrorOptions options);
            ~DdsMirror() override;
            DdsMirror(const DdsMirror &) = delete;
            DdsMirror &operator=(const DdsMirror &) = delete;

            /** Publishes one update (and its trajectory, see above). Never throws: a failure is counted in
                publishErrors(), remembered in lastError() and returned, and the plan carries on. */
            std::uint32_t publish(const UpdateRecord &update) noexcept override;

            /** Publishes the latest state of a plan. Never throws; failures are counted like publish()'s. */
            std::uint32_t publishStatus(const StatusRecord &status) noexcept override;

            /** Samples written successfully, over all topics (for gitstar_dds_samples_published_total). */
            std::uint64_t samplesPublished() const noexcept;

            /** Failed publications, over all topics (for gitstar_dds_publish_errors_total). */
            std::uint64_t publishErrors() const noexcept;

            /** Trajectories written successfully. */
            std::uint64_t trajectoriesPublished() const noexcept;

            /** Text of the most recent failure, empty if none. */
            std::string lastError() const override;

            /** Waits until at least count readers match the topic's writer; true if they do in time. */
            bool waitForSubscribers(MirrorTopic topic, std::uint32_t count, std::chrono::milliseconds timeout) const;

            const MirrorOptions &options() const noexcept;

        private:
            struct Impl;
            std::unique_ptr<Impl> impl_;
        };
    }  // namespace dds
}  // namespace gitstar
