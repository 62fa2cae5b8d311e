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
              upperBounds_(std::move(upperBounds)),
              obstacles_(lowerBounds_, upperBounds_),
              antiObstacles_(lowerBounds_, upperBounds_)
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
    }  // namespace problems
}  // namespace gitstar
