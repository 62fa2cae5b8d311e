#pragma once

#include <cstdint>
#include <vector>

namespace gitstar
{
    namespace informed
    {
        /** Stores element in a slot of `slots`, reusing a freed one if there is any, and returns its index. The
            queues keep their elements in such slot vectors so that heap handles stay stable without allocation. */
        template <typename Element>
        std::uint32_t storeInSlot(std::vector<Element> &slots, std::vector<std::uint32_t> &freeSlots,
                                  const Element &element)
        {
            if (freeSlots.empty())
            {
                slots.push_back(element);
                return static_cast<std::uint32_t>(slots.size() - 1u);
            }
            const std::uint32_t slot = freeSlots.back();
            freeSlots.pop_back();
            slots[slot] = element;
            return slot;
        }
    }  // namespace informed
}  // namespace gitstar
