#pragma once

#include <map>
#include <string>

#include "gitstar/planner/timing/JointLimits.h"

namespace gitstar
{
    namespace timing
    {
        /** Limits keyed by joint name, as limitsForJoints() takes them. */
        using JointLimitTable = std::map<std::string, NamedJointLimit>;

        /** The velocity limit of every revolute and prismatic joint of a URDF (<limit velocity="...">);
            continuous joints too when they state one. URDF has no acceleration limits, so those fields are 0 and
            must come from overrides. Throws std::invalid_argument if the text is not a valid URDF. */
        JointLimitTable readUrdfJointLimits(const std::string &urdfXml);

        /** Reads limits in MoveIt's joint_limits.yaml layout:
                joint_limits:
                  panda_joint1: {has_velocity_limits: true, max_velocity: 2.0,
                                 has_acceleration_limits: true, max_acceleration: 10.0}
            A has_*_limits flag that is false (or a missing value) leaves that field 0, i.e. "keep the base
            value". Throws std::invalid_argument naming the joint and field on a malformed document. */
        JointLimitTable parseJointLimitsYaml(const std::string &yamlText);

        /** Acceleration limits of the built-in 7-DoF arm (the Franka Panda's published values), as overrides
            for the velocity limits in its URDF. */
        JointLimitTable builtinArmAccelerationLimits();
    }  // namespace timing
}  // namespace gitstar
