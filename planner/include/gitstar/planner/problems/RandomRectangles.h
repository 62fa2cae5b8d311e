#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "gitstar/planner/problems/AlignedBox.h"
#include "gitstar/planner/problems/BoxProblem.h"

namespace gitstar
{
    namespace problems
    {
        /** Which box sizes Random Rectangles draws (benchmark-problems.md). */
        enum class RandomRectanglesVariant
        {
            /** `random_rectangles`: the paper authors' sizes, 30 boxes whose sides grow with the dimension. */
            Paper,
            /** `random_rectangles_pdt`: PDT's default, 35 boxes with sides U[0.1, 0.2]. */
            Pdt
        };

        /** How many boxes a layout has and the range of each side length. */
        struct RandomRectanglesSizes
        {
            unsigned int boxCount;
            double minSide;
            double maxSide;
        };

        RandomRectanglesSizes randomRectanglesSizes(RandomRectanglesVariant variant, unsigned int dimension);

        /** Start (0.4, ...) and goal (0.9, ...) of every layout. */
        std::vector<double> randomRectanglesStart(unsigned int dimension);
        std::vector<double> randomRectanglesGoal(unsigned int dimension);

        /** The box layout for (variant, dimension, seed), the same on every platform. Box by box, the stream of
            PortableRandom({tag, dimension, seed}) gives the n centre coordinates (uniform in [0, 1)) and then the
            n side lengths (uniform in [minSide, maxSide)); a box containing the start or goal is redrawn. The
            layout may be unsolvable; see solvableRandomRectanglesSeed(). */
        std::vector<AlignedBox> randomRectanglesLayout(RandomRectanglesVariant variant, unsigned int dimension,
                                                       std::uint32_t seed);

        /** True if ExactConnectivityCheck connects start and goal in the layout of this seed. */
        bool isRandomRectanglesSeedSolvable(RandomRectanglesVariant variant, unsigned int dimension,
                                            std::uint32_t seed);

        /** The seed of instance k (counting from 1): the k-th seed of 1, 2, 3, ... whose layout is solvable.
            Results are cached per (variant, dimension) for the life of the process, so repeated calls are
            cheap; the cache is thread-safe. Throws std::invalid_argument naming "instance" if fewer than k
            solvable seeds exist among the first 100 + 20 k candidates. */
        std::uint32_t solvableRandomRectanglesSeed(RandomRectanglesVariant variant, unsigned int dimension,
                                                   unsigned int instance);

        /** Random Rectangles instance k in [0,1]^n (n >= 2). Budgets 0.2 s (R^4), 1.5 s (R^8), 2 s (R^16). */
        std::shared_ptr<const BoxProblem> makeRandomRectangles(RandomRectanglesVariant variant, unsigned int dimension,
                                                               unsigned int instance, double resolution);
    }  // namespace problems
}  // namespace gitstar
