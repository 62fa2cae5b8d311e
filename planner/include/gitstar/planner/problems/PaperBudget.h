#pragma once

namespace gitstar
{
    namespace problems
    {
        /** The paper's time budget for dimension n, given the budgets it states for R^4 and R^8; R^16 uses 2 s
            (benchmark-problems.md). Other dimensions take the budget of the nearest of 4, 8 and 16 on a log
            scale: n <= 5 -> R^4, 6..11 -> R^8, n >= 12 -> R^16. */
        inline double paperBudget(unsigned int n, double budgetR4, double budgetR8)
        {
            constexpr double budgetR16 = 2.0;
            if (n <= 5u)
            {
                return budgetR4;
            }
            if (n <= 11u)
            {
                return budgetR8;
            }
            return budgetR16;
        }
    }  // namespace problems
}  // namespace gitstar
