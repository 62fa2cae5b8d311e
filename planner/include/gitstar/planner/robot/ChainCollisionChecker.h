#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/scene/CollisionWorld.h"

namespace gitstar
{
    namespace robot
    {
        /** What a failed check hit, for messages and tests. */
        struct CollisionReport
        {
            bool collides{false};
            /** Robot link in contact. */
            std::string link;
            /** Scene object, or the other link for a self-collision. */
            std::string other;
            bool selfCollision{false};
        };

        /** One worker's collision checker for a chain in a scene. The chain and the scene geometry are shared
            and read-only; the FK buffers, shape poses and the CollisionWorld are this object's own,
            so checks allocate nothing and need no lock. Use one instance per thread.

            A check runs forward kinematics, bounds every link shape and the whole robot with boxes, keeps only
            scene shapes whose boxes meet the robot's box, and runs FCL's boolean narrow phase only on pairs
            whose boxes overlap: environment pairs first, then self pairs not in the allowed-collision matrix.
            Self pairs of two capsules or spheres are decided exactly by a segment-distance test instead of FCL's
            GJK, which is several times slower for them. */
        class ChainCollisionChecker
        {
        public:
            ChainCollisionChecker(KinematicChainPtr chain, scene::FclGeometryPtr geometry, bool selfCollision = true);

            ChainCollisionChecker(const ChainCollisionChecker &) = delete;
            ChainCollisionChecker &operator=(const ChainCollisionChecker &) = delete;

            /** True if the configuration q (chain->variableCount() values) is collision-free. Joint limits are
                not checked here (the state space enforces them). */
            bool isCollisionFree(const double *q);

            /** The same, saying what collides. */
            CollisionReport report(const double *q);

            /** Smallest distance from the robot to the scene (FCL distance; 0 if in contact). */
            double clearance(const double *q);

            /** Link-to-world transforms of the last check. */
            const std::vector<Eigen::Isometry3d> &linkTransforms() const { return linkToWorld_; }

            const KinematicChainPtr &chain() const { return chain_; }

            void setSelfCollision(bool enabled) { selfCollision_ = enabled; }

        private:
            /** FK, shape transforms and boxes; returns the box around the whole robot. */
            Eigen::AlignedBox3d place(const double *q);

            bool check(const double *q, CollisionReport *report);

            KinematicChainPtr chain_;
            scene::CollisionWorld world_;
            bool selfCollision_;
            std::vector<Eigen::Isometry3d> linkToWorld_;
            std::vector<Eigen::Isometry3d> shapeToWorld_;
            std::vector<Eigen::AlignedBox3d> shapeBoxes_;
            /** Per shape: radius of the capsule or sphere (negative for other shapes), half segment length, and
                the world segment end points of the last placement. */
            std::vector<double> sweptRadius_, halfLength_;
            std::vector<Eigen::Vector3d> segmentStart_, segmentEnd_;
            fcl::CollisionRequestd request_;
            fcl::CollisionResultd result_;
        };
    }  // namespace robot
}  // namespace gitstar
