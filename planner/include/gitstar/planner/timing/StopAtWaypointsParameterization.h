#pragma once

#include <vector>

#include "gitstar/planner/timing/JointLimits.h"
#include "gitstar/planner/timing/TimedTrajectory.h"

namespace gitstar
{
    namespace timing
    {
        /** How densely StopAtWaypointsParameterization samples each segment. */
        struct SamplingOptions
        {
            /** Largest time between two consecutive points, in seconds, > 0. Phase boundaries (end of
                acceleration, start of deceleration) and waypoints are always points as well. */
            double maxSamplePeriod{0.1};
        };

        /** Times a joint path so that the robot stops at every waypoint and moves along each straight segment
            between them with one trapezoidal profile shared by all joints.

            Sharing the profile (phase synchronisation) keeps the motion exactly on the straight joint-space
            segment that the planner checked for collisions; per-joint profiles of equal duration would bend it.
            The shared path parameter is limited by the tightest joint: joint j moving by d_j bounds its speed by
            v_j / |d_j| and its acceleration by a_j / |d_j|. So no joint ever exceeds its (scaled) limits, and each
            segment is the fastest rest-to-rest motion along that line. Stopping at every waypoint is
            conservative: a blended profile (TOTG-like) would be faster but is future work. */
        class StopAtWaypointsParameterization
        {
        public:
            explicit StopAtWaypointsParameterization(SamplingOptions options = {});

            /** Times the path through waypoints (each with limits.maxVelocity.size() values). A waypoint within
                1e-12 of the previous kept one in every joint is merged into it, so that times stay strictly
                increasing. An empty path gives an
                empty trajectory, a single waypoint a one-point trajectory at t = 0.
                Throws std::invalid_argument naming the offending field: a waypoint of the wrong size or with a
                non-finite value, an invalid limit, or a scaling factor outside (0, 1]. */
            TimedTrajectory compute(const std::vector<std::vector<double>> &waypoints, const JointLimits &limits,
                                    const ScalingFactors &scaling = {}) const;

        private:
            SamplingOptions options_;
        };
    }  // namespace timing
}  // namespace gitstar
