#include "gitstar/planner/informed/ForwardQueue.h"

#include "gitstar/planner/informed/SlotStorage.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            const std::vector<ForwardQueue::Handle> kNoHandles;
        }

        bool ForwardQueue::ByLowerBound::operator()(Handle a, Handle b) const
        {
            const ForwardQueueElement &x = (*slots)[a];
            const ForwardQueueElement &y = (*slots)[b];
            return std::tie(x.lowerBound, x.effort, a) < std::tie(y.lowerBound, y.effort, b);
        }

        bool ForwardQueue::ByEstimate::operator()(Handle a, Handle b) const
        {
            const ForwardQueueElement &x = (*slots)[a];
            const ForwardQueueElement &y = (*slots)[b];
            return std::tie(x.estimate, x.lowerBound, a) < std::tie(y.estimate, y.lowerBound, b);
        }

        bool ForwardQueue::ByEffort::operator()(Handle a, Handle b) const
        {
            const ForwardQueueElement &x = (*slots)[a];
            const ForwardQueueElement &y = (*slots)[b];
            return std::tie(x.effort, x.lowerBound, a) < std::tie(y.effort, y.lowerBound, b);
        }

        ForwardQueue::ForwardQueue()
            : byLowerBound_(ByLowerBound{&slots_}), byEstimate_(ByEstimate{&slots_}), byEffort_(ByEffort{&slots_})
        {
        }

        ForwardQueue::Handle ForwardQueue::find(const Edge &edge) const
        {
            for (const Handle handle : outgoing(edge.source))
            {
                if (slots_[handle].edge.target == edge.target)
                {
                    return handle;
                }
            }
            return kNone;
        }

        ForwardQueue::Handle ForwardQueue::insert(const ForwardQueueElement &element)
        {
            const Handle handle = storeInSlot(slots_, freeSlots_, element);
            byLowerBound_.push(handle);
            byEstimate_.push(handle);
            byEffort_.push(handle);
            listFor(outgoing_, element.edge.source).push_back(handle);
            listFor(incoming_, element.edge.target).push_back(handle);
            return handle;
        }

        void ForwardQueue::update(Handle handle, double lowerBound, double estimate, Effort effort)
        {
            ForwardQueueElement &element = slots_[handle];
            if (element.lowerBound == lowerBound && element.estimate == estimate && element.effort == effort)
            {
                return;
            }
            element.lowerBound = lowerBound;
            element.estimate = estimate;
            element.effort = effort;
            byLowerBound_.update(handle);
            byEstimate_.update(handle);
            byEffort_.update(handle);
        }

        void ForwardQueue::remove(Handle handle)
        {
            const Edge edge = slots_[handle].edge;
            byLowerBound_.remove(handle);
            byEstimate_.remove(handle);
            byEffort_.remove(handle);
            eraseFrom(outgoing_[edge.source], handle);
            eraseFrom(incoming_[edge.target], handle);
            freeSlots_.push_back(handle);
        }

        double ForwardQueue::minLowerBound() const
        {
            return empty() ? kInfiniteCost : slots_[byLowerBound_.top()].lowerBound;
        }

        double ForwardQueue::minEstimate() const
        {
            return empty() ? kInfiniteCost : slots_[byEstimate_.top()].estimate;
        }

        ForwardQueue::Handle ForwardQueue::front(double inflation) const
        {
            if (empty())
            {
                return kNone;
            }
            const Handle lowestBound = byLowerBound_.top();
            const Handle lowestEstimate = byEstimate_.top();
            const double minEstimate = slots_[lowestEstimate].estimate;
            if (std::isinf(inflation))
            {
                // Every element passes the (infinite) estimate filter, so the effort heap's top is the candidate.
                const Handle cheapest = byEffort_.top();
                if (slots_[cheapest].estimate < kInfiniteCost)
                {
                    return cheapest;
                }
                return minEstimate < kInfiniteCost ? lowestEstimate : lowestBound;
            }
            const double threshold = inflation * slots_[lowestBound].lowerBound;
            // Nothing can beat the threshold: the rule falls through to the lowest bound. This is the common case
            // for ε = 1 with estimates that never undercut bounds, and it avoids any traversal.
            if (!(minEstimate < threshold))
            {
                return lowestBound;
            }
            const Handle cheapest = minEffortWithEstimateAtMost(inflation * minEstimate);
            // With negative costs the inflated bound can undercut every estimate; then no edge qualifies.
            if (cheapest != kNone && slots_[cheapest].estimate < threshold)
            {
                return cheapest;
            }
            return lowestEstimate;
        }

        ForwardQueue::Handle ForwardQueue::minEffortWithEstimateAtMost(double bound) const
        {
            // Two traversals run in lock step and the first to finish answers exactly:
            //  - best-first over the effort heap, in (EFF, LB) order, stops at the first element within the bound;
            //  - depth-first over the estimate heap, pruned at EST > bound, sees every element within the bound.
            // The cost is thus proportional to the smaller of the two answers' work, not to the queue size.
            const auto &effortArray = byEffort_.array();
            const auto &estimateArray = byEstimate_.array();
            const ByEffort &effortLess = byEffort_.less();
            const auto frontierGreater = [&](std::uint32_t a, std::uint32_t b)
            { return effortLess(effortArray[b], effortArray[a]); };

            effortFrontier_.clear();
            effortFrontier_.push_back(0u);
            estimateStack_.clear();
            estimateStack_.push_back(0u);
            Handle bestWithinBound = kNone;
            const std::size_t count = effortArray.size();
            while (true)
            {
                // One best-first step on the effort heap.
                if (!effortFrontier_.empty())
                {
                    std::pop_heap(effortFrontier_.begin(), effortFrontier_.end(), frontierGreater);
                    const std::uint32_t index = effortFrontier_.back();
                    effortFrontier_.pop_back();
                    const Handle handle = effortArray[index];
                    if (slots_[handle].estimate <= bound)
                    {
                        return handle;
                    }
                    for (std::uint32_t child = 2u * index + 1u; child <= 2u * index + 2u && child < count; ++child)
                    {
                        effortFrontier_.push_back(child);
                        std::push_heap(effortFrontier_.begin(), effortFrontier_.end(), frontierGreater);
                    }
                }
                // One depth-first step on the estimate heap.
                if (estimateStack_.empty())
                {
                    return bestWithinBound;
                }
                const std::uint32_t index = estimateStack_.back();
                estimateStack_.pop_back();
                const Handle handle = estimateArray[index];
                if (slots_[handle].estimate <= bound)
                {
                    if (bestWithinBound == kNone || effortLess(handle, bestWithinBound))
                    {
                        bestWithinBound = handle;
                    }
                    for (std::uint32_t child = 2u * index + 1u; child <= 2u * index + 2u && child < count; ++child)
                    {
                        estimateStack_.push_back(child);
                    }
                }
            }
        }

        const std::vector<ForwardQueue::Handle> &ForwardQueue::incoming(StateId state) const
        {
            return state < incoming_.size() ? incoming_[state] : kNoHandles;
        }

        const std::vector<ForwardQueue::Handle> &ForwardQueue::outgoing(StateId state) const
        {
            return state < outgoing_.size() ? outgoing_[state] : kNoHandles;
        }

        void ForwardQueue::clear()
        {
            for (const Handle handle : byLowerBound_.array())
            {
                incoming_[slots_[handle].edge.target].clear();
                outgoing_[slots_[handle].edge.source].clear();
            }
            byLowerBound_.clear();
            byEstimate_.clear();
            byEffort_.clear();
            slots_.clear();
            freeSlots_.clear();
        }

        void ForwardQueue::eraseFrom(std::vector<Handle> &list, Handle handle)
        {
            const auto it = std::find(list.begin(), list.end(), handle);
            *it = list.back();
            list.pop_back();
        }

        std::vector<ForwardQueue::Handle> &ForwardQueue::listFor(std::vector<std::vector<Handle>> &lists, StateId state)
        {
            if (state >= lists.size())
            {
                lists.resize(static_cast<std::size_t>(state) + 1u);
            }
            return lists[state];
        }
    }  // namespace informed
}  // namespace gitstar
