#pragma once
// Only with the DDS mirror (GITSTAR_HAVE_DDS); the server builds without it.
#ifdef GITSTAR_HAVE_DDS

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/dds/PlanMirror.h"
#include "gitstar/planner/timing/RobotJointLimits.h"
#include "gitstar/server/Metrics.h"
#include "gitstar/server/PlanQueueObserver.h"
#include "gitstar/server/PlanSession.h"

namespace gitstar
{
    namespace server
    {
        /** Hands every update a plan streams over gRPC to a PlanMirror, as plain records: the update itself,
            the plan's status, and (for robots whose limits the server knows) the limits and the request's
            trajectory options that turn the path into a timed trajectory. A run-time mirror failure is logged
            and counted in gitstar_dds_publish_errors_total; it never reaches the plan. */
        class PlanMirrorBridge : public PlanQueueObserver
        {
        public:
            /** robotLimits: the velocity and acceleration limits of the server's built-in robots by joint name
                (URDF values merged with overrides). A request that brings its own URDF uses that URDF's velocity
                limits with urdfOverrides on top (URDF has no acceleration limits, so they must come from there).
                A plan with a joint that lacks either limit gets no trajectory. */
            PlanMirrorBridge(dds::PlanMirror &mirror, Metrics &metrics, timing::JointLimitTable robotLimits,
                             timing::JointLimitTable urdfOverrides = {});

            /** The PlanRunner observer: called on the planner thread after the update went to the stream. */
            void onUpdate(const PlanJob &job, const v1::PlanUpdate &update) noexcept;

            /** The PlanRunner start observer: publishes RUNNING with no updates yet, so that a controller sees a
                plan before its first solution. */
            void onStart(const PlanJob &job) noexcept;

            /** Publishes QUEUED with no updates yet when the plan enters the worker queue. */
            void onQueued(const PlanJob &job) noexcept override;

            /** Publishes CANCELLED for a plan taken back out of the queue: it never runs, so no FINAL follows. */
            void onWithdrawn(const PlanJob &job) noexcept override;

            /** Limits and scaling for a plan of this request over these joints, or nothing when a joint has no
                known limits. Scaling factors of 0 (unset) mean 1.0. */
            std::optional<dds::TrajectoryTiming> timingFor(const std::vector<std::string> &jointNames,
                                                           const v1::PlanRequest &request) const;

        private:
            void countFailures(std::uint32_t failures) noexcept;
            /** A status with no updates yet; what is logged names the event when it cannot be published. */
            void publishStateWithoutUpdates(const PlanJob &job, dds::PlanState state, const std::string &resultCode,
                                            const char *event) noexcept;

            dds::PlanMirror &mirror_;
            Metrics &metrics_;
            timing::JointLimitTable robotLimits_;
            timing::JointLimitTable urdfOverrides_;
            std::atomic<std::uint64_t> failures_{0};
        };

        /** The limits of the robots built into the server: the built-in arm's URDF velocity limits with its
            acceleration limits as overrides. */
        timing::JointLimitTable builtinRobotLimits();

        /** base with each positive field of overrides replacing base's (a zero field keeps the base value), so a
            deployment can tighten the model's limits; joints only in overrides are added. */
        timing::JointLimitTable withOverrides(timing::JointLimitTable base, const timing::JointLimitTable &overrides);

        /** The limits a MoveIt joint_limits.yaml file states. Throws std::invalid_argument naming the file (and
            the joint and field, when malformed). */
        timing::JointLimitTable readJointLimitOverrides(const std::string &path);
    }  // namespace server
}  // namespace gitstar

#endif  // GITSTAR_HAVE_DDS
