#include "gitstar/planner/scene/CollisionWorld.h"

#include <limits>
#include <type_traits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace gitstar
{
    namespace scene
    {
        fcl::CollisionRequestd booleanCollisionRequest()
        {
            fcl::CollisionRequestd request;
            request.num_max_contacts = 1;
            request.enable_contact = false;
            request.gjk_solver_type = fcl::GST_INDEP;
            return request;
        }

        bool fclCollide(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &aToWorld,
                        const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &bToWorld,
                        const fcl::CollisionRequestd &request, fcl::CollisionResultd &result)
        {
            result.clear();
            return fcl::collide(&a, aToWorld, &b, bToWorld, request, result) > 0;
        }

        namespace
        {
            /** FCL 0.7 has no distance for planes and half spaces (it returns -1). Use the distance from the
                plane to the query's world box instead: exact for boxes, a lower bound for other shapes. */
            double unboundedDistance(const FclGeometry &world, const FclGeometry::Entry &entry,
                                     const fcl::CollisionGeometryd &query, const Eigen::Isometry3d &tf)
            {
                const auto *geometry = &query;
                // The query's local AABB transformed to the world gives a box containing it.
                const Eigen::Vector3d centre = tf * geometry->aabb_local.center();
                const Eigen::Vector3d half = 0.5 * (geometry->aabb_local.max_ - geometry->aabb_local.min_);
                const Eigen::Vector3d reach = tf.linear().cwiseAbs() * half;
                const ShapeGeometry &source = world.sourceGeometry(entry);
                const Eigen::Vector3d normal =
                    entry.shapeToWorld.linear() *
                    std::visit(
                        [](const auto &g) -> Eigen::Vector3d
                        {
                            using T = std::decay_t<decltype(g)>;
                            if constexpr (std::is_same_v<T, Plane> || std::is_same_v<T, Halfspace>)
                            {
                                return g.normal;
                            }
                            return Eigen::Vector3d::UnitZ();
                        },
                        source);
                double offset = 0.0;
                bool solid = true;
                if (const auto *p = std::get_if<Plane>(&source))
                {
                    offset = p->offset;
                    solid = false;
                }
                else if (const auto *h = std::get_if<Halfspace>(&source))
                {
                    offset = h->offset;
                }
                offset += normal.dot(entry.shapeToWorld.translation());
                const double centreHeight = normal.dot(centre) - offset;
                const double spread = normal.cwiseAbs().dot(reach);
                if (solid)
                {
                    return std::max(0.0, centreHeight - spread);
                }
                return std::max(0.0, std::abs(centreHeight) - spread);
            }
        }  // namespace

        CollisionWorld::CollisionWorld(FclGeometryPtr geometry)
            : geometry_(std::move(geometry)), request_(booleanCollisionRequest())
        {
            distanceRequest_.enable_nearest_points = false;
            distanceRequest_.gjk_solver_type = fcl::GST_INDEP;
            resetCandidates();
        }

        void CollisionWorld::resetCandidates()
        {
            candidates_.resize(geometry_->entries().size());
            for (std::size_t i = 0; i < candidates_.size(); ++i)
            {
                candidates_[i] = static_cast<std::uint32_t>(i);
            }
        }

        void CollisionWorld::restrictCandidates(const Eigen::AlignedBox3d &region)
        {
            // Capacity survives clear(), so after the first call this never allocates.
            candidates_.clear();
            const auto &entries = geometry_->entries();
            for (std::size_t i = 0; i < entries.size(); ++i)
            {
                if (entries[i].worldBox.intersects(region))
                {
                    candidates_.push_back(static_cast<std::uint32_t>(i));
                }
            }
        }

        bool CollisionWorld::collides(const fcl::CollisionGeometryd &query, const Eigen::Isometry3d &queryToWorld,
                                      const Eigen::AlignedBox3d &queryBox, std::size_t *hitEntry)
        {
            const auto &entries = geometry_->entries();
            for (std::uint32_t index : candidates_)
            {
                if (!entries[index].worldBox.intersects(queryBox))
                {
                    continue;
                }
                if (fclCollide(query, queryToWorld, *entries[index].shape.geometry(), entries[index].shapeToWorld,
                               request_, result_))
                {
                    if (hitEntry != nullptr)
                    {
                        *hitEntry = index;
                    }
                    return true;
                }
            }
            return false;
        }

        double CollisionWorld::distance(const fcl::CollisionGeometryd &query, const Eigen::Isometry3d &queryToWorld)
        {
            double best = std::numeric_limits<double>::infinity();
            const auto &entries = geometry_->entries();
            for (std::size_t i = 0; i < entries.size(); ++i)
            {
                double d = 0.0;
                if (entries[i].shape.isUnbounded())
                {
                    d = unboundedDistance(*geometry_, entries[i], query, queryToWorld);
                }
                else
                {
                    distanceResult_.clear();
                    d = fcl::distance(&query, queryToWorld, entries[i].shape.geometry().get(), entries[i].shapeToWorld,
                                      distanceRequest_, distanceResult_);
                }
                best = std::min(best, std::max(0.0, d));
                if (best == 0.0)
                {
                    break;
                }
            }
            return best;
        }
    }  // namespace scene
}  // namespace gitstar
