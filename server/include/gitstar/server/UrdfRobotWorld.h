#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/server/LruByteCache.h"
#include "gitstar/server/PlanningWorld.h"
#include "gitstar/server/SceneGeometry.h"

namespace gitstar
{
    namespace server
    {
        /** Why a request's URDF cannot be used; the message already starts with "robot.urdf". */
        class UrdfRejected : public std::invalid_argument
        {
        public:
            using std::invalid_argument::invalid_argument;
        };

        /** Parses a request's URDF into a chain. The server reads no files, so collision meshes (which name
            files) are refused, as are URDFs without a movable joint. Throws UrdfRejected with the XML parser's
            or the chain builder's message. */
        robot::KinematicChainPtr parseRequestUrdf(const std::string &urdf);

        /** A URDF robot among a cached scene's obstacles, with self-collision checking. The scene is turned
            into the planner library's FCL geometry once, here; build this once per (scene, URDF) and share it. */
        PlanningWorldPtr makeUrdfRobotWorld(const SceneGeometryPtr &scene, robot::KinematicChainPtr chain,
                                            const std::string &urdfHash);

        /** Built URDF worlds by scene id and URDF content hash, so a repeated request neither re-parses the URDF
            nor rebuilds the scene's geometry, and workers keep their setups (the world keys are equal). */
        using UrdfWorldCache = LruByteCache<PlanningWorld>;
    }  // namespace server
}  // namespace gitstar
