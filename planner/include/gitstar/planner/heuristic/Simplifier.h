#pragma once

#include "gitstar/planner/heuristic/Expression.h"

namespace gitstar
{
    namespace heuristic
    {
        /** An expression with the same value as `expression` for every terminal vector (compared with ==, so
            +0 and -0 count as equal; nothing else can differ), usually with fewer nodes. Only rewrites that are
            exact under the saturating, protected semantics are applied, bottom-up to a fixed point:
            - constant folding of any operator whose operands are all constants (pi and e included);
            - x + 0, 0 + x, x - 0, x * 1, 1 * x, x / 1 -> x;   x * 0, 0 * x, x - x -> 0;   x / x -> 1;
            - x + neg(y) -> x - y;   x - neg(y) -> x + y;   neg(neg(x)) -> x;
            - abs(abs(x)), abs(neg(x)) -> abs(x);   abs(psqrt(x)) -> psqrt(x);
            - psqrt(abs(x)), psqrt(neg(x)) -> psqrt(x);   min(x, x), max(x, x) -> x.
            These hold because every value is finite (saturated): x - x is exactly 0 and x / x exactly 1 (or 1
            by protection). Rules such as 0 / x -> 0 or plog(x * y) -> plog(x) + plog(y) are not exact and are
            not applied. */
        Expression simplify(const Expression &expression);
    }  // namespace heuristic
}  // namespace gitstar
