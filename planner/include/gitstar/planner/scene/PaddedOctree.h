#pragma once

#include <cstddef>

#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace scene
    {
        /** Most voxels a padded octree may have; more is an error rather than gigabytes of voxels. */
        constexpr std::size_t kMaxPaddedOctreeVoxels = 4u << 20;

        /** The octree grown by padding metres (>= 0): the original voxels plus every voxel of the same grid
            whose cube comes within padding of an occupied cube (a Euclidean dilation). An octree has one voxel
            size on one grid, so the voxel boxes cannot be grown by an arbitrary padding; the dilation instead
            holds every point within padding of the occupied voxels, and at most one voxel edge more.
            Throws std::invalid_argument if padding is negative or the result would exceed
            kMaxPaddedOctreeVoxels. */
        Octree paddedOctree(const Octree &octree, double padding);
    }  // namespace scene
}  // namespace gitstar
