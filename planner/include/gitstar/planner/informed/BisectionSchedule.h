#pragma once

#include <cstdint>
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
            3/4, ... of a coarse check.

            The breadth-first order is produced level by level with a depth-first walk of the implicit bisection
            tree, so memory is O(log F) however long the edge (a FIFO of intervals would need O(F)), and skip()
            jumps over already-checked positions in O(log² F) using subtree sizes. */
        class BisectionSchedule
        {
        public:
            /** Starts the schedule of an edge with this many segments (at least 1). */
            void reset(std::uint32_t numSegments);

            /** Number of interior positions, F - 1. */
            std::uint32_t size() const { return numPositions_; }

            /** Writes the next position; false when all positions have been produced. */
            bool next(std::uint32_t &position);

            /** Skips the next count positions (already checked). Call right after reset(). */
            void skip(std::uint32_t count);

        private:
            struct Node
            {
                std::uint32_t low;
                std::uint32_t high;
                std::uint32_t depth;
            };

            /** Number of tree nodes at relative depth `depth` below an interval of `length` positions. */
            static std::uint64_t countAtDepth(std::uint32_t length, std::uint32_t depth);

            /** Restarts the depth-first walk for the current level at the root. */
            void startLevel();

            std::uint32_t numPositions_{0u};
            std::uint32_t level_{0u};
            std::uint64_t produced_{0u};
            std::vector<Node> stack_;
        };
    }  // namespace informed
}  // namespace gitstar
