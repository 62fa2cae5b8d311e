#pragma once

#include <string>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/heuristic/Heuristic.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Canonical text of a numeric constant: the shortest decimal that reads back as exactly the same
            double (std::to_chars), independent of the C locale, e.g. "1", "0.5", "-0.00225", "1e+20". */
        std::string formatConstant(double value);

        /** Canonical text of an expression, with the fewest parentheses that keep its structure:
            - infix + - * / with one space around the operator; * and / bind tighter than + and -, all four are
              left-associative, so a right operand of equal precedence is parenthesised ("a - (b - c)");
            - functions as name(args) with ", " between arguments, always under their canonical names (plog,
              psqrt, abs, min, max, neg: the aliases log and sqrt print as plog and psqrt, and a prefix minus
              prints as neg(...));
            - negative constants with a leading "-" ("x * -2").
            parseExpression(printExpression(x)) == x for every expression x. */
        std::string printExpression(const Expression &expression);

        /** Canonical text of a heuristic: the lone expression for one component, otherwise "(k1, k2[, k3])". */
        std::string printHeuristic(const Heuristic &heuristic);
    }  // namespace heuristic
}  // namespace gitstar
