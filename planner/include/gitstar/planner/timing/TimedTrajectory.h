#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace gitstar
{
    namespace timing
    {
        /** A joint trajectory sampled at increasing times. Column i of each matrix is point i, so its values are
            contiguous in memory and can be handed to a message without copying joint by joint. */
        struct TimedTrajectory
        {
            /** Joint positions, one row per joint, one column per point. */
            Eigen::MatrixXd positions;
            /** Joint velocities at each point. */
            Eigen::MatrixXd velocities;
            /** Joint accelerations at each point. */
            Eigen::MatrixXd accelerations;
            /** Seconds from the start of the motion to each point; strictly increasing, starting at 0. */
            std::vector<double> timeFromStart;

            /** Number of points. */
            std::size_t size() const { return timeFromStart.size(); }

            /** Number of joints. */
            std::size_t dof() const { return static_cast<std::size_t>(positions.rows()); }

            /** Time of the last point, 0 for an empty trajectory. */
            double duration() const { return timeFromStart.empty() ? 0.0 : timeFromStart.back(); }
        };
    }  // namespace timing
}  // namespace gitstar
