#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gitstar/planner/heuristic/Heuristic.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Names of the built-in heuristics in the order tools list them: "eit", "paper". */
        std::vector<std::string> builtinHeuristicNames();

        /** Canonical text of the built-in named `name`, if there is one:
            - eit:   EIT*'s own key, "(h_s + c_st + g_t, h_s + c_st, e_s + e_st + dbar_t)";
            - paper: the GIT* paper's winner,
                     "((g_t - pi) * plog(1 + abs(U_t - U_s)) / (1 + w_t), psqrt(e_s + e_st) * plog(dbar_t))". */
        std::optional<std::string> builtinHeuristicText(std::string_view name);

        /** The built-in named `name`; throws std::invalid_argument naming the known built-ins otherwise. */
        Heuristic builtinHeuristic(std::string_view name);
    }  // namespace heuristic
}  // namespace gitstar
