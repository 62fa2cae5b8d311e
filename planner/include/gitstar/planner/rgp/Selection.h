#pragma once

#include <cstddef>
#include <vector>

#include "gitstar/planner/rgp/Random.h"

namespace gitstar
{
    namespace rgp
    {
        /** Tournament selection for minimised fitness: draws `size` contestants uniformly with replacement and
            returns the index of the one with the lowest fitness; equal fitness goes to the lower index, so the
            outcome depends on the random draws only. Throws std::invalid_argument for an empty population or a
            zero size. */
        std::size_t tournamentSelect(const std::vector<double> &fitness, std::size_t size, Random &random);

        /** Indices of the population sorted from best (lowest fitness) to worst; ties keep population order. */
        std::vector<std::size_t> rankByFitness(const std::vector<double> &fitness);
    }  // namespace rgp
}  // namespace gitstar
