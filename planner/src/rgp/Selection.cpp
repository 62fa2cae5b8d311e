#include "gitstar/planner/rgp/Selection.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace gitstar
{
    namespace rgp
    {
        std::size_t tournamentSelect(const std::vector<double> &fitness, std::size_t size, Random &random)
        {
            if (fitness.empty() || size == 0u)
            {
                throw std::invalid_argument("tournamentSelect: empty population or zero tournament size");
            }
            std::size_t winner = random.below(fitness.size());
            for (std::size_t round = 1u; round < size; ++round)
            {
                const std::size_t contestant = random.below(fitness.size());
                if (fitness[contestant] < fitness[winner] ||
                    (fitness[contestant] == fitness[winner] && contestant < winner))
                {
                    winner = contestant;
                }
            }
            return winner;
        }

        std::vector<std::size_t> rankByFitness(const std::vector<double> &fitness)
        {
            std::vector<std::size_t> order(fitness.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(),
                             [&fitness](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
            return order;
        }
    }  // namespace rgp
}  // namespace gitstar
