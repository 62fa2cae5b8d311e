#include "gitstar/planner/rgp/BaselineCache.h"

#include <cstdio>

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
            /** Seeds as compact text: runs of consecutive seeds are written "a-b". */
            std::string seedText(const std::vector<std::uint32_t> &seeds)
            {
                std::string text;
                for (std::size_t i = 0u; i < seeds.size();)
                {
                    std::size_t j = i;
                    while (j + 1u < seeds.size() && seeds[j + 1u] == seeds[j] + 1u)
                    {
                        ++j;
                    }
                    text += (text.empty() ? "" : ",") + std::to_string(seeds[i]);
                    if (j > i)
                    {
                        text += "-" + std::to_string(seeds[j]);
                    }
                    i = j + 1u;
                }
                return text;
            }
        }  // namespace

        std::string BaselineCache::key(const std::string &planner, const ProblemEntry &problem,
                                       const std::vector<std::uint32_t> &seeds)
        {
            char numbers[64];
            std::snprintf(numbers, sizeof(numbers), "%.17g@%.17g", problem.spec.resolution, problem.budget);
            return planner + "|" + problem.label + "|" + problem.spec.name + "/" +
                   std::to_string(problem.spec.dimension) + "/" + std::to_string(problem.spec.instance) + "/" +
                   numbers + "|seeds " + seedText(seeds);
        }

        std::optional<PerformanceMetrics> BaselineCache::find(const std::string &key) const
        {
            const auto found = entries_.find(key);
            if (found == entries_.end())
            {
                return std::nullopt;
            }
            return found->second;
        }
    }  // namespace rgp
}  // namespace gitstar
