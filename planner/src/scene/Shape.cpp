#include "gitstar/planner/scene/Shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gitstar/planner/scene/PaddedMesh.h"
#include "gitstar/planner/scene/PaddedOctree.h"

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            template <class... Ts>
            struct Overloaded : Ts...
            {
                using Ts::operator()...;
            };
            template <class... Ts>
            Overloaded(Ts...) -> Overloaded<Ts...>;
        }  // namespace

        Eigen::Isometry3d Pose::toIsometry() const
        {
            Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
            transform.linear() = orientation.toRotationMatrix();
            transform.translation() = position;
            return transform;
        }

        Pose Pose::fromIsometry(const Eigen::Isometry3d &transform)
        {
            Pose pose;
            pose.position = transform.translation();
            pose.orientation = Eigen::Quaterniond(transform.linear()).normalized();
            return pose;
        }

        std::string shapeTypeName(const ShapeGeometry &geometry)
        {
            return std::visit(Overloaded{[](const Box &) { return std::string("box"); },
                                         [](const Sphere &) { return std::string("sphere"); },
                                         [](const Cylinder &) { return std::string("cylinder"); },
                                         [](const Capsule &) { return std::string("capsule"); },
                                         [](const Cone &) { return std::string("cone"); },
                                         [](const Plane &) { return std::string("plane"); },
                                         [](const Halfspace &) { return std::string("halfspace"); },
                                         [](const Mesh &) { return std::string("mesh"); },
                                         [](const Octree &) { return std::string("octree"); }},
                              geometry);
        }

        ShapeGeometry padded(const ShapeGeometry &geometry, double padding)
        {
            if (padding == 0.0)
            {
                return geometry;
            }
            return std::visit(
                Overloaded{[&](const Box &box) -> ShapeGeometry
                           { return Box{box.size + Eigen::Vector3d::Constant(2.0 * padding)}; },
                           [&](const Sphere &sphere) -> ShapeGeometry { return Sphere{sphere.radius + padding}; },
                           [&](const Cylinder &cylinder) -> ShapeGeometry {
                               return Cylinder{cylinder.radius + padding, cylinder.length + 2.0 * padding};
                           },
                           [&](const Capsule &capsule) -> ShapeGeometry {
                               return Capsule{capsule.radius + padding, capsule.length};
                           },
                           // Growing base radius and height by the padding contains the offset cone.
                           [&](const Cone &cone) -> ShapeGeometry {
                               return Cone{cone.radius + 2.0 * padding, cone.length + 3.0 * padding};
                           },
                           [&](const Halfspace &halfspace) -> ShapeGeometry {
                               return Halfspace{halfspace.normal, halfspace.offset + padding};
                           },
                           [&](const Mesh &mesh) -> ShapeGeometry { return paddedMesh(mesh, padding); },
                           [&](const Octree &octree) -> ShapeGeometry { return paddedOctree(octree, padding); },
                           [&](const Plane &plane) -> ShapeGeometry { return plane; }},
                geometry);
        }

        double boundingRadius(const ShapeGeometry &geometry)
        {
            constexpr double infinity = std::numeric_limits<double>::infinity();
            return std::visit(
                Overloaded{[](const Box &box) { return 0.5 * box.size.norm(); },
                           [](const Sphere &sphere) { return sphere.radius; },
                           [](const Cylinder &c) { return std::hypot(c.radius, 0.5 * c.length); },
                           [](const Capsule &c) { return c.radius + 0.5 * c.length; },
                           [](const Cone &c) { return std::hypot(c.radius, 0.5 * c.length); },
                           [](const Plane &) { return infinity; }, [](const Halfspace &) { return infinity; },
                           [](const Mesh &mesh)
                           {
                               double radius = 0.0;
                               for (const auto &vertex : mesh.vertices)
                               {
                                   radius = std::max(radius, vertex.norm());
                               }
                               return radius;
                           },
                           [](const Octree &octree)
                           {
                               double radius = 0.0;
                               for (const auto &centre : octree.occupiedCentres)
                               {
                                   radius = std::max(radius, centre.norm());
                               }
                               return radius + 0.5 * std::sqrt(3.0) * octree.resolution;
                           }},
                geometry);
        }
    }  // namespace scene
}  // namespace gitstar
