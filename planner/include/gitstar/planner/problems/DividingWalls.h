#pragma once

#include <memory>

#include "gitstar/planner/problems/BoxProblem.h"

namespace gitstar
{
    namespace problems
    {
        /** Dividing Walls in [0,1]^n (n >= 2): three walls normal to x0 at x0 = 0.25, 0.5, 0.75 (thick 0.05,
            0.10, 0.05), cut by six gaps thin in x1 at x1 = k/7 (wide 0.05, 0.03, 0.01, 0.01, 0.03, 0.05).
            Start (0.05, 0.5, ...), goal (0.95, 0.5, ...). Budgets 0.3 s (R^4), 0.6 s (R^8), 2 s (R^16). */
        std::shared_ptr<const BoxProblem> makeDividingWalls(unsigned int dimension, double resolution);
    }  // namespace problems
}  // namespace gitstar
