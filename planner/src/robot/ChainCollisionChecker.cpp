#include "gitstar/planner/robot/ChainCollisionChecker.h"

#include <limits>

#include "gitstar/planner/scene/SegmentDistance.h"

namespace gitstar
{
    namespace robot
    {
        ChainCollisionChecker::ChainCollisionChecker(KinematicChainPtr chain, scene::FclGeometryPtr geometry,
                                                     bool selfCollision)
            : chain_(std::move(chain)),
              world_(std::move(geometry)),
              selfCollision_(selfCollision),
              linkToWorld_(chain_->links().size(), Eigen::Isometry3d::Identity()),
              shapeBoxes_(chain_->shapes().size()),
              request_(scene::booleanCollisionRequest())
        {
            for (const auto &shape : chain_->shapes())
            {
                double radius = -1.0, halfLength = 0.0;
                if (const auto *capsule = std::get_if<scene::Capsule>(&shape.geometry))
                {
                    radius = capsule->radius;
                    halfLength = 0.5 * capsule->length;
                }
                else if (const auto *sphere = std::get_if<scene::Sphere>(&shape.geometry))
                {
                    radius = sphere->radius;
                }
                sweptRadius_.push_back(radius);
                halfLength_.push_back(halfLength);
            }
            shapeToWorld_.resize(chain_->shapes().size(), Eigen::Isometry3d::Identity());
            segmentStart_.resize(chain_->shapes().size());
            segmentEnd_.resize(chain_->shapes().size());
        }

        Eigen::AlignedBox3d ChainCollisionChecker::place(const double *q)
        {
            chain_->forwardKinematics(q, linkToWorld_.data());
            Eigen::AlignedBox3d robotBox;
            const auto &shapes = chain_->shapes();
            for (std::size_t i = 0; i < shapes.size(); ++i)
            {
                const Eigen::Isometry3d &shapeToWorld = shapeToWorld_[i] =
                    linkToWorld_[shapes[i].link] * shapes[i].origin;
                shapeBoxes_[i] = shapes[i].fcl->worldBox(shapeToWorld);
                const Eigen::Vector3d axis = shapeToWorld.linear().col(2) * halfLength_[i];
                segmentStart_[i] = shapeToWorld.translation() - axis;
                segmentEnd_[i] = shapeToWorld.translation() + axis;
                robotBox.extend(shapeBoxes_[i]);
            }
            return robotBox;
        }

        bool ChainCollisionChecker::check(const double *q, CollisionReport *report)
        {
            const Eigen::AlignedBox3d robotBox = place(q);
            world_.restrictCandidates(robotBox);
            const auto &shapes = chain_->shapes();
            std::size_t hit = 0;
            for (std::size_t i = 0; i < shapes.size(); ++i)
            {
                if (world_.collides(*shapes[i].fcl->geometry(), shapeToWorld_[i], shapeBoxes_[i],
                                    report != nullptr ? &hit : nullptr))
                {
                    if (report != nullptr)
                    {
                        const auto &geometry = *world_.geometry();
                        *report = CollisionReport{true, chain_->links()[shapes[i].link].name,
                                                  geometry.objectName(geometry.entries()[hit]), false};
                    }
                    return false;
                }
            }
            if (selfCollision_)
            {
                for (const auto &[a, b] : chain_->selfCheckPairs())
                {
                    if (!shapeBoxes_[a].intersects(shapeBoxes_[b]))
                    {
                        continue;
                    }
                    const bool swept = sweptRadius_[a] >= 0.0 && sweptRadius_[b] >= 0.0;
                    const bool hit =
                        swept ? scene::capsulesIntersect(segmentStart_[a], segmentEnd_[a], sweptRadius_[a],
                                                         segmentStart_[b], segmentEnd_[b], sweptRadius_[b])
                              : scene::fclCollide(*shapes[a].fcl->geometry(), shapeToWorld_[a],
                                                  *shapes[b].fcl->geometry(), shapeToWorld_[b], request_, result_);
                    if (hit)
                    {
                        if (report != nullptr)
                        {
                            *report = CollisionReport{true, chain_->links()[shapes[a].link].name,
                                                      chain_->links()[shapes[b].link].name, true};
                        }
                        return false;
                    }
                }
            }
            return true;
        }

        bool ChainCollisionChecker::isCollisionFree(const double *q)
        {
            return check(q, nullptr);
        }

        CollisionReport ChainCollisionChecker::report(const double *q)
        {
            CollisionReport result;
            check(q, &result);
            return result;
        }

        double ChainCollisionChecker::clearance(const double *q)
        {
            place(q);
            double best = std::numeric_limits<double>::infinity();
            const auto &shapes = chain_->shapes();
            for (std::size_t i = 0; i < shapes.size(); ++i)
            {
                best = std::min(best, world_.distance(*shapes[i].fcl->geometry(), shapeToWorld_[i]));
            }
            return best;
        }
    }  // namespace robot
}  // namespace gitstar
