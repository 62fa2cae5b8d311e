#pragma once

#include <cstddef>
#include <vector>

#include "gitstar/planner/problems/AlignedBox.h"

namespace gitstar
{
    namespace problems
    {
        /** A world of axis-aligned obstacles and anti-obstacles inside axis-aligned bounds.

            A point is valid iff it lies inside the bounds AND (inside some anti-obstacle OR inside no obstacle).
            All containment tests are inclusive.

            The boxes are stored in flat arrays, interleaved per dimension as lo0, hi0, lo1, hi1, ..., so that a
            check touches contiguous memory, exits at the first separating dimension and never allocates. The
            world is meant to be built once and then shared read-only (e.g. through std::shared_ptr<const
            BoxWorld>); isValid() is then safe to call from any number of threads. */
        class BoxWorld
        {
        public:
            /** A world with the given bounds and no boxes. Both vectors must have the same size, at least 1. */
            BoxWorld(std::vector<double> lowerBounds, std::vector<double> upperBounds);

            /** The unit hypercube [0, 1]^dimension without boxes. */
            static BoxWorld unitHypercube(unsigned int dimension);

            /** Adds a box of occupied space. Throws std::invalid_argument if its dimension differs. */
            void addObstacle(const AlignedBox &box);

            /** Adds a box of free space that overrides obstacles. Throws std::invalid_argument if its dimension
                differs. */
            void addAntiObstacle(const AlignedBox &box);

            /** The validity test on a raw point of dimension() coordinates. */
            bool isValid(const double *x) const
            {
                return isInBounds(x) && (!isInside(obstacles_, x) || isInside(antiObstacles_, x));
            }

            /** True if x is inside the bounds (inclusive). */
            bool isInBounds(const double *x) const
            {
                for (unsigned int d = 0u; d < dimension_; ++d)
                {
                    if (x[d] < lowerBounds_[d] || x[d] > upperBounds_[d])
                    {
                        return false;
                    }
                }
                return true;
            }

            /** True if x is inside at least one obstacle, regardless of anti-obstacles. */
            bool isInsideObstacle(const double *x) const { return isInside(obstacles_, x); }

            /** True if x is inside at least one anti-obstacle. */
            bool isInsideAntiObstacle(const double *x) const { return isInside(antiObstacles_, x); }

            /** Dimension of the world. */
            unsigned int dimension() const { return dimension_; }

            std::size_t obstacleCount() const { return obstacles_.size() / (2u * dimension_); }

            std::size_t antiObstacleCount() const { return antiObstacles_.size() / (2u * dimension_); }

            /** The i-th obstacle, as added. */
            AlignedBox obstacle(std::size_t i) const { return unpack(obstacles_, i); }

            /** The i-th anti-obstacle, as added. */
            AlignedBox antiObstacle(std::size_t i) const { return unpack(antiObstacles_, i); }

            const std::vector<double> &lowerBounds() const { return lowerBounds_; }

            const std::vector<double> &upperBounds() const { return upperBounds_; }

        private:
            bool isInside(const std::vector<double> &boxes, const double *x) const
            {
                const std::size_t stride = 2u * dimension_;
                const double *const end = boxes.data() + boxes.size();
                for (const double *box = boxes.data(); box != end; box += stride)
                {
                    unsigned int d = 0u;
                    while (d < dimension_ && x[d] >= box[2u * d] && x[d] <= box[2u * d + 1u])
                    {
                        ++d;
                    }
                    if (d == dimension_)
                    {
                        return true;
                    }
                }
                return false;
            }

            void append(std::vector<double> &boxes, const AlignedBox &box) const;

            AlignedBox unpack(const std::vector<double> &boxes, std::size_t i) const;

            unsigned int dimension_;
            std::vector<double> lowerBounds_;
            std::vector<double> upperBounds_;
            /** Interleaved lo/hi per dimension, 2 * dimension_ values per box. */
            std::vector<double> obstacles_;
            std::vector<double> antiObstacles_;
        };
    }  // namespace problems
}  // namespace gitstar
