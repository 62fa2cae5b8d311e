#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "gitstar/planner/heuristic/ProtectedMath.h"

namespace gitstar
{
    namespace heuristic
    {
        /** The functions of the primitive set. All are total on doubles: given values in
            [-kSaturationBound, kSaturationBound] (which saturated terminals and constants always are), each
            returns a value in the same range, never NaN or ±inf. */
        enum class Operator : std::uint8_t
        {
            Add,       ///< a + b (infix "+").
            Subtract,  ///< a - b (infix "-").
            Multiply,  ///< a * b (infix "*").
            Divide,    ///< protected a / b (infix "/"), see protectedDivide().
            Log,       ///< plog(a), see protectedLog(); "log" is accepted as an alias.
            Sqrt,      ///< psqrt(a), see protectedSqrt(); "sqrt" is accepted as an alias.
            Abs,       ///< abs(a).
            Min,       ///< min(a, b).
            Max,       ///< max(a, b).
            Negate,    ///< neg(a); a prefix "-" before anything but a numeric literal is read as neg.
        };

        /** Number of operators. */
        constexpr std::size_t kOperatorCount = 10;

        /** Number of operands: 1 or 2. */
        constexpr std::size_t arity(Operator op)
        {
            switch (op)
            {
                case Operator::Log:
                case Operator::Sqrt:
                case Operator::Abs:
                case Operator::Negate:
                    return 1;
                default:
                    return 2;
            }
        }

        /** True for the four arithmetic operators written infix. */
        constexpr bool isInfix(Operator op)
        {
            return op == Operator::Add || op == Operator::Subtract || op == Operator::Multiply ||
                   op == Operator::Divide;
        }

        /** Binding strength of an infix operator: 1 for + and -, 2 for * and /. */
        constexpr int precedence(Operator op)
        {
            return (op == Operator::Add || op == Operator::Subtract) ? 1 : 2;
        }

        /** Canonical text: the symbol of an infix operator ("+") or the function name ("plog"). */
        const char *operatorName(Operator op);

        /** The function-call operator named `name`, including the aliases "log" and "sqrt"; infix operators are
            not functions and give nullopt. */
        std::optional<Operator> functionFromName(std::string_view name);

        /** Applies a unary operator to any double: the argument is saturated first, so the result is never NaN
            or ±inf. */
        double applyUnary(Operator op, double a);

        /** Applies a binary operator to any doubles: the arguments are saturated first, so the result is never
            NaN or ±inf. */
        double applyBinary(Operator op, double a, double b);
    }  // namespace heuristic
}  // namespace gitstar
