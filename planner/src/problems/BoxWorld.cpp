#include "gitstar/planner/problems/BoxWorld.h"

#include <stdexcept>
#include <utility>

namespace gitstar
{
    namespace problems
    {
        BoxWorld::BoxWorld(std::vector<double> lowerBounds, std::vector<double> upperBounds)
            : dimension_(static_cast<unsigned int>(lowerBounds.size())),
              lowerBounds_(std::move(lowerBounds)),
              upperBounds_(std::move(upperBounds))
        {
            if (dimension_ == 0u || lowerBounds_.size() != upperBounds_.size())
            {
                throw std::invalid_argument("BoxWorld: bounds must be non-empty and of equal dimension");
            }
        }

        BoxWorld BoxWorld::unitHypercube(unsigned int dimension)
        {
            return BoxWorld(std::vector<double>(dimension, 0.0), std::vector<double>(dimension, 1.0));
        }

        void BoxWorld::addObstacle(const AlignedBox &box)
        {
            append(obstacles_, box);
        }

        void BoxWorld::addAntiObstacle(const AlignedBox &box)
        {
            append(antiObstacles_, box);
        }

        void BoxWorld::append(std::vector<double> &boxes, const AlignedBox &box) const
        {
            if (box.lower.size() != dimension_ || box.upper.size() != dimension_)
            {
                throw std::invalid_argument("BoxWorld: box dimension does not match the world's");
            }
            for (unsigned int d = 0u; d < dimension_; ++d)
            {
                boxes.push_back(box.lower[d]);
                boxes.push_back(box.upper[d]);
            }
        }

        AlignedBox BoxWorld::unpack(const std::vector<double> &boxes, std::size_t i) const
        {
            const std::size_t stride = 2u * dimension_;
            if ((i + 1u) * stride > boxes.size())
            {
                throw std::out_of_range("BoxWorld: box index out of range");
            }
            AlignedBox box;
            for (unsigned int d = 0u; d < dimension_; ++d)
            {
                box.lower.push_back(boxes[i * stride + 2u * d]);
                box.upper.push_back(boxes[i * stride + 2u * d + 1u]);
            }
            return box;
        }
    }  // namespace problems
}  // namespace gitstar
