#include "gitstar/planner/robot/RobotModel.h"

#include <stdexcept>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/robot/PointRobot.h"
#include "gitstar/planner/robot/RigidBodyRobot.h"

namespace gitstar
{
    namespace robot
    {
        RobotModelPtr makeRobotModel(const scene::RobotSpec &spec, const scene::FclGeometryPtr &geometry,
                                     const std::string &baseDirectory, const std::vector<std::string> &packagePath)
        {
            if (spec.type == "chain")
            {
                ChainOptions options;
                options.base = spec.base.toIsometry();
                options.padding = spec.padding;
                options.allowedCollisions = spec.allowedCollisions;
                options.meshDirectory = baseDirectory;
                options.packagePath = spec.packagePath;
                options.packagePath.insert(options.packagePath.end(), packagePath.begin(), packagePath.end());
                const bool builtin = spec.urdfSource == builtinArmName;
                if (builtin)
                {
                    for (auto &pair : builtinArmAllowedCollisions())
                    {
                        options.allowedCollisions.push_back(pair);
                    }
                }
                return std::make_shared<ChainRobot>(
                    KinematicChain::fromUrdf(builtin ? builtinArmUrdf() : spec.urdfXml, options), geometry,
                    spec.selfCollision);
            }
            if (spec.type == "rigid_body")
            {
                return std::make_shared<RigidBodyRobot>(spec, geometry);
            }
            if (spec.type == "point")
            {
                return std::make_shared<PointRobot>(spec);
            }
            throw std::invalid_argument("robot: unknown type '" + spec.type + "'");
        }
    }  // namespace robot
}  // namespace gitstar
