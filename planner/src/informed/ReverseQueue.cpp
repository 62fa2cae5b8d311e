#include "gitstar/planner/informed/ReverseQueue.h"

#include "gitstar/planner/informed/SlotStorage.h"

#include <algorithm>

namespace gitstar
{
    namespace informed
    {
        bool ReverseQueue::ByKey::operator()(Handle a, Handle b) const
        {
            const ReverseKeyValue &x = (*slots)[a].key;
            const ReverseKeyValue &y = (*slots)[b].key;
            for (unsigned int i = 0u; i < numComponents; ++i)
            {
                if (x[i] < y[i])
                {
                    return true;
                }
                if (y[i] < x[i])
                {
                    return false;
                }
            }
            return a < b;
        }

        bool ReverseQueue::ByAdmissibleCost::operator()(Handle a, Handle b) const
        {
            const double x = (*slots)[a].admissibleCost;
            const double y = (*slots)[b].admissibleCost;
            return x < y || (!(y < x) && a < b);
        }

        ReverseQueue::ReverseQueue(unsigned int numComponents, bool keyLeadsWithAdmissibleCost)
            : separateAdmissibleHeap_(!keyLeadsWithAdmissibleCost),
              byKey_(ByKey{&slots_, std::max(1u, std::min(numComponents, 3u))}),
              byAdmissibleCost_(ByAdmissibleCost{&slots_})
        {
        }

        ReverseQueue::Handle ReverseQueue::find(const Edge &edge) const
        {
            if (edge.source >= outgoing_.size())
            {
                return kNone;
            }
            for (const Handle handle : outgoing_[edge.source])
            {
                if (slots_[handle].edge.target == edge.target)
                {
                    return handle;
                }
            }
            return kNone;
        }

        ReverseQueue::Handle ReverseQueue::insert(const ReverseQueueElement &element)
        {
            const Handle handle = storeInSlot(slots_, freeSlots_, element);
            byKey_.push(handle);
            if (separateAdmissibleHeap_)
            {
                byAdmissibleCost_.push(handle);
            }
            if (element.edge.source >= outgoing_.size())
            {
                outgoing_.resize(static_cast<std::size_t>(element.edge.source) + 1u);
            }
            outgoing_[element.edge.source].push_back(handle);
            return handle;
        }

        void ReverseQueue::update(Handle handle, const ReverseKeyValue &key, double admissibleCost)
        {
            ReverseQueueElement &element = slots_[handle];
            element.key = key;
            element.admissibleCost = admissibleCost;
            byKey_.update(handle);
            if (separateAdmissibleHeap_)
            {
                byAdmissibleCost_.update(handle);
            }
        }

        void ReverseQueue::remove(Handle handle)
        {
            byKey_.remove(handle);
            if (separateAdmissibleHeap_)
            {
                byAdmissibleCost_.remove(handle);
            }
            auto &list = outgoing_[slots_[handle].edge.source];
            const auto it = std::find(list.begin(), list.end(), handle);
            *it = list.back();
            list.pop_back();
            freeSlots_.push_back(handle);
        }

        ReverseQueueElement ReverseQueue::pop()
        {
            const Handle handle = byKey_.top();
            const ReverseQueueElement element = slots_[handle];
            remove(handle);
            return element;
        }

        double ReverseQueue::minAdmissibleCost() const
        {
            if (empty())
            {
                return kInfiniteCost;
            }
            return separateAdmissibleHeap_ ? slots_[byAdmissibleCost_.top()].admissibleCost
                                           : slots_[byKey_.top()].admissibleCost;
        }

        void ReverseQueue::clear()
        {
            for (const Handle handle : byKey_.array())
            {
                outgoing_[slots_[handle].edge.source].clear();
            }
            byKey_.clear();
            byAdmissibleCost_.clear();
            slots_.clear();
            freeSlots_.clear();
        }
    }  // namespace informed
}  // namespace gitstar
