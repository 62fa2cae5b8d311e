#pragma once

#include <string>
#include <vector>

#include "gitstar/planner/bench/RunResult.h"

namespace gitstar
{
    namespace bench
    {
        /** Draws, with gnuplot, the median cost over time (top) and the success rate over time (bottom) of each
            planner into a PNG, on a logarithmic time axis up to the budget. Uses the pngcairo terminal when
            gnuplot has it, else png. Throws std::runtime_error if gnuplot is missing or fails. */
        void plotCostOverTime(const std::string &pngFile, const std::string &title,
                              const std::vector<PlannerRuns> &planners, double budget);
    }  // namespace bench
}  // namespace gitstar
