#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "gitstar/planner/informed/Edge.h"
#include "gitstar/planner/informed/IndexedHeap.h"
#include "gitstar/planner/informed/ReverseKey.h"
#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** One queued reverse edge: its order key (from a ReverseKey) and its admissible cost k1. */
        struct ReverseQueueElement
        {
            Edge edge;
            ReverseKeyValue key{{0.0, 0.0, 0.0}};
            double admissibleCost{kInfiniteCost};
            /** ĉ of the edge and its full-resolution segment count, kept to avoid recomputing them at pop time. */
            double costHeuristic{0.0};
            std::uint32_t segments{1u};
        };

        /** The reverse search's edge queue, ordered lexicographically by the key. It also knows its smallest
            admissible cost k1 whatever the key orders by: from the top when the key leads with k1, from a second
            heap otherwise. */
        class ReverseQueue
        {
        public:
            using Handle = std::uint32_t;
            static constexpr Handle kNone = std::numeric_limits<Handle>::max();

            /** numComponents: how many key components to compare; keyLeadsWithAdmissibleCost: see
                ReverseKey::leadsWithAdmissibleCost. */
            ReverseQueue(unsigned int numComponents, bool keyLeadsWithAdmissibleCost);
            ReverseQueue(const ReverseQueue &) = delete;
            ReverseQueue &operator=(const ReverseQueue &) = delete;

            bool empty() const { return byKey_.empty(); }
            std::size_t size() const { return byKey_.size(); }

            Handle find(const Edge &edge) const;
            Handle insert(const ReverseQueueElement &element);
            void update(Handle handle, const ReverseKeyValue &key, double admissibleCost);
            void remove(Handle handle);

            const ReverseQueueElement &element(Handle handle) const { return slots_[handle]; }

            /** The element with the smallest key; the queue must not be empty. */
            Handle top() const { return byKey_.top(); }

            /** Removes and returns the top element. */
            ReverseQueueElement pop();

            /** Smallest admissible cost k1 in the queue (infinity if empty). */
            double minAdmissibleCost() const;

            void clear();

        private:
            struct ByKey
            {
                const std::vector<ReverseQueueElement> *slots;
                unsigned int numComponents;
                bool operator()(Handle a, Handle b) const;
            };
            struct ByAdmissibleCost
            {
                const std::vector<ReverseQueueElement> *slots;
                bool operator()(Handle a, Handle b) const;
            };

            bool separateAdmissibleHeap_;
            std::vector<ReverseQueueElement> slots_;
            std::vector<Handle> freeSlots_;
            IndexedHeap<ByKey> byKey_;
            IndexedHeap<ByAdmissibleCost> byAdmissibleCost_;
            std::vector<std::vector<Handle>> outgoing_;
        };
    }  // namespace informed
}  // namespace gitstar
