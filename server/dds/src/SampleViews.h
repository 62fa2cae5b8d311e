#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/dds/PlanStatus.h"
#include "gitstar/dds/PlanUpdate.h"
#include "gitstar/dds/UpdateRecord.h"
#include "gitstar/planner/timing/TimedTrajectory.h"
#include "trajectory_msgs/msg/JointTrajectory.h"

namespace gitstar
{
    namespace dds
    {
        /** Nanoseconds since the Unix epoch, the stamp_ns of our samples. */
        std::int64_t wallClockNanoseconds();

        /** Splits seconds into ROS 2's {sec, nanosec} with nanosec in [0, 1e9). */
        builtin_interfaces_msg_dds__Duration_ toRosDuration(double seconds);

        // The views below are generated C samples that borrow the buffers of our C++ objects (_release =
        // false), so publishing copies each value once, into Cyclone's serialiser. A view is valid while the
        // object it was built from lives unchanged; it is neither copyable nor movable because the sample
        // points into the view's own arrays.

        /** A gitstar::dds::PlanUpdate over an UpdateRecord. */
        class PlanUpdateView
        {
        public:
            PlanUpdateView(const UpdateRecord &record, std::int64_t stampNs);
            PlanUpdateView(const PlanUpdateView &) = delete;
            PlanUpdateView &operator=(const PlanUpdateView &) = delete;

            const gitstar_dds_PlanUpdate *sample() const noexcept { return &sample_; }

        private:
            std::vector<char *> names_;
            std::vector<gitstar_dds_Waypoint> waypoints_;
            gitstar_dds_PlanUpdate sample_;
        };

        /** A gitstar::dds::PlanStatus over a StatusRecord. */
        class PlanStatusView
        {
        public:
            PlanStatusView(const StatusRecord &record, std::int64_t stampNs);
            PlanStatusView(const PlanStatusView &) = delete;
            PlanStatusView &operator=(const PlanStatusView &) = delete;

            const gitstar_dds_PlanStatus *sample() const noexcept { return &sample_; }

        private:
            gitstar_dds_PlanStatus sample_;
        };

        /** A trajectory_msgs::msg::JointTrajectory over a timed trajectory. The header stamp is zero, which a
            joint_trajectory_controller reads as "start on receipt". */
        class JointTrajectoryView
        {
        public:
            JointTrajectoryView(const timing::TimedTrajectory &trajectory, const std::vector<std::string> &jointNames,
                                const std::string &frameId);
            JointTrajectoryView(const JointTrajectoryView &) = delete;
            JointTrajectoryView &operator=(const JointTrajectoryView &) = delete;

            const trajectory_msgs_msg_dds__JointTrajectory_ *sample() const noexcept { return &sample_; }

        private:
            std::vector<char *> names_;
            std::vector<trajectory_msgs_msg_dds__JointTrajectoryPoint_> points_;
            trajectory_msgs_msg_dds__JointTrajectory_ sample_;
        };
    }  // namespace dds
}  // namespace gitstar
