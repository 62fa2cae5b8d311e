#pragma once

#include <memory>

#include "gitstar/planner/problems/BoxProblem.h"

namespace gitstar
{
    namespace problems
    {
        /** Which Goal Enclosure: PDT's default context (the paper's table) or the wide one of its 2-D figure. */
        enum class GoalEnclosureVariant
        {
            /** Start (0.3, 0.5...), goal (0.7, 0.5...); shell side 0.25, cavity 0.2, opening x0 in [0.8, 0.825]. */
            Pdt,
            /** Start (0.1, 0.5...), goal (0.6, 0.5...); shell side 0.4, cavity 0.2, opening x0 in [0.7, 0.8]. */
            Wide
        };

        /** Goal Enclosure in [0,1]^n (n >= 2): a hollow hypercube around the goal, open only on its +x0 face,
            so paths must go around it. Budgets 0.1 s (R^4), 0.5 s (R^8), 2 s (R^16). */
        std::shared_ptr<const BoxProblem> makeGoalEnclosure(unsigned int dimension, double resolution,
                                                            GoalEnclosureVariant variant);
    }  // namespace problems
}  // namespace gitstar
