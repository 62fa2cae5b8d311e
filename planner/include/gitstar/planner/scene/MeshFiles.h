#pragma once

#include <string>

#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace scene
    {
        /** Reads every triangle of an STL, OBJ, DAE (or any other assimp format) file, with node transforms
            applied and each vertex multiplied by scale component-wise. Throws std::runtime_error if the file is
            missing, unreadable or has no triangles. */
        Mesh loadMeshFile(const std::string &path, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());

        /** Reads an OctoMap binary (.bt) file into its occupied voxels at the finest resolution. Throws
            std::runtime_error if the file is missing or unreadable. */
        Octree loadOctreeFile(const std::string &path);

        /** Voxelises a point cloud: every voxel of the given edge that contains a point becomes occupied. */
        Octree octreeFromPoints(const std::vector<Eigen::Vector3d> &points, double resolution);
    }  // namespace scene
}  // namespace gitstar
