#include "gitstar/planner/genetic/AdaptiveForwardPolicy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>

namespace gitstar
{
    namespace genetic
    {
        double adaptiveInflationFactor(unsigned int dimension, std::size_t numSamples)
        {
            // log N of fewer than one sample is undefined; a graph always holds a start and a goal anyway.
            const double d = std::max(1.0, static_cast<double>(dimension));
            const double n = std::max(1.0, static_cast<double>(numSamples));
            return 1.0 + (std::log(d) + std::sqrt(d)) / (std::sqrt(n) + std::log(n) + 1.0);
        }

        double adaptiveTruncationFactor(std::size_t numSamples)
        {
            const double n = std::max(1.0, static_cast<double>(numSamples));
            return 1.0 + 3.0 * boost::math::constants::pi<double>() / n;
        }

        double AdaptiveForwardPolicy::inflationFactor(const informed::ForwardPolicyInputs &inputs) const
        {
            if (!inputs.hasSolution)
            {
                return std::numeric_limits<double>::infinity();
            }
            return adaptiveInflation_ ? adaptiveInflationFactor(inputs.dimension, inputs.numSamples) : 1.0;
        }

        double AdaptiveForwardPolicy::truncationFactor(const informed::ForwardPolicyInputs &inputs) const
        {
            return adaptiveTruncation_ ? adaptiveTruncationFactor(inputs.numSamples) : 1.0;
        }
    }  // namespace genetic
}  // namespace gitstar
