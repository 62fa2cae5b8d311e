#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace gitstar
{
    namespace heuristic
    {
        /** Constants of the primitive set that are written by name rather than by value. They are leaves of their
            own kind (not numeric constants) so that "pi" prints back as "pi". */
        enum class NamedConstant : std::uint8_t
        {
            Pi,     ///< pi = 3.14159...
            Euler,  ///< e = 2.71828...
        };

        /** Name in heuristic text: "pi" or "e". */
        const char *namedConstantName(NamedConstant constant);

        /** The constant's value as the nearest double. */
        double namedConstantValue(NamedConstant constant);

        /** The constant named `name` (case-sensitive), if any. */
        std::optional<NamedConstant> namedConstantFromName(std::string_view name);
    }  // namespace heuristic
}  // namespace gitstar
