#pragma once

#include <chrono>
#include <cstdint>

#include "gitstar/dds/Qos.h"

namespace gitstar
{
    namespace dds
    {
        /** The QoS of each mirrored topic, shared by the mirror's writers and dds-echo's readers so that they
            always match. */
        namespace qos
        {
            /** plan_updates writer: RELIABLE, VOLATILE, KEEP_LAST depth per plan. */
            Qos planUpdatesWriter(std::int32_t depth, std::chrono::nanoseconds maxBlocking);
            /** plan_updates reader: RELIABLE, VOLATILE, KEEP_LAST depth per plan. */
            Qos planUpdatesReader(std::int32_t depth);
            /** plan_status writer and reader: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per plan. */
            Qos planStatusWriter(std::chrono::nanoseconds maxBlocking);
            Qos planStatusReader();
            /** What a ROS 2 joint_trajectory_controller subscribes with through rmw_cyclonedds_cpp
                (SystemDefaultsQoS): RELIABLE, VOLATILE, KEEP_LAST 1, plain CDR. */
            Qos rosTrajectoryWriter(std::chrono::nanoseconds maxBlocking);
            Qos rosTrajectoryReader();
        }  // namespace qos
    }      // namespace dds
}  // namespace gitstar
