#pragma once

#include <cstddef>
#include <vector>

#include "gitstar/planner/problems/AlignedBox.h"
#include "gitstar/planner/problems/BoxSet.h"

namespace gitstar
{
    namespace problems
    {
        /** A world of axis-aligned obstacles and anti-obstacles inside axis-aligned bounds.

            A point is valid iff it lies inside the bounds AND (inside some anti-obstacle OR inside no obstacle).
            All containment tests are inclusive. Obstacles and anti-obstacles are BoxSets (flat, bucketed, early
            exit, no allocation per query), and anti-obstacles are only consulted for points inside an obstacle.

            The world is meant to be built once and then shared read-only (e.g. through std::shared_ptr<const
            BoxWorld>); the queries are then safe to call from any number of threads. */
        class BoxWorld
        {
        public:
            /** A world with the given bounds and no boxes. Both vectors must have the same size, at least 1. */
            BoxWorld(std::vector<double> lowerBounds, std::vector<double> upperBounds);

            /** The unit hypercube [0, 1]^dimension without boxes. */
            static BoxWorld unitHypercube(unsigned int dimension);

            /** Adds a box of occupied space. Throws std::invalid_argument if its dimension differs. */
            void addObstacle(const AlignedBox &box) { obstacles_.add(box); }

            /** Adds a box of free space that overrides obstacles. Throws std::invalid_argument if its dimension
                differs. */
            void addAntiObstacle(const AlignedBox &box) { antiObstacles_.add(box); }

            /** The validity test on a raw point of dimension() coordinates. */
            bool isValid(const double *x) const
            {
                return isInBounds(x) && (!obstacles_.contains(x) || antiObstacles_.contains(x));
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
            bool isInsideObstacle(const double *x) const { return obstacles_.contains(x); }

            /** True if x is inside at least one anti-obstacle. */
            bool isInsideAntiObstacle(const double *x) const { return antiObstacles_.contains(x); }

            /** Dimension of the world. */
            unsigned int dimension() const { return dimension_; }

            std::size_t obstacleCount() const { return obstacles_.size(); }

            std::size_t antiObstacleCount() const { return antiObstacles_.size(); }

            /** The i-th obstacle, as added. */
            AlignedBox obstacle(std::size_t i) const { return obstacles_.box(i); }

            /** The i-th anti-obstacle, as added. */
            AlignedBox antiObstacle(std::size_t i) const { return antiObstacles_.box(i); }

            const std::vector<double> &lowerBounds() const { return lowerBounds_; }

            const std::vector<double> &upperBounds() const { return upperBounds_; }

        private:
            unsigned int dimension_;
            std::vector<double> lowerBounds_;
            std::vector<double> upperBounds_;
            BoxSet obstacles_;
            BoxSet antiObstacles_;
        };
    }  // namespace problems
}  // namespace gitstar
