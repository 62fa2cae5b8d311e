#pragma once

#include <Eigen/Core>

namespace gitstar
{
    namespace scene
    {
        /** Squared distance between the segments [p1, q1] and [p2, q2] (degenerate segments allowed). The
            capsule-capsule fast path of the robot checkers is built on it, because FCL runs GJK for that pair
            and capsules are most of a robot's links. */
        double segmentDistanceSquared(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, const Eigen::Vector3d &p2,
                                      const Eigen::Vector3d &q2);

        /** True if two capsules (segment end points and radii) touch or overlap. */
        inline bool capsulesIntersect(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, double r1,
                                      const Eigen::Vector3d &p2, const Eigen::Vector3d &q2, double r2)
        {
            const double reach = r1 + r2;
            return segmentDistanceSquared(p1, q1, p2, q2) <= reach * reach;
        }
    }  // namespace scene
}  // namespace gitstar
