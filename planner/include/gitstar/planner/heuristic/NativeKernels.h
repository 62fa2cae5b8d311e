#pragma once

#include <vector>

#include "gitstar/planner/heuristic/Expression.h"

namespace gitstar
{
    namespace heuristic
    {
        /** A heuristic written directly in C++: reads kTerminalCount terminals, writes its keys. */
        using NativeKernel = void (*)(const double *terminals, double *keysOut);

        /** The specialised fast path for the shipped heuristics. The interpreter spends roughly as long on
            instruction dispatch as on arithmetic, so the heuristics the engine runs most (the built-ins "eit" and
            "paper") also exist as native functions. Each performs exactly the same saturating operations in the
            same order as the interpreter, so results are identical bit for bit (a unit test checks this).

            Returns the kernel for `components` if they are structurally equal to a built-in's, else nullptr. */
        NativeKernel findNativeKernel(const std::vector<Expression> &components);
    }  // namespace heuristic
}  // namespace gitstar
