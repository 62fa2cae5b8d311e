#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gitstar
{
    namespace robot
    {
        /** Name by which scene files ask for the built-in arm: `urdf: builtin:panda7`. */
        constexpr const char *builtinArmName = "builtin:panda7";

        /** URDF of our own 7-DoF arm with the Franka Panda's public (modified DH) kinematics and joint limits,
            and capsule/box collision shapes. Identical to planner/robots/gitstar_panda7.urdf. */
        std::string builtinArmUrdf();

        /** The arm's allowed-collision pairs beyond adjacent links: link pairs whose capsules overlap in every
            configuration (found by sampling 20,000 random configurations). */
        std::vector<std::pair<std::string, std::string>> builtinArmAllowedCollisions();
    }  // namespace robot
}  // namespace gitstar
