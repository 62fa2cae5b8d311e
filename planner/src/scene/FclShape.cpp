#include "gitstar/planner/scene/FclShape.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/plane.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <octomap/OcTree.h>

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            std::shared_ptr<fcl::CollisionGeometryd> buildMesh(const Mesh &mesh, Eigen::AlignedBox3d &box)
            {
                if (mesh.triangles.empty() || mesh.vertices.size() < 3)
                {
                    throw std::invalid_argument("mesh needs at least 3 vertices and 1 triangle");
                }
                std::vector<fcl::Triangle> triangles;
                triangles.reserve(mesh.triangles.size());
                const int vertexCount = static_cast<int>(mesh.vertices.size());
                for (const auto &t : mesh.triangles)
                {
                    for (int index : t)
                    {
                        if (index < 0 || index >= vertexCount)
                        {
                            throw std::invalid_argument("mesh triangle index " + std::to_string(index) +
                                                        " out of range");
                        }
                    }
                    triangles.emplace_back(t[0], t[1], t[2]);
                }
                for (const auto &v : mesh.vertices)
                {
                    box.extend(v);
                }
                auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                model->beginModel(static_cast<int>(triangles.size()), vertexCount);
                model->addSubModel(mesh.vertices, triangles);
                model->endModel();
                model->computeLocalAABB();
                return model;
            }

            std::shared_ptr<fcl::CollisionGeometryd> buildOctree(const Octree &octree, Eigen::AlignedBox3d &box)
            {
                if (octree.occupiedCentres.empty())
                {
                    throw std::invalid_argument("octree has no occupied voxels");
                }
                auto tree = std::make_shared<octomap::OcTree>(octree.resolution);
                const float occupied = tree->getClampingThresMaxLog();
                const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * octree.resolution);
                for (const auto &c : octree.occupiedCentres)
                {
                    tree->setNodeValue(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                                        static_cast<float>(c.z())),
                                       occupied);
                    box.extend(c - half);
                    box.extend(c + half);
                }
                tree->updateInnerOccupancy();
                auto geometry = std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
                geometry->computeLocalAABB();
                return geometry;
            }
        }  // namespace

        FclShape::FclShape(const ShapeGeometry &geometry)
        {
            if (const auto *b = std::get_if<Box>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Boxd>(b->size);
                kind_ = Kind::Box;
                halfExtents_ = 0.5 * b->size;
            }
            else if (const auto *s = std::get_if<Sphere>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Sphered>(s->radius);
                kind_ = Kind::Sphere;
                radius_ = s->radius;
            }
            else if (const auto *c = std::get_if<Cylinder>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Cylinderd>(c->radius, c->length);
                kind_ = Kind::ZSegment;
                radius_ = c->radius;
                halfLength_ = 0.5 * c->length;
            }
            else if (const auto *cap = std::get_if<Capsule>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Capsuled>(cap->radius, cap->length);
                kind_ = Kind::ZSegment;
                radius_ = cap->radius;
                halfLength_ = 0.5 * cap->length;
            }
            else if (const auto *cone = std::get_if<Cone>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Coned>(cone->radius, cone->length);
                kind_ = Kind::ZSegment;
                radius_ = cone->radius;
                halfLength_ = 0.5 * cone->length;
            }
            else if (const auto *p = std::get_if<Plane>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Planed>(p->normal, p->offset);
            }
            else if (const auto *h = std::get_if<Halfspace>(&geometry))
            {
                geometry_ = std::make_shared<fcl::Halfspaced>(h->normal, h->offset);
            }
            else if (const auto *m = std::get_if<Mesh>(&geometry))
            {
                geometry_ = buildMesh(*m, localBox_);
                kind_ = Kind::Local;
            }
            else if (const auto *o = std::get_if<Octree>(&geometry))
            {
                geometry_ = buildOctree(*o, localBox_);
                kind_ = Kind::Local;
            }
            if (kind_ != Kind::Local && kind_ != Kind::Unbounded)
            {
                geometry_->computeLocalAABB();
            }
        }

        Eigen::AlignedBox3d FclShape::worldBox(const Eigen::Isometry3d &shapeToWorld) const
        {
            const Eigen::Vector3d centre = shapeToWorld.translation();
            const Eigen::Matrix3d &rotation = shapeToWorld.linear();
            switch (kind_)
            {
                case Kind::Box:
                {
                    const Eigen::Vector3d reach = rotation.cwiseAbs() * halfExtents_;
                    return Eigen::AlignedBox3d(centre - reach, centre + reach);
                }
                case Kind::Sphere:
                {
                    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius_);
                    return Eigen::AlignedBox3d(centre - reach, centre + reach);
                }
                case Kind::ZSegment:
                {
                    // The segment's end points spread by the radius contain the shape.
                    const Eigen::Vector3d reach =
                        rotation.col(2).cwiseAbs() * halfLength_ + Eigen::Vector3d::Constant(radius_);
                    return Eigen::AlignedBox3d(centre - reach, centre + reach);
                }
                case Kind::Local:
                {
                    const Eigen::Vector3d localCentre = localBox_.center();
                    const Eigen::Vector3d localHalf = 0.5 * localBox_.sizes();
                    const Eigen::Vector3d worldCentre = shapeToWorld * localCentre;
                    const Eigen::Vector3d reach = rotation.cwiseAbs() * localHalf;
                    return Eigen::AlignedBox3d(worldCentre - reach, worldCentre + reach);
                }
                case Kind::Unbounded:
                default:
                {
                    const double inf = std::numeric_limits<double>::infinity();
                    return Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf));
                }
            }
        }
    }  // namespace scene
}  // namespace gitstar
