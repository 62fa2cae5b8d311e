#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

namespace gitstar
{
    namespace scene
    {
        /** A rigid placement: position in metres plus a unit quaternion. */
        struct Pose
        {
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};
            Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};

            Eigen::Isometry3d toIsometry() const;
            static Pose fromIsometry(const Eigen::Isometry3d &transform);
        };

        /** Axis-aligned box centred on its frame; size holds the full side lengths. */
        struct Box
        {
            Eigen::Vector3d size{Eigen::Vector3d::Ones()};
        };

        struct Sphere
        {
            double radius{1.0};
        };

        /** Cylinder along the frame's z axis, centred on the origin. */
        struct Cylinder
        {
            double radius{1.0};
            double length{1.0};
        };

        /** Capsule along z: a cylinder of the given length, capped by hemispheres, so its total extent is
            length + 2 radius. */
        struct Capsule
        {
            double radius{1.0};
            double length{1.0};
        };

        /** Cone along z with its base at -length/2 and apex at +length/2. */
        struct Cone
        {
            double radius{1.0};
            double length{1.0};
        };

        /** The infinitely thin plane normal . x = offset (in the shape frame). */
        struct Plane
        {
            Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
            double offset{0.0};
        };

        /** The solid half space normal . x <= offset (in the shape frame). */
        struct Halfspace
        {
            Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
            double offset{0.0};
        };

        /** A triangle soup. Files are converted to this form when a scene is loaded, so a snapshot never refers
            to the file system and its hash covers the geometry itself. */
        struct Mesh
        {
            std::vector<Eigen::Vector3d> vertices;
            std::vector<std::array<int, 3>> triangles;
        };

        /** Occupied cubic voxels of an occupancy octree, given by their centres at the finest resolution. */
        struct Octree
        {
            double resolution{0.05};
            std::vector<Eigen::Vector3d> occupiedCentres;
        };

        using ShapeGeometry = std::variant<Box, Sphere, Cylinder, Capsule, Cone, Plane, Halfspace, Mesh, Octree>;

        /** One geometric primitive placed relative to the frame of the object that owns it. */
        struct Shape
        {
            ShapeGeometry geometry;
            Pose pose;
        };

        /** The type name used in scene files ("box", "mesh", ...). */
        std::string shapeTypeName(const ShapeGeometry &geometry);

        /** Grows a shape by padding metres, so that it holds every point within padding of the original:
            exactly for spheres, capsules and half spaces, by an enclosing shape of the same kind for boxes,
            cylinders and cones, by a vertex offset for meshes (paddedMesh, which says what it guarantees) and
            by a voxel dilation for octrees (paddedOctree). Thin planes are returned unchanged: a slab is not
            one of our shapes. padding 0 returns the shape unchanged. Throws std::invalid_argument for a
            negative padding of a mesh or octree, or an octree dilation that would be too large. */
        ShapeGeometry padded(const ShapeGeometry &geometry, double padding);

        /** Radius of a sphere about the shape frame's origin that contains the shape; infinite for planes and
            half spaces. */
        double boundingRadius(const ShapeGeometry &geometry);
    }  // namespace scene
}  // namespace gitstar
