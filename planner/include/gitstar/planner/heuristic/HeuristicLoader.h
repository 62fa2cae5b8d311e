#pragma once

#include <string>

#include "gitstar/planner/heuristic/Heuristic.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Resolves a --heuristic argument: a built-in name (see builtinHeuristicNames()) first, else the path of
            a file whose text is a heuristic ('#' comments allowed). Throws std::invalid_argument saying what
            failed, e.g. "unknown heuristic 'foo': not a built-in (eit, paper) and no such file", or
            "heuristic file 'x.heuristic': parse error at line 3, column 5: ..." (a HeuristicParseError's
            message, which is itself a std::invalid_argument). */
        Heuristic loadHeuristic(const std::string &nameOrPath);
    }  // namespace heuristic
}  // namespace gitstar
