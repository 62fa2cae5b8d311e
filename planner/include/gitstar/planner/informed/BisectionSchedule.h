#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace gitstar
{
    namespace informed
    {
        /** The order in which the interior states of an edge are checked. An edge with F full-resolution segments
            has interior grid positions 1..F-1 (position i is at fraction i/F). They are visited in breadth-first
            midpoint order, as OMPL's DiscreteMotionValidator does: the midpoint of [1, F-1] first, then the
            midpoints of the two halves, and so on.

            Every sparse level checks a *prefix* of this one sequence, and the full check is its continuation. So
            levels nest exactly, the number of checks is naturally capped at F-1, and "how much of this edge has
            been checked" is a single count. The first positions are spread like the dyadic fractions 1/2, 1/4,
            3/4, ... of a coarse check. */
        class BisectionSchedule
        {
        public:
            /** Starts the schedule of an edge with this many segments (at least 1). */
            void reset(std::uint32_t numSegments);

            /** Number of interior positions, F - 1. */
            std::uint32_t size() const { return numPositions_; }

            /** Writes the next position; false when all positions have been produced. */
            bool next(std::uint32_t &position);

            /** Skips the next count positions (already checked). */
            void skip(std::uint32_t count);

        private:
            std::uint32_t numPositions_{0u};
            /** FIFO of closed index intervals still to bisect, with a read cursor so memory is reused. */
            std::vector<std::pair<std::uint32_t, std::uint32_t>> intervals_;
            std::size_t head_{0u};
        };
    }  // namespace informed
}  // namespace gitstar
