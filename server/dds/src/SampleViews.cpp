#include "SampleViews.h"

#include <chrono>
#include <cmath>

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            // Cyclone's C samples use non-const pointers even for data it only reads during a write.
            char *borrow(const std::string &text)
            {
                return const_cast<char *>(text.c_str());
            }

            dds_sequence_double borrowDoubles(const double *values, std::size_t count)
            {
                dds_sequence_double sequence;
                sequence._maximum = static_cast<uint32_t>(count);
                sequence._length = static_cast<uint32_t>(count);
                sequence._buffer = const_cast<double *>(values);
                sequence._release = false;
                return sequence;
            }

            dds_sequence_string borrowStrings(std::vector<char *> &pointers)
            {
                dds_sequence_string sequence;
                sequence._maximum = static_cast<uint32_t>(pointers.size());
                sequence._length = static_cast<uint32_t>(pointers.size());
                sequence._buffer = pointers.data();
                sequence._release = false;
                return sequence;
            }

            std::vector<char *> borrowNames(const std::vector<std::string> &names)
            {
                std::vector<char *> pointers;
                pointers.reserve(names.size());
                for (const std::string &name : names)
                {
                    pointers.push_back(borrow(name));
                }
                return pointers;
            }

            gitstar_dds_PlanState toIdl(PlanState state)
            {
                switch (state)
                {
                    case PlanState::Queued:
                        return gitstar_dds_PLAN_STATE_QUEUED;
                    case PlanState::Running:
                        return gitstar_dds_PLAN_STATE_RUNNING;
                    case PlanState::Succeeded:
                        return gitstar_dds_PLAN_STATE_SUCCEEDED;
                    case PlanState::Failed:
                        return gitstar_dds_PLAN_STATE_FAILED;
                    case PlanState::Cancelled:
                        return gitstar_dds_PLAN_STATE_CANCELLED;
                }
                return gitstar_dds_PLAN_STATE_FAILED;
            }
        }  // namespace

        std::int64_t wallClockNanoseconds()
        {
            return std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                .count();
        }

        builtin_interfaces_msg_dds__Duration_ toRosDuration(double seconds)
        {
            const auto total = static_cast<std::int64_t>(std::llround(seconds * 1e9));
            std::int64_t sec = total / 1000000000;
            std::int64_t nanosec = total % 1000000000;
            if (nanosec < 0)
            {
                nanosec += 1000000000;
                sec -= 1;
            }
            return {static_cast<int32_t>(sec), static_cast<uint32_t>(nanosec)};
        }

        PlanUpdateView::PlanUpdateView(const UpdateRecord &record, std::int64_t stampNs)
            : names_(borrowNames(record.jointNames)), sample_{}
        {
            waypoints_.reserve(record.waypoints.size());
            for (const std::vector<double> &waypoint : record.waypoints)
            {
                waypoints_.push_back(gitstar_dds_Waypoint{borrowDoubles(waypoint.data(), waypoint.size())});
            }
            sample_.request_id = borrow(record.requestId);
            sample_.sequence_number = record.sequence;
            sample_.kind =
                record.kind == UpdateKind::Final ? gitstar_dds_UPDATE_KIND_FINAL : gitstar_dds_UPDATE_KIND_IMPROVED;
            sample_.result_code = borrow(record.resultCode);
            sample_.cost = record.cost;
            sample_.elapsed_seconds = record.elapsedSeconds;
            sample_.stamp_ns = stampNs;
            sample_.joint_names = borrowStrings(names_);
            sample_.waypoints._maximum = static_cast<uint32_t>(waypoints_.size());
            sample_.waypoints._length = static_cast<uint32_t>(waypoints_.size());
            sample_.waypoints._buffer = waypoints_.data();
            sample_.waypoints._release = false;
        }

        PlanStatusView::PlanStatusView(const StatusRecord &record, std::int64_t stampNs) : sample_{}
        {
            sample_.request_id = borrow(record.requestId);
            sample_.state = toIdl(record.state);
            sample_.result_code = borrow(record.resultCode);
            sample_.planner = borrow(record.planner);
            sample_.updates = record.updates;
            sample_.best_cost = record.bestCost;
            sample_.elapsed_seconds = record.elapsedSeconds;
            sample_.stamp_ns = stampNs;
        }

        JointTrajectoryView::JointTrajectoryView(const timing::TimedTrajectory &trajectory,
                                                 const std::vector<std::string> &jointNames, const std::string &frameId)
            : names_(borrowNames(jointNames)), sample_{}
        {
            const std::size_t dof = trajectory.dof();
            points_.resize(trajectory.size());
            std::int64_t previousNs = -1;
            for (std::size_t i = 0; i < points_.size(); ++i)
            {
                const auto c = static_cast<Eigen::Index>(i);
                trajectory_msgs_msg_dds__JointTrajectoryPoint_ &point = points_[i];
                point.positions = borrowDoubles(trajectory.positions.col(c).data(), dof);
                point.velocities = borrowDoubles(trajectory.velocities.col(c).data(), dof);
                point.accelerations = borrowDoubles(trajectory.accelerations.col(c).data(), dof);
                point.effort = borrowDoubles(nullptr, 0);
                point.time_from_start = toRosDuration(trajectory.timeFromStart[i]);
                // Rounding to nanoseconds must not make two points simultaneous: controllers reject
                // trajectories whose times do not strictly increase.
                std::int64_t ns =
                    std::int64_t{point.time_from_start.sec} * 1000000000 + std::int64_t{point.time_from_start.nanosec};
                if (ns <= previousNs)
                {
                    ns = previousNs + 1;
                    point.time_from_start = {static_cast<int32_t>(ns / 1000000000),
                                             static_cast<uint32_t>(ns % 1000000000)};
                }
                previousNs = ns;
            }
            sample_.header.stamp = {0, 0};
            sample_.header.frame_id = borrow(frameId);
            sample_.joint_names = borrowStrings(names_);
            sample_.points._maximum = static_cast<uint32_t>(points_.size());
            sample_.points._length = static_cast<uint32_t>(points_.size());
            sample_.points._buffer = points_.data();
            sample_.points._release = false;
        }
    }  // namespace dds
}  // namespace gitstar
