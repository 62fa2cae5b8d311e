#include "SampleFormat.h"

#include <sstream>

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            const char *kindName(gitstar_dds_UpdateKind kind)
            {
                return kind == gitstar_dds_UPDATE_KIND_FINAL ? "FINAL" : "IMPROVED";
            }

            const char *stateName(gitstar_dds_PlanState state)
            {
                switch (state)
                {
                    case gitstar_dds_PLAN_STATE_QUEUED:
                        return "QUEUED";
                    case gitstar_dds_PLAN_STATE_RUNNING:
                        return "RUNNING";
                    case gitstar_dds_PLAN_STATE_SUCCEEDED:
                        return "SUCCEEDED";
                    case gitstar_dds_PLAN_STATE_FAILED:
                        return "FAILED";
                    case gitstar_dds_PLAN_STATE_CANCELLED:
                        return "CANCELLED";
                }
                return "UNKNOWN";
            }

            std::string text(const char *value)
            {
                return value == nullptr ? std::string() : std::string(value);
            }

            nlohmann::json doubles(const dds_sequence_double &sequence)
            {
                nlohmann::json values = nlohmann::json::array();
                for (uint32_t i = 0; i < sequence._length; ++i)
                {
                    values.push_back(sequence._buffer[i]);
                }
                return values;
            }

            nlohmann::json strings(const dds_sequence_string &sequence)
            {
                nlohmann::json values = nlohmann::json::array();
                for (uint32_t i = 0; i < sequence._length; ++i)
                {
                    values.push_back(text(sequence._buffer[i]));
                }
                return values;
            }

            double seconds(const builtin_interfaces_msg_dds__Duration_ &duration)
            {
                return duration.sec + duration.nanosec * 1e-9;
            }
        }  // namespace

        nlohmann::json toJson(const gitstar_dds_PlanUpdate &update)
        {
            nlohmann::json waypoints = nlohmann::json::array();
            for (uint32_t i = 0; i < update.waypoints._length; ++i)
            {
                waypoints.push_back(doubles(update.waypoints._buffer[i].positions));
            }
            return {{"request_id", text(update.request_id)},
                    {"seq", update.sequence_number},
                    {"kind", kindName(update.kind)},
                    {"code", text(update.result_code)},
                    {"cost", update.cost},
                    {"elapsed", update.elapsed_seconds},
                    {"stamp_ns", update.stamp_ns},
                    {"joint_names", strings(update.joint_names)},
                    {"waypoints", std::move(waypoints)}};
        }

        nlohmann::json toJson(const gitstar_dds_PlanStatus &status)
        {
            return {{"request_id", text(status.request_id)},
                    {"state", stateName(status.state)},
                    {"code", text(status.result_code)},
                    {"planner", text(status.planner)},
                    {"updates", status.updates},
                    {"best_cost", status.best_cost},
                    {"elapsed", status.elapsed_seconds},
                    {"stamp_ns", status.stamp_ns}};
        }

        nlohmann::json toJson(const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory)
        {
            nlohmann::json points = nlohmann::json::array();
            for (uint32_t i = 0; i < trajectory.points._length; ++i)
            {
                const trajectory_msgs_msg_dds__JointTrajectoryPoint_ &point = trajectory.points._buffer[i];
                points.push_back({{"positions", doubles(point.positions)},
                                  {"velocities", doubles(point.velocities)},
                                  {"accelerations", doubles(point.accelerations)},
                                  {"effort", doubles(point.effort)},
                                  {"time_from_start",
                                   {{"sec", point.time_from_start.sec}, {"nanosec", point.time_from_start.nanosec}}},
                                  {"t", seconds(point.time_from_start)}});
            }
            return {{"type", trajectory_msgs_msg_dds__JointTrajectory__desc.m_typename},
                    {"stamp", {{"sec", trajectory.header.stamp.sec}, {"nanosec", trajectory.header.stamp.nanosec}}},
                    {"frame_id", text(trajectory.header.frame_id)},
                    {"joint_names", strings(trajectory.joint_names)},
                    {"points", std::move(points)}};
        }

        std::string toText(const gitstar_dds_PlanUpdate &update, bool brief)
        {
            std::ostringstream line;
            line << "update " << text(update.request_id) << " seq=" << update.sequence_number << ' '
                 << kindName(update.kind) << " code=" << text(update.result_code) << " cost=" << update.cost
                 << " elapsed=" << update.elapsed_seconds << "s waypoints=" << update.waypoints._length;
            if (!brief)
            {
                for (uint32_t i = 0; i < update.waypoints._length; ++i)
                {
                    line << (i == 0 ? " [" : " ") << doubles(update.waypoints._buffer[i].positions).dump();
                }
                line << (update.waypoints._length > 0 ? "]" : "");
            }
            return line.str();
        }

        std::string toText(const gitstar_dds_PlanStatus &status)
        {
            std::ostringstream line;
            line << "status " << text(status.request_id) << ' ' << stateName(status.state)
                 << " code=" << text(status.result_code) << " planner=" << text(status.planner)
                 << " updates=" << status.updates << " best_cost=" << status.best_cost
                 << " elapsed=" << status.elapsed_seconds << 's';
            return line.str();
        }

        std::string toText(const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory, bool brief)
        {
            std::ostringstream line;
            const uint32_t n = trajectory.points._length;
            line << "trajectory joints=" << strings(trajectory.joint_names).dump() << " points=" << n;
            if (n > 0)
            {
                line << " duration=" << seconds(trajectory.points._buffer[n - 1].time_from_start) << 's';
            }
            if (!brief)
            {
                for (uint32_t i = 0; i < n; ++i)
                {
                    const auto &point = trajectory.points._buffer[i];
                    line << " t=" << seconds(point.time_from_start) << ':' << doubles(point.positions).dump();
                }
            }
            return line.str();
        }
    }  // namespace dds
}  // namespace gitstar
