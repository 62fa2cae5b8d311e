#pragma once
// What both load tools (gitstar-load, gitstar-load-dds) print: wall-clock stamps comparable across processes
// on one host, and latency percentiles.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace gitstar
{
    namespace load
    {
        inline std::int64_t unixNanos()
        {
            return std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                .count();
        }

        /** Linear interpolation between closest ranks; NaN for an empty sample. */
        inline double percentile(std::vector<double> values, double p)
        {
            if (values.empty())
            {
                return std::nan("");
            }
            std::sort(values.begin(), values.end());
            const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
            const auto low = static_cast<std::size_t>(std::floor(rank));
            const auto high = std::min(values.size() - 1, low + 1);
            return values[low] + (rank - static_cast<double>(low)) * (values[high] - values[low]);
        }

        inline void summarise(const std::string &what, const std::vector<double> &valuesSeconds)
        {
            std::printf("%-46s n=%-6zu p50=%8.3f ms  p90=%8.3f ms  p99=%8.3f ms  max=%8.3f ms\n", what.c_str(),
                        valuesSeconds.size(), 1e3 * percentile(valuesSeconds, 50), 1e3 * percentile(valuesSeconds, 90),
                        1e3 * percentile(valuesSeconds, 99), 1e3 * percentile(valuesSeconds, 100));
        }
    }  // namespace load
}  // namespace gitstar
