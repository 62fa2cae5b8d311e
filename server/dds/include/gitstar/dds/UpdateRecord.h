#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/timing/JointLimits.h"

namespace gitstar
{
    namespace dds
    {
        /** Whether an update is an anytime improvement or the plan's last word. */
        enum class UpdateKind
        {
            Improved,
            Final
        };

        /** Where a plan stands, as the status topic reports it. */
        enum class PlanState
        {
            Queued,
            Running,
            Succeeded,
            Failed,
            Cancelled
        };

        /** "IMPROVED" or "FINAL", the names the gRPC API and dds-echo use. */
        const char *toString(UpdateKind kind);
        /** "QUEUED", "RUNNING", "SUCCEEDED", "FAILED" or "CANCELLED". */
        const char *toString(PlanState state);

        /** Limits that turn a path into a timed JointTrajectory: the robot model's limits (URDF plus overrides)
            and the request's MoveIt-style scaling factors. */
        struct TrajectoryTiming
        {
            timing::JointLimits limits;
            timing::ScalingFactors scaling;
        };

        /** One streamed solution, in plain C++ so that the server needs neither DDS nor generated types. */
        struct UpdateRecord
        {
            /** The client's request id; the key of the plan_updates and plan_status topics. */
            std::string requestId;
            /** Sequence number of the update within its plan, as streamed over gRPC. */
            std::uint32_t sequence{0};
            UpdateKind kind{UpdateKind::Improved};
            /** Domain result code as the gRPC API names it ("SUCCESS", "NO_SOLUTION_IN_TIME", ...). */
            std::string resultCode;
            double cost{0.0};
            double elapsedSeconds{0.0};
            std::vector<std::string> jointNames;
            /** The path, one configuration per entry, values in jointNames order. */
            std::vector<std::vector<double>> waypoints;
            /** When set (and the mirror publishes trajectories), the FINAL update of a successful plan is also
                published as a timed trajectory_msgs/JointTrajectory. */
            std::optional<TrajectoryTiming> timing;
            /** The request's flag: publish a trajectory for every IMPROVED update too. */
            bool publishTrajectoryForImprovements{false};
        };

        /** The latest state of one plan. */
        struct StatusRecord
        {
            std::string requestId;
            PlanState state{PlanState::Queued};
            std::string resultCode;
            std::string planner;
            /** Updates streamed so far, and the best cost among them (meaningless while updates == 0). */
            std::uint32_t updates{0};
            double bestCost{0.0};
            double elapsedSeconds{0.0};
        };
    }  // namespace dds
}  // namespace gitstar
