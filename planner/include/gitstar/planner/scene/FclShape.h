#pragma once

#include <memory>

#include <fcl/geometry/collision_geometry.h>
#include <Eigen/Geometry>

#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace scene
    {
        /** The FCL geometry of one shape (primitive, mesh BVH or octree), built once and then only read, so
            many workers may wrap it in their own fcl::CollisionObject at the same time. It also knows a tight
            world-frame bounding box, cheaper and tighter than FCL's bounding-sphere box for rotated shapes. */
        class FclShape
        {
        public:
            /** Builds the FCL geometry. Throws std::invalid_argument for a mesh or octree that FCL cannot use
                (no triangles, an index out of range, no voxels). */
            explicit FclShape(const ShapeGeometry &geometry);

            const std::shared_ptr<fcl::CollisionGeometryd> &geometry() const { return geometry_; }

            /** An axis-aligned box containing the shape placed at shapeToWorld. Unbounded for planes and half
                spaces. Allocation-free. */
            Eigen::AlignedBox3d worldBox(const Eigen::Isometry3d &shapeToWorld) const;

            /** True for planes and half spaces, whose box is all of space. */
            bool isUnbounded() const { return kind_ == Kind::Unbounded; }

        private:
            enum class Kind
            {
                Box,
                Sphere,
                ZSegment,  // cylinders, capsules and cones: a segment along z grown by a radius
                Local,     // meshes and octrees: transform the local box's corners
                Unbounded
            };

            std::shared_ptr<fcl::CollisionGeometryd> geometry_;
            Kind kind_{Kind::Unbounded};
            Eigen::Vector3d halfExtents_{Eigen::Vector3d::Zero()};
            double radius_{0.0};
            double halfLength_{0.0};
            Eigen::AlignedBox3d localBox_;
        };
    }  // namespace scene
}  // namespace gitstar
