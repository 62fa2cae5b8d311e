#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include "gitstar/planner/scene/FclGeometry.h"

namespace gitstar
{
    namespace scene
    {
        /** One worker's view of a shared FclGeometry: its own candidate list and request/result buffers. It
            calls FCL's geometry-plus-transform overloads, which only read the shared geometry (constructing an
            fcl::CollisionObject would write the geometry's local box, a data race between workers). Queries mutate only
           this object, so workers on one scene need no lock; a CollisionWorld itself must stay on one thread.

            Queries are boolean and stop at the first contact. Before any narrow phase a query's world box is
            tested against every candidate's box; restrictCandidates() first shrinks the candidates to those
            that overlap a region, e.g. the box around a whole robot, so that per-shape scans stay short. */
        class CollisionWorld
        {
        public:
            explicit CollisionWorld(FclGeometryPtr geometry);

            CollisionWorld(const CollisionWorld &) = delete;
            CollisionWorld &operator=(const CollisionWorld &) = delete;

            const FclGeometryPtr &geometry() const { return geometry_; }

            /** Keeps as candidates only the entries whose boxes overlap region (unbounded entries always). */
            void restrictCandidates(const Eigen::AlignedBox3d &region);

            /** Makes every entry a candidate again. */
            void resetCandidates();

            /** True if query (its transform already set) touches or penetrates a candidate. queryBox is its
                world box. When it collides and hitEntry is non-null, *hitEntry is the entry index. */
            bool collides(const fcl::CollisionGeometryd &query, const Eigen::Isometry3d &queryToWorld,
                          const Eigen::AlignedBox3d &queryBox, std::size_t *hitEntry = nullptr);

            /** Smallest distance between query and any entry (not only candidates), 0 if they intersect. */
            double distance(const fcl::CollisionGeometryd &query, const Eigen::Isometry3d &queryToWorld);

        private:
            FclGeometryPtr geometry_;
            std::vector<std::uint32_t> candidates_;
            fcl::CollisionRequestd request_;
            fcl::CollisionResultd result_;
            fcl::DistanceRequestd distanceRequest_;
            fcl::DistanceResultd distanceResult_;
        };

        /** The collision request every checker uses: boolean, one contact, no contact data. */
        fcl::CollisionRequestd booleanCollisionRequest();

        /** True if the two placed geometries collide; result is cleared first. Reads the geometries only. */
        bool fclCollide(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &aToWorld,
                        const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &bToWorld,
                        const fcl::CollisionRequestd &request, fcl::CollisionResultd &result);
    }  // namespace scene
}  // namespace gitstar
