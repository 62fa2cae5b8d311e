#include "gitstar/planner/timing/RobotJointLimits.h"

#include <cmath>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

namespace gitstar
{
    namespace timing
    {
        JointLimitTable readUrdfJointLimits(const std::string &urdfXml)
        {
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdfXml);
            if (!model)
            {
                throw std::invalid_argument("joint limits: the URDF does not parse");
            }
            JointLimitTable table;
            for (const auto &entry : model->joints_)
            {
                const urdf::JointSharedPtr &joint = entry.second;
                if (!joint || joint->type == urdf::Joint::FIXED || joint->type == urdf::Joint::FLOATING ||
                    joint->type == urdf::Joint::PLANAR)
                {
                    continue;
                }
                NamedJointLimit limit;
                if (joint->limits && std::isfinite(joint->limits->velocity) && joint->limits->velocity > 0.0)
                {
                    limit.maxVelocity = joint->limits->velocity;
                }
                table[entry.first] = limit;
            }
            return table;
        }

        namespace
        {
            /** The value of key if the flag allows it; 0 ("not stated") otherwise. */
            double readLimit(const YAML::Node &node, const std::string &joint, const char *flag, const char *key)
            {
                if (node[flag] && !node[flag].as<bool>())
                {
                    return 0.0;
                }
                if (!node[key])
                {
                    return 0.0;
                }
                const double value = node[key].as<double>();
                if (!std::isfinite(value) || value <= 0.0)
                {
                    throw std::invalid_argument("joint_limits." + joint + "." + key + " must be finite and positive");
                }
                return value;
            }
        }  // namespace

        JointLimitTable parseJointLimitsYaml(const std::string &yamlText)
        {
            JointLimitTable table;
            try
            {
                const YAML::Node root = YAML::Load(yamlText);
                const YAML::Node limits = root["joint_limits"];
                if (!limits || !limits.IsMap())
                {
                    throw std::invalid_argument("joint_limits: expected a map of joint names");
                }
                for (const auto &entry : limits)
                {
                    const std::string joint = entry.first.as<std::string>();
                    if (!entry.second.IsMap())
                    {
                        throw std::invalid_argument("joint_limits." + joint + ": expected a map");
                    }
                    NamedJointLimit limit;
                    limit.maxVelocity = readLimit(entry.second, joint, "has_velocity_limits", "max_velocity");
                    limit.maxAcceleration =
                        readLimit(entry.second, joint, "has_acceleration_limits", "max_acceleration");
                    table[joint] = limit;
                }
            }
            catch (const YAML::Exception &e)
            {
                throw std::invalid_argument(std::string("joint_limits: ") + e.what());
            }
            return table;
        }

        JointLimitTable builtinArmAccelerationLimits()
        {
            const double accelerations[] = {15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0};
            JointLimitTable table;
            for (int i = 0; i < 7; ++i)
            {
                table["panda_joint" + std::to_string(i + 1)] = NamedJointLimit{0.0, accelerations[i]};
            }
            return table;
        }
    }  // namespace timing
}  // namespace gitstar
