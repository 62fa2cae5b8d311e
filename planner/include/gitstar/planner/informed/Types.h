#pragma once

#include <cstdint>
#include <limits>

namespace gitstar
{
    namespace informed
    {
        /** Index of a state in the random geometric graph. Ids are stable while the state lives; a pruned state's
            id may be handed out again, after SearchFeatures::onStateRemoved has been called for it. */
        using StateId = std::uint32_t;

        /** Marks "no state", e.g. the parent of a root. */
        constexpr StateId kNoState = std::numeric_limits<StateId>::max();

        /** A number of state validity checks. Saturates at kUnknownEffort, which means "not known yet". */
        using Effort = std::uint32_t;

        /** The effort of something the searches have not reached. */
        constexpr Effort kUnknownEffort = std::numeric_limits<Effort>::max();

        /** Adds two efforts so that anything involving kUnknownEffort stays unknown. */
        inline Effort addEfforts(Effort a, Effort b)
        {
            const std::uint64_t sum = static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b);
            return sum >= kUnknownEffort ? kUnknownEffort : static_cast<Effort>(sum);
        }

        /** Infinite cost; costs are plain doubles inside the engine (see Engine.h for why). */
        constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();
    }  // namespace informed
}  // namespace gitstar
