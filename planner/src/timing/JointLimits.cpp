#include "gitstar/planner/timing/JointLimits.h"

#include <cmath>
#include <stdexcept>

namespace gitstar
{
    namespace timing
    {
        namespace
        {
            void validateBounds(const std::vector<double> &values, std::size_t dof, const char *field)
            {
                if (values.size() != dof)
                {
                    throw std::invalid_argument(std::string(field) + " has " + std::to_string(values.size()) +
                                                " values, expected one per joint (" + std::to_string(dof) + ")");
                }
                for (std::size_t i = 0; i < values.size(); ++i)
                {
                    if (!std::isfinite(values[i]) || values[i] <= 0.0)
                    {
                        throw std::invalid_argument(std::string(field) + "[" + std::to_string(i) +
                                                    "] must be finite and positive, got " + std::to_string(values[i]));
                    }
                }
            }

            void validateFactor(double factor, const char *field)
            {
                // Written so that NaN fails too.
                if (!(factor > 0.0 && factor <= 1.0))
                {
                    throw std::invalid_argument(std::string(field) + " must lie in (0, 1], got " +
                                                std::to_string(factor));
                }
            }
        }  // namespace

        void validateLimits(const JointLimits &limits, std::size_t dof)
        {
            validateBounds(limits.maxVelocity, dof, "max_velocity");
            validateBounds(limits.maxAcceleration, dof, "max_acceleration");
        }

        void validateScaling(const ScalingFactors &scaling)
        {
            validateFactor(scaling.velocity, "velocity_scaling");
            validateFactor(scaling.acceleration, "acceleration_scaling");
        }

        JointLimits scaledLimits(const JointLimits &limits, const ScalingFactors &scaling)
        {
            validateLimits(limits, limits.maxVelocity.size());
            validateScaling(scaling);
            JointLimits scaled = limits;
            for (double &v : scaled.maxVelocity)
            {
                v *= scaling.velocity;
            }
            for (double &a : scaled.maxAcceleration)
            {
                a *= scaling.acceleration;
            }
            return scaled;
        }

        JointLimits limitsForJoints(const std::vector<std::string> &jointNames,
                                    const std::map<std::string, NamedJointLimit> &base,
                                    const std::map<std::string, NamedJointLimit> &overrides)
        {
            JointLimits limits;
            limits.maxVelocity.reserve(jointNames.size());
            limits.maxAcceleration.reserve(jointNames.size());
            for (const std::string &name : jointNames)
            {
                NamedJointLimit merged;
                if (const auto it = base.find(name); it != base.end())
                {
                    merged = it->second;
                }
                if (const auto it = overrides.find(name); it != overrides.end())
                {
                    if (it->second.maxVelocity > 0.0)
                    {
                        merged.maxVelocity = it->second.maxVelocity;
                    }
                    if (it->second.maxAcceleration > 0.0)
                    {
                        merged.maxAcceleration = it->second.maxAcceleration;
                    }
                }
                if (!std::isfinite(merged.maxVelocity) || merged.maxVelocity <= 0.0)
                {
                    throw std::invalid_argument("joint '" + name + "' has no positive velocity limit");
                }
                if (!std::isfinite(merged.maxAcceleration) || merged.maxAcceleration <= 0.0)
                {
                    throw std::invalid_argument("joint '" + name + "' has no positive acceleration limit");
                }
                limits.maxVelocity.push_back(merged.maxVelocity);
                limits.maxAcceleration.push_back(merged.maxAcceleration);
            }
            return limits;
        }
    }  // namespace timing
}  // namespace gitstar
