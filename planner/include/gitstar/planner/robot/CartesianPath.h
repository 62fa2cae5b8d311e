#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gitstar/planner/robot/KinematicChain.h"

namespace gitstar
{
    namespace robot
    {
        /** How finely followStraightLine() walks and reports the line, in metres of link travel. */
        struct StraightLineOptions
        {
            /** Step between two inverse-kinematics targets; small steps keep the solution on one branch. */
            double ikStep{0.001};
            /** Distance between two reported configurations. */
            double waypointSpacing{0.005};
            /** Largest position and orientation error (metres, radians) a solved step may leave. */
            double tolerance{1e-6};
        };

        /** Joint configurations that move one link's origin along a straight line in the world while its
            orientation stays fixed, as a Cartesian approach or retreat of MoveIt does: the first entry is
            `from`, the others lie every waypointSpacing along `displacement` (metres, world frame), the last
            exactly at its end. Each step is a damped least-squares solve started from the previous step, so the
            configurations change continuously and stay near `from`.

            Throws std::invalid_argument when the link cannot follow the line: it would leave a joint's limits,
            the chain is singular along the line (a step does not converge) or the solution jumps. The message
            says how far along the line that happened. */
        std::vector<std::vector<double>> followStraightLine(const KinematicChain &chain,
                                                            const std::vector<double> &from, std::size_t link,
                                                            const Eigen::Vector3d &displacement,
                                                            const StraightLineOptions &options = {});
    }  // namespace robot
}  // namespace gitstar
