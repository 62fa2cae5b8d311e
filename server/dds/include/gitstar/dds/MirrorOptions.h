#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "gitstar/planner/timing/StopAtWaypointsParameterization.h"

namespace gitstar
{
    namespace dds
    {
        /** Configuration of a DdsMirror; the server maps its --dds-* flags onto it. */
        struct MirrorOptions
        {
            /** DDS domain id (ROS_DOMAIN_ID on the ROS 2 side); Cyclone's default port mapping allows 0..230. */
            std::uint32_t domainId{0};
            std::string planUpdatesTopic{"gitstar/plan_updates"};
            std::string planStatusTopic{"gitstar/plan_status"};
            /** Publish timed trajectories for ROS 2 controllers at all. */
            bool publishTrajectories{true};
            /** DDS name of the trajectory topic: "rt" + the ROS topic name, so the default is what a ROS 2 node
                sees as /gitstar/joint_trajectory. */
            std::string trajectoryTopic{"rt/gitstar/joint_trajectory"};
            /** header.frame_id of published trajectories. */
            std::string frameId;
            /** Samples kept per plan in the plan_updates writer's history for slow readers. */
            std::int32_t updateHistoryDepth{64};
            /** Plans whose instances stay registered (and whose status stays available to late joiners); older
                ones are unregistered so that memory stays bounded on a long-running server. */
            std::size_t retainedPlans{256};
            /** Longest time a publish may block on a reliable writer whose readers do not keep up; after it the
                sample is dropped and counted as a publish error. */
            std::chrono::milliseconds maxBlocking{20};
            /** Sampling of the timed trajectory. */
            timing::SamplingOptions sampling;
        };
    }  // namespace dds
}  // namespace gitstar
