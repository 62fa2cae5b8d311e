#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "gitstar/planner/informed/Edge.h"
#include "gitstar/planner/informed/IndexedHeap.h"
#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** One queued forward edge and its three keys. */
        struct ForwardQueueElement
        {
            Edge edge;
            /** ĉ and c̃ of the edge, kept so that re-keying needs no distance computation. */
            double costHeuristic{0.0};
            double costEstimate{0.0};
            /** Full-resolution segment count of the edge. */
            std::uint32_t segments{1u};
            /** LB = g_F(x_s) + ĉ + ĥ(x_t). */
            double lowerBound{kInfiniteCost};
            /** EST = g_F(x_s) + c̃ + h̃(x_t). */
            double estimate{kInfiniteCost};
            /** EFF = ē(x_s,x_t) + ē(x_t). */
            Effort effort{kUnknownEffort};
        };

        /** The forward search's edge queue. Three indexed heaps order the same elements by lower bound, by
            estimate and by (effort, lower bound), so that EIT*'s ε-selection finds its front in O(log n) for
            ε = ∞ and for ε = 1 with consistent estimates, and output-sensitively for other ε. Per-state lists
            of incoming and outgoing elements give membership tests and re-keying without a hash map. */
        class ForwardQueue
        {
        public:
            using Handle = std::uint32_t;
            static constexpr Handle kNone = std::numeric_limits<Handle>::max();

            ForwardQueue();
            ForwardQueue(const ForwardQueue &) = delete;
            ForwardQueue &operator=(const ForwardQueue &) = delete;

            bool empty() const { return byLowerBound_.empty(); }
            std::size_t size() const { return byLowerBound_.size(); }

            /** The handle of a queued edge, or kNone. */
            Handle find(const Edge &edge) const;

            /** Queues an edge that is not queued yet. */
            Handle insert(const ForwardQueueElement &element);

            /** Changes the keys of a queued edge. */
            void update(Handle handle, double lowerBound, double estimate, Effort effort);

            void remove(Handle handle);

            const ForwardQueueElement &element(Handle handle) const { return slots_[handle]; }

            /** The edge EIT*'s selection rule picks for inflation factor ε (see eitstar.md §1.6). kNone if empty. */
            Handle front(double inflation) const;

            /** Smallest LB in the queue (infinity if empty). */
            double minLowerBound() const;

            /** Smallest EST in the queue (infinity if empty). */
            double minEstimate() const;

            /** Handles of queued edges into / out of a state. */
            const std::vector<Handle> &incoming(StateId state) const;
            const std::vector<Handle> &outgoing(StateId state) const;

            /** All queued handles, in no particular order. Do not modify the queue while iterating. */
            const std::vector<Handle> &handles() const { return byLowerBound_.array(); }

            void clear();

        private:
            struct ByLowerBound
            {
                const std::vector<ForwardQueueElement> *slots;
                bool operator()(Handle a, Handle b) const;
            };
            struct ByEstimate
            {
                const std::vector<ForwardQueueElement> *slots;
                bool operator()(Handle a, Handle b) const;
            };
            struct ByEffort
            {
                const std::vector<ForwardQueueElement> *slots;
                bool operator()(Handle a, Handle b) const;
            };

            /** Smallest (EFF, LB) among the elements with EST <= bound, or kNone. */
            Handle minEffortWithEstimateAtMost(double bound) const;

            static void eraseFrom(std::vector<Handle> &list, Handle handle);
            std::vector<Handle> &listFor(std::vector<std::vector<Handle>> &lists, StateId state);

            std::vector<ForwardQueueElement> slots_;
            std::vector<Handle> freeSlots_;
            IndexedHeap<ByLowerBound> byLowerBound_;
            IndexedHeap<ByEstimate> byEstimate_;
            IndexedHeap<ByEffort> byEffort_;
            std::vector<std::vector<Handle>> incoming_;
            std::vector<std::vector<Handle>> outgoing_;
            /** Scratch for the output-sensitive traversals of front(); reused to avoid allocation. */
            mutable std::vector<std::uint32_t> effortFrontier_;
            mutable std::vector<std::uint32_t> estimateStack_;
        };
    }  // namespace informed
}  // namespace gitstar
