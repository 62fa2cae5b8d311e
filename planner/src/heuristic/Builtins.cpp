#include "gitstar/planner/heuristic/Builtins.h"

#include <stdexcept>

#include "gitstar/planner/heuristic/Parser.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            struct Builtin
            {
                const char *name;
                const char *text;
            };

            // Kept in step with planner/heuristics/<name>.heuristic (a unit test compares them).
            constexpr Builtin kBuiltins[] = {
                {"eit", "(h_s + c_st + g_t, h_s + c_st, e_s + e_st + dbar_t)"},
                {"paper", "((g_t - pi) * plog(1 + abs(U_t - U_s)) / (1 + w_t), psqrt(e_s + e_st) * plog(dbar_t))"},
            };

            std::string joinedNames()
            {
                std::string names;
                for (const Builtin &builtin : kBuiltins)
                {
                    names += names.empty() ? "" : ", ";
                    names += builtin.name;
                }
                return names;
            }
        }  // namespace

        std::vector<std::string> builtinHeuristicNames()
        {
            std::vector<std::string> names;
            for (const Builtin &builtin : kBuiltins)
            {
                names.emplace_back(builtin.name);
            }
            return names;
        }

        std::optional<std::string> builtinHeuristicText(std::string_view name)
        {
            for (const Builtin &builtin : kBuiltins)
            {
                if (name == builtin.name)
                {
                    return std::string(builtin.text);
                }
            }
            return std::nullopt;
        }

        Heuristic builtinHeuristic(std::string_view name)
        {
            const std::optional<std::string> text = builtinHeuristicText(name);
            if (!text)
            {
                throw std::invalid_argument("unknown built-in heuristic '" + std::string(name) +
                                            "' (built-ins: " + joinedNames() + ")");
            }
            return parseHeuristic(*text);
        }
    }  // namespace heuristic
}  // namespace gitstar
