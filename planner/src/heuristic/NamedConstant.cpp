#include "gitstar/planner/heuristic/NamedConstant.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            // Written out rather than taken from M_PI / M_E, which are not standard C++17.
            constexpr double kPi = 3.141592653589793238462643383279502884;
            constexpr double kEuler = 2.718281828459045235360287471352662498;
        }  // namespace

        const char *namedConstantName(NamedConstant constant)
        {
            return constant == NamedConstant::Pi ? "pi" : "e";
        }

        double namedConstantValue(NamedConstant constant)
        {
            return constant == NamedConstant::Pi ? kPi : kEuler;
        }

        std::optional<NamedConstant> namedConstantFromName(std::string_view name)
        {
            if (name == "pi")
            {
                return NamedConstant::Pi;
            }
            if (name == "e")
            {
                return NamedConstant::Euler;
            }
            return std::nullopt;
        }
    }  // namespace heuristic
}  // namespace gitstar
