#include "gitstar/planner/scene/PaddedOctree.h"

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace gitstar
{
    namespace scene
    {
        Octree paddedOctree(const Octree &octree, double padding)
        {
            if (!(padding >= 0.0) || !std::isfinite(padding))
            {
                throw std::invalid_argument("octree padding must be a non-negative number");
            }
            if (padding == 0.0 || octree.occupiedCentres.empty() || !(octree.resolution > 0.0))
            {
                return octree;
            }
            const double edge = octree.resolution;
            const double steps = std::ceil(padding / edge);
            // Beyond this the offset table alone has over a million entries.
            if (steps > 64.0)
            {
                throw std::invalid_argument("octree padding " + std::to_string(padding) +
                                            " is more than 64 voxel edges");
            }
            const int reach = static_cast<int>(steps);

            // Offsets (in voxels) of the cubes that come within padding of a cube: the gap between two cubes
            // i voxels apart along an axis is (|i| - 1) edges.
            std::vector<std::array<int, 3>> offsets;
            for (int i = -reach; i <= reach; ++i)
            {
                for (int j = -reach; j <= reach; ++j)
                {
                    for (int k = -reach; k <= reach; ++k)
                    {
                        double gapSquared = 0.0;
                        for (int a : {i, j, k})
                        {
                            const double gap = std::max(std::abs(a) - 1, 0) * edge;
                            gapSquared += gap * gap;
                        }
                        if (gapSquared < padding * padding)
                        {
                            offsets.push_back({i, j, k});
                        }
                    }
                }
            }

            // Grid cells relative to the first centre, so that centres on any grid offset are kept exactly.
            const Eigen::Vector3d origin = octree.occupiedCentres.front();
            std::set<std::array<long long, 3>> cells;
            for (const auto &centre : octree.occupiedCentres)
            {
                const Eigen::Vector3d cell = ((centre - origin) / edge).array().round();
                for (const auto &offset : offsets)
                {
                    cells.insert({static_cast<long long>(cell.x()) + offset[0],
                                  static_cast<long long>(cell.y()) + offset[1],
                                  static_cast<long long>(cell.z()) + offset[2]});
                    if (cells.size() > kMaxPaddedOctreeVoxels)
                    {
                        throw std::invalid_argument("octree padding " + std::to_string(padding) +
                                                    " would make more than " + std::to_string(kMaxPaddedOctreeVoxels) +
                                                    " voxels");
                    }
                }
            }
            Octree result;
            result.resolution = edge;
            result.occupiedCentres.reserve(cells.size());
            for (const auto &cell : cells)
            {
                result.occupiedCentres.push_back(origin + edge * Eigen::Vector3d(static_cast<double>(cell[0]),
                                                                                 static_cast<double>(cell[1]),
                                                                                 static_cast<double>(cell[2])));
            }
            return result;
        }
    }  // namespace scene
}  // namespace gitstar
