#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace gitstar
{
    namespace timing
    {
        /** Kinematic limits of each joint of a path, in the joint's own units (rad or m per second, per second
            squared). Index i describes the joint in column i of every waypoint. */
        struct JointLimits
        {
            /** Largest speed of each joint, > 0. */
            std::vector<double> maxVelocity;
            /** Largest acceleration (and deceleration) magnitude of each joint, > 0. */
            std::vector<double> maxAcceleration;
        };

        /** MoveIt-style factors in (0, 1] that scale a robot's limits for one request, so that a user can ask
            for a slower motion without editing the robot model. */
        struct ScalingFactors
        {
            double velocity{1.0};
            double acceleration{1.0};
        };

        /** The limits of one named joint, as a robot model or an override file states them. */
        struct NamedJointLimit
        {
            double maxVelocity{0.0};
            double maxAcceleration{0.0};
        };

        /** Throws std::invalid_argument naming the field ("max_velocity[2]", "max_acceleration", ...) unless the
            limits describe exactly dof joints with finite, positive values. */
        void validateLimits(const JointLimits &limits, std::size_t dof);

        /** Throws std::invalid_argument naming "velocity_scaling" or "acceleration_scaling" unless both factors
            lie in (0, 1]. */
        void validateScaling(const ScalingFactors &scaling);

        /** The limits multiplied by the scaling factors; validates both first. */
        JointLimits scaledLimits(const JointLimits &limits, const ScalingFactors &scaling);

        /** Picks the limits of the named joints, in that order, from a table keyed by joint name. Entries of
            overrides replace those of the base table field by field (a zero field keeps the base value), so a
            deployment can tighten a URDF's velocity or add the acceleration limits that URDF cannot express.
            Throws std::invalid_argument naming the first joint that lacks a positive velocity or acceleration. */
        JointLimits limitsForJoints(const std::vector<std::string> &jointNames,
                                    const std::map<std::string, NamedJointLimit> &base,
                                    const std::map<std::string, NamedJointLimit> &overrides = {});
    }  // namespace timing
}  // namespace gitstar
