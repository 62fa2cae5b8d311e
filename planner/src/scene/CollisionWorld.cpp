#include "gitstar/planner/scene/CollisionWorld.h"

#include <limits>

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

        bool fclCollide(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b,
                        const fcl::CollisionRequestd &request, fcl::CollisionResultd &result)
        {
            result.clear();
            return fcl::collide(&a, &b, request, result) > 0;
        }

        CollisionWorld::CollisionWorld(FclGeometryPtr geometry)
            : geometry_(std::move(geometry)), request_(booleanCollisionRequest())
        {
            const auto &entries = geometry_->entries();
            objects_.reserve(entries.size());
            for (const auto &entry : entries)
            {
                auto object = std::make_unique<fcl::CollisionObjectd>(entry.shape.geometry());
                object->setTransform(entry.shapeToWorld);
                object->computeAABB();
                objects_.push_back(std::move(object));
            }
            distanceRequest_.enable_nearest_points = false;
            distanceRequest_.gjk_solver_type = fcl::GST_INDEP;
            resetCandidates();
        }

        void CollisionWorld::resetCandidates()
        {
            candidates_.resize(objects_.size());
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

        bool CollisionWorld::collides(const fcl::CollisionObjectd &query, const Eigen::AlignedBox3d &queryBox,
                                      std::size_t *hitEntry)
        {
            const auto &entries = geometry_->entries();
            for (std::uint32_t index : candidates_)
            {
                if (!entries[index].worldBox.intersects(queryBox))
                {
                    continue;
                }
                if (fclCollide(query, *objects_[index], request_, result_))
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

        double CollisionWorld::distance(const fcl::CollisionObjectd &query)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const auto &object : objects_)
            {
                distanceResult_.clear();
                const double d = fcl::distance(&query, object.get(), distanceRequest_, distanceResult_);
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
