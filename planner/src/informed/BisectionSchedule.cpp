#include "gitstar/planner/informed/BisectionSchedule.h"

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            std::uint32_t leftLength(std::uint32_t length)
            {
                return (length - 1u) / 2u;
            }
            std::uint32_t rightLength(std::uint32_t length)
            {
                return length - 1u - (length - 1u) / 2u;
            }
        }  // namespace

        std::uint64_t BisectionSchedule::countAtDepth(std::uint32_t length, std::uint32_t depth)
        {
            // Bisecting intervals whose lengths differ by at most one yields lengths that again differ by at most
            // one, so a whole tree level is described by two lengths and their multiplicities.
            std::uint32_t shortLength = length;
            std::uint64_t shortCount = 1u;
            std::uint64_t longCount = 0u;  // intervals of length shortLength + 1
            for (std::uint32_t d = 0u; d < depth; ++d)
            {
                if (shortLength == 0u && longCount == 0u)
                {
                    return 0u;
                }
                std::uint64_t counts[2] = {0u, 0u};
                const std::uint32_t base = shortLength == 0u ? 0u : leftLength(shortLength);
                const auto add = [&](std::uint32_t childLength, std::uint64_t multiplicity)
                { counts[childLength - base] += multiplicity; };
                if (shortLength > 0u)
                {
                    add(leftLength(shortLength), shortCount);
                    add(rightLength(shortLength), shortCount);
                }
                if (longCount > 0u)
                {
                    add(leftLength(shortLength + 1u), longCount);
                    add(rightLength(shortLength + 1u), longCount);
                }
                shortLength = base;
                shortCount = counts[0];
                longCount = counts[1];
            }
            return (shortLength > 0u ? shortCount : 0u) + longCount;
        }

        void BisectionSchedule::reset(std::uint32_t numSegments)
        {
            numPositions_ = numSegments > 1u ? numSegments - 1u : 0u;
            level_ = 0u;
            produced_ = 0u;
            startLevel();
        }

        void BisectionSchedule::startLevel()
        {
            stack_.clear();
            if (numPositions_ > 0u && countAtDepth(numPositions_, level_) > 0u)
            {
                stack_.push_back(Node{1u, numPositions_, 0u});
            }
        }

        bool BisectionSchedule::next(std::uint32_t &position)
        {
            while (true)
            {
                if (stack_.empty())
                {
                    if (produced_ >= numPositions_)
                    {
                        return false;
                    }
                    ++level_;
                    startLevel();
                    continue;
                }
                const Node node = stack_.back();
                stack_.pop_back();
                const std::uint32_t middle = node.low + (node.high - node.low) / 2u;
                if (node.depth == level_)
                {
                    position = middle;
                    ++produced_;
                    return true;
                }
                // Right first, so that the left half is walked first.
                if (middle < node.high)
                {
                    stack_.push_back(Node{middle + 1u, node.high, node.depth + 1u});
                }
                if (node.low < middle)
                {
                    stack_.push_back(Node{node.low, middle - 1u, node.depth + 1u});
                }
            }
        }

        void BisectionSchedule::skip(std::uint32_t count)
        {
            if (count == 0u)
            {
                return;
            }
            if (count >= numPositions_)
            {
                produced_ = numPositions_;
                stack_.clear();
                return;
            }
            // Whole levels first.
            std::uint64_t remaining = count;
            level_ = 0u;
            while (true)
            {
                const std::uint64_t levelSize = countAtDepth(numPositions_, level_);
                if (remaining < levelSize)
                {
                    break;
                }
                remaining -= levelSize;
                ++level_;
            }
            produced_ = count;
            // Then descend to the remaining-th node of this level, leaving the right siblings of every left turn on
            // the stack so that the walk continues exactly where it would have been.
            stack_.clear();
            Node node{1u, numPositions_, 0u};
            while (node.depth < level_)
            {
                const std::uint32_t middle = node.low + (node.high - node.low) / 2u;
                const std::uint32_t length = node.high - node.low + 1u;
                const std::uint32_t below = level_ - node.depth - 1u;
                const std::uint64_t inLeft = node.low < middle ? countAtDepth(leftLength(length), below) : 0u;
                if (remaining < inLeft)
                {
                    if (middle < node.high)
                    {
                        stack_.push_back(Node{middle + 1u, node.high, node.depth + 1u});
                    }
                    node = Node{node.low, middle - 1u, node.depth + 1u};
                }
                else
                {
                    remaining -= inLeft;
                    node = Node{middle + 1u, node.high, node.depth + 1u};
                }
            }
            stack_.push_back(node);
        }
    }  // namespace informed
}  // namespace gitstar
