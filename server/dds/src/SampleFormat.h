#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "gitstar/dds/PlanStatus.h"
#include "gitstar/dds/PlanUpdate.h"
#include "trajectory_msgs/msg/JointTrajectory.h"

namespace gitstar
{
    namespace dds
    {
        // How dds-echo prints received samples: one JSON object, or one line of text, per sample. The JSON
        // field names follow the CLI's `gitstar plan --format json` (seq, kind, code, cost, elapsed).

        nlohmann::json toJson(const gitstar_dds_PlanUpdate &update);
        nlohmann::json toJson(const gitstar_dds_PlanStatus &status);
        nlohmann::json toJson(const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory);

        /** brief leaves out the waypoints or trajectory points. */
        std::string toText(const gitstar_dds_PlanUpdate &update, bool brief);
        std::string toText(const gitstar_dds_PlanStatus &status);
        std::string toText(const trajectory_msgs_msg_dds__JointTrajectory_ &trajectory, bool brief);
    }  // namespace dds
}  // namespace gitstar
