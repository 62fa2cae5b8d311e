#pragma once

#include <cstddef>
#include <vector>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/PrimitiveSet.h"
#include "gitstar/planner/rgp/Random.h"

namespace gitstar
{
    namespace rgp
    {
        /** How random trees are grown (Koza's two methods). */
        enum class TreeMethod
        {
            Full,  ///< Every branch reaches exactly the target depth.
            Grow,  ///< Branches may end early in a leaf, giving irregular shapes.
        };

        /** A random expression of depth exactly `depth` (Full) or at most `depth` (Grow). */
        heuristic::Expression randomExpression(const PrimitiveSet &primitives, TreeMethod method, std::size_t depth,
                                               Random &random);

        /** Settings of ramped half-and-half initialisation. */
        struct InitialisationOptions
        {
            /** Depths are ramped from minDepth to maxDepth (edges, a lone leaf has depth 0). */
            std::size_t minDepth{1u};
            std::size_t maxDepth{4u};
            /** Each individual has between minComponents and maxComponents lexicographic key components. */
            std::size_t minComponents{1u};
            std::size_t maxComponents{2u};
            /** Attempts to draw an individual that is not already in the population before accepting a
                duplicate. */
            std::size_t uniquenessAttempts{20u};
        };

        /** Ramped half-and-half: the population is split evenly over the depths minDepth..maxDepth, and within
            each depth half the individuals are grown with Full and half with Grow. `seeds` (e.g. the EIT* and
            paper heuristics) come first, unchanged, and count towards `size`. */
        std::vector<heuristic::Heuristic> rampedHalfAndHalf(std::size_t size, const PrimitiveSet &primitives,
                                                            const InitialisationOptions &options,
                                                            const std::vector<heuristic::Heuristic> &seeds,
                                                            Random &random);
    }  // namespace rgp
}  // namespace gitstar
