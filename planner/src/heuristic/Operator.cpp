#include "gitstar/planner/heuristic/Operator.h"

namespace gitstar
{
    namespace heuristic
    {
        const char *operatorName(Operator op)
        {
            switch (op)
            {
                case Operator::Add:
                    return "+";
                case Operator::Subtract:
                    return "-";
                case Operator::Multiply:
                    return "*";
                case Operator::Divide:
                    return "/";
                case Operator::Log:
                    return "plog";
                case Operator::Sqrt:
                    return "psqrt";
                case Operator::Abs:
                    return "abs";
                case Operator::Min:
                    return "min";
                case Operator::Max:
                    return "max";
                case Operator::Negate:
                    return "neg";
            }
            return "?";
        }

        std::optional<Operator> functionFromName(std::string_view name)
        {
            if (name == "plog" || name == "log")
            {
                return Operator::Log;
            }
            if (name == "psqrt" || name == "sqrt")
            {
                return Operator::Sqrt;
            }
            if (name == "abs")
            {
                return Operator::Abs;
            }
            if (name == "min")
            {
                return Operator::Min;
            }
            if (name == "max")
            {
                return Operator::Max;
            }
            if (name == "neg")
            {
                return Operator::Negate;
            }
            return std::nullopt;
        }

        double applyUnary(Operator op, double a)
        {
            const double x = saturate(a);
            switch (op)
            {
                case Operator::Log:
                    return saturated::log(x);
                case Operator::Sqrt:
                    return saturated::sqrt(x);
                case Operator::Abs:
                    return saturated::abs(x);
                case Operator::Negate:
                    return saturated::negate(x);
                default:
                    return x;  // Not a unary operator; stay total rather than fail.
            }
        }

        double applyBinary(Operator op, double a, double b)
        {
            const double x = saturate(a);
            const double y = saturate(b);
            switch (op)
            {
                case Operator::Add:
                    return saturated::add(x, y);
                case Operator::Subtract:
                    return saturated::subtract(x, y);
                case Operator::Multiply:
                    return saturated::multiply(x, y);
                case Operator::Divide:
                    return saturated::divide(x, y);
                case Operator::Min:
                    return saturated::min(x, y);
                case Operator::Max:
                    return saturated::max(x, y);
                default:
                    return x;  // Not a binary operator; stay total rather than fail.
            }
        }
    }  // namespace heuristic
}  // namespace gitstar
