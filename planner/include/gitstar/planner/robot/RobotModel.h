#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/scene/FclGeometry.h"
#include "gitstar/planner/scene/SceneFile.h"

namespace gitstar
{
    namespace robot
    {
        /** A robot in a scene, as OMPL sees it. Immutable and shareable; every SpaceInformation it makes owns
            its own validity checker (with its own collision buffers), so each one belongs to one thread. Always held
            by a shared_ptr (makeRobotModel), because the checkers it makes keep it alive. */
        class RobotModel : public std::enable_shared_from_this<RobotModel>
        {
        public:
            virtual ~RobotModel() = default;

            /** E.g. "chain gitstar_panda7 (7 joints)". */
            virtual std::string description() const = 0;

            /** Number of values in a state as written in scene files (start/goal). */
            virtual unsigned int valueCount() const = 0;

            /** A ready SpaceInformation: state space with bounds, validity checker and a StepMotionValidator at
                resolution metres. setup() has been called. */
            virtual ompl::base::SpaceInformationPtr makeSpaceInformation(double resolution) const = 0;

            /** Writes scene-file values into state. Throws std::invalid_argument on a wrong count or invalid
                values (e.g. a non-unit quaternion). */
            virtual void toState(const std::vector<double> &values, const ompl::base::SpaceInformation &si,
                                 ompl::base::State *state) const = 0;
        };

        using RobotModelPtr = std::shared_ptr<const RobotModel>;

        /** Builds the robot a scene file asks for, among the given scene geometry. package:// meshes are looked
            up in the spec's package_path, then in packagePath (what the tool took from its environment).
            Throws std::invalid_argument when the robot description is invalid (bad URDF, unknown link in
            allowed_collisions, a mesh that cannot be found, ...). */
        RobotModelPtr makeRobotModel(const scene::RobotSpec &spec, const scene::FclGeometryPtr &geometry,
                                     const std::string &baseDirectory = ".",
                                     const std::vector<std::string> &packagePath = {});
    }  // namespace robot
}  // namespace gitstar
