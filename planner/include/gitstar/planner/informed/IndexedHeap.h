#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace gitstar
{
    namespace informed
    {
        /** A binary min-heap of small integer handles that knows where each handle sits, so that a handle can be
            updated or removed in O(log n) without searching. The order comes from Less, a functor comparing two
            handles (usually by looking up keys in a slot array owned by the queue that uses the heap).
            No allocation happens once the arrays have grown to the largest handle seen. */
        template <typename Less>
        class IndexedHeap
        {
        public:
            using Handle = std::uint32_t;

            explicit IndexedHeap(Less less = Less()) : less_(std::move(less)) {}

            bool empty() const { return heap_.empty(); }

            std::size_t size() const { return heap_.size(); }

            /** The smallest handle under Less. The heap must not be empty. */
            Handle top() const { return heap_.front(); }

            bool contains(Handle handle) const { return handle < position_.size() && position_[handle] != kAbsent; }

            void push(Handle handle)
            {
                if (handle >= position_.size())
                {
                    position_.resize(static_cast<std::size_t>(handle) + 1u, kAbsent);
                }
                position_[handle] = static_cast<std::uint32_t>(heap_.size());
                heap_.push_back(handle);
                siftUp(heap_.size() - 1u);
            }

            /** Restores the heap after the key of a contained handle changed in either direction. */
            void update(Handle handle)
            {
                const std::size_t index = position_[handle];
                if (!siftUp(index))
                {
                    siftDown(index);
                }
            }

            void remove(Handle handle)
            {
                const std::size_t index = position_[handle];
                position_[handle] = kAbsent;
                const Handle last = heap_.back();
                heap_.pop_back();
                if (index < heap_.size())
                {
                    heap_[index] = last;
                    position_[last] = static_cast<std::uint32_t>(index);
                    if (!siftUp(index))
                    {
                        siftDown(index);
                    }
                }
            }

            Handle pop()
            {
                const Handle handle = heap_.front();
                remove(handle);
                return handle;
            }

            void clear()
            {
                for (const Handle handle : heap_)
                {
                    position_[handle] = kAbsent;
                }
                heap_.clear();
            }

            /** The heap array (children of index i are 2i+1 and 2i+2), for output-sensitive traversals. */
            const std::vector<Handle> &array() const { return heap_; }

            const Less &less() const { return less_; }

        private:
            static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();

            /** Returns true if the element moved. */
            bool siftUp(std::size_t index)
            {
                const Handle moving = heap_[index];
                const std::size_t start = index;
                while (index > 0u)
                {
                    const std::size_t parent = (index - 1u) / 2u;
                    if (!less_(moving, heap_[parent]))
                    {
                        break;
                    }
                    heap_[index] = heap_[parent];
                    position_[heap_[index]] = static_cast<std::uint32_t>(index);
                    index = parent;
                }
                heap_[index] = moving;
                position_[moving] = static_cast<std::uint32_t>(index);
                return index != start;
            }

            void siftDown(std::size_t index)
            {
                const Handle moving = heap_[index];
                const std::size_t count = heap_.size();
                while (true)
                {
                    std::size_t child = 2u * index + 1u;
                    if (child >= count)
                    {
                        break;
                    }
                    if (child + 1u < count && less_(heap_[child + 1u], heap_[child]))
                    {
                        ++child;
                    }
                    if (!less_(heap_[child], moving))
                    {
                        break;
                    }
                    heap_[index] = heap_[child];
                    position_[heap_[index]] = static_cast<std::uint32_t>(index);
                    index = child;
                }
                heap_[index] = moving;
                position_[moving] = static_cast<std::uint32_t>(index);
            }

            Less less_;
            std::vector<Handle> heap_;
            std::vector<std::uint32_t> position_;
        };
    }  // namespace informed
}  // namespace gitstar
