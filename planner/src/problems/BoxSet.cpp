#include "gitstar/planner/problems/BoxSet.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace gitstar
{
    namespace problems
    {
        namespace
        {
            /** Enough cells that a box of a tenth of the range overlaps a handful, few enough to stay in cache. */
            constexpr std::size_t cellsPerAxis = 64u;
        }  // namespace

        BoxSet::BoxSet(std::vector<double> lowerBounds, std::vector<double> upperBounds)
            : dimension_(static_cast<unsigned int>(lowerBounds.size())),
              lowerBounds_(std::move(lowerBounds)),
              upperBounds_(std::move(upperBounds))
        {
            if (dimension_ == 0u || lowerBounds_.size() != upperBounds_.size())
            {
                throw std::invalid_argument("BoxSet: bounds must be non-empty and of equal dimension");
            }
            rebuild();
        }

        void BoxSet::add(const AlignedBox &box)
        {
            if (box.lower.size() != dimension_ || box.upper.size() != dimension_)
            {
                throw std::invalid_argument("BoxSet: box dimension does not match the set's");
            }
            for (unsigned int d = 0u; d < dimension_; ++d)
            {
                boxes_.push_back(box.lower[d]);
                boxes_.push_back(box.upper[d]);
            }
            rebuild();
        }

        bool BoxSet::contains(const double *x) const
        {
            if (boxes_.empty())
            {
                return false;
            }
            const std::size_t cell = cellOf(x[axis_]);
            const std::size_t stride = 2u * dimension_;
            const double *box = cellBoxes_.data() + cellStart_[cell] * stride;
            const double *const end = cellBoxes_.data() + cellStart_[cell + 1u] * stride;
            for (; box != end; box += stride)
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

        AlignedBox BoxSet::box(std::size_t i) const
        {
            if (i >= size())
            {
                throw std::out_of_range("BoxSet: box index out of range");
            }
            const std::size_t stride = 2u * dimension_;
            AlignedBox result;
            for (unsigned int d = 0u; d < dimension_; ++d)
            {
                result.lower.push_back(boxes_[i * stride + 2u * d]);
                result.upper.push_back(boxes_[i * stride + 2u * d + 1u]);
            }
            return result;
        }

        void BoxSet::rebuild()
        {
            const std::size_t stride = 2u * dimension_;
            const std::size_t count = size();

            // Bucket along the axis where the boxes, clipped to the bounds, cover the least in total.
            double bestCoverage = std::numeric_limits<double>::infinity();
            for (unsigned int d = 0u; d < dimension_; ++d)
            {
                const double range = upperBounds_[d] - lowerBounds_[d];
                double coverage = 0.0;
                for (std::size_t b = 0u; b < count; ++b)
                {
                    const double lo = std::max(boxes_[b * stride + 2u * d], lowerBounds_[d]);
                    const double hi = std::min(boxes_[b * stride + 2u * d + 1u], upperBounds_[d]);
                    coverage += range > 0.0 ? std::max(0.0, hi - lo) / range : 1.0;
                }
                if (coverage < bestCoverage)
                {
                    bestCoverage = coverage;
                    axis_ = d;
                }
            }
            const double range = upperBounds_[axis_] - lowerBounds_[axis_];
            cellCount_ = range > 0.0 ? cellsPerAxis : 1u;
            cellLow_ = lowerBounds_[axis_];
            cellsPerUnit_ = range > 0.0 ? static_cast<double>(cellCount_) / range : 0.0;

            // Counting pass, then a filling pass, so that each cell's boxes are contiguous.
            std::vector<std::size_t> firstCell(count);
            std::vector<std::size_t> lastCell(count);
            cellStart_.assign(cellCount_ + 1u, 0u);
            for (std::size_t b = 0u; b < count; ++b)
            {
                firstCell[b] = cellOf(boxes_[b * stride + 2u * axis_]);
                lastCell[b] = cellOf(boxes_[b * stride + 2u * axis_ + 1u]);
                for (std::size_t c = firstCell[b]; c <= lastCell[b]; ++c)
                {
                    ++cellStart_[c + 1u];
                }
            }
            for (std::size_t c = 0u; c < cellCount_; ++c)
            {
                cellStart_[c + 1u] += cellStart_[c];
            }
            cellBoxes_.assign(cellStart_.back() * stride, 0.0);
            std::vector<std::size_t> filled(cellStart_.begin(), cellStart_.end() - 1);
            for (std::size_t b = 0u; b < count; ++b)
            {
                for (std::size_t c = firstCell[b]; c <= lastCell[b]; ++c)
                {
                    std::copy(boxes_.begin() + static_cast<std::ptrdiff_t>(b * stride),
                              boxes_.begin() + static_cast<std::ptrdiff_t>((b + 1u) * stride),
                              cellBoxes_.begin() + static_cast<std::ptrdiff_t>(filled[c] * stride));
                    ++filled[c];
                }
            }
        }
    }  // namespace problems
}  // namespace gitstar
