#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "gitstar/planner/problems/AlignedBox.h"

namespace gitstar
{
    namespace problems
    {
        /** A set of closed axis-aligned boxes that answers "is x inside any of them?" quickly.

            The boxes are bucketed along one axis, the one along which they are thinnest in total: the axis range
            of the given bounds is cut into equal cells, and each cell stores, contiguously, the bounds of every
            box that overlaps it (interleaved lo0, hi0, lo1, hi1, ...). A query computes its cell and tests only
            those boxes, exiting at the first separating dimension. Cell indices are clamped, for boxes and
            queries alike, so points and boxes outside the bounds are still answered exactly. A query never
            allocates. */
        class BoxSet
        {
        public:
            /** An empty set for points of the given dimension; the bounds define the bucketing range. */
            BoxSet(std::vector<double> lowerBounds, std::vector<double> upperBounds);

            /** Adds a box and rebuilds the buckets (building is not meant to be fast). */
            void add(const AlignedBox &box);

            std::size_t size() const { return boxes_.size() / (2u * dimension_); }

            /** The i-th box, as added. */
            AlignedBox box(std::size_t i) const;

            /** True if x (dimension values) lies inside or on the boundary of some box. */
            bool contains(const double *x) const;

            /** The axis the boxes are bucketed along. */
            unsigned int axis() const { return axis_; }

        private:
            std::size_t cellOf(double coordinate) const
            {
                // Comparing before converting keeps far-away and non-finite coordinates defined.
                const double position = (coordinate - cellLow_) * cellsPerUnit_;
                if (!(position >= 0.0))
                {
                    return 0u;
                }
                if (position >= static_cast<double>(cellCount_ - 1u))
                {
                    return cellCount_ - 1u;
                }
                return static_cast<std::size_t>(position);
            }

            void rebuild();

            unsigned int dimension_;
            std::vector<double> lowerBounds_;
            std::vector<double> upperBounds_;
            /** Every box as added, interleaved lo/hi per dimension. */
            std::vector<double> boxes_;

            unsigned int axis_{0u};
            std::size_t cellCount_{1u};
            double cellLow_{0.0};
            double cellsPerUnit_{1.0};
            /** Boxes of cell c are cellStart_[c] .. cellStart_[c + 1] - 1 in cellBoxes_. */
            std::vector<std::size_t> cellStart_;
            std::vector<double> cellBoxes_;
        };
    }  // namespace problems
}  // namespace gitstar
