#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gitstar
{
    namespace server
    {
        /** Counters a cache reports, e.g. to Prometheus. */
        struct CacheStatistics
        {
            std::size_t entries{0};
            std::size_t bytes{0};
            std::uint64_t hits{0};
            std::uint64_t misses{0};
            std::uint64_t evictions{0};
        };

        /** A thread-safe least-recently-used map from a content id to an immutable value, bounded by the sum of
            the values' sizes in bytes. Values are handed out as shared_ptr<const V>: evicting an entry only drops
            the cache's reference, so a user (a running plan) keeps its value alive for as long as it needs. */
        template <typename V>
        class LruByteCache
        {
        public:
            using ValuePtr = std::shared_ptr<const V>;

            explicit LruByteCache(std::size_t byteBudget) : budget_(byteBudget) {}

            std::size_t budget() const { return budget_; }

            /** Looks an id up and marks it most recently used; counts a hit or a miss. */
            ValuePtr get(const std::string &id)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = index_.find(id);
                if (it == index_.end())
                {
                    ++stats_.misses;
                    return nullptr;
                }
                ++stats_.hits;
                order_.splice(order_.begin(), order_, it->second);
                return it->second->value;
            }

            /** Looks an id up without touching recency or counters. */
            ValuePtr peek(const std::string &id) const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = index_.find(id);
                return it == index_.end() ? nullptr : it->second->value;
            }

            /** Inserts a value unless the id is present. Returns the stored value and whether it was already there.
                Evicts least recently used entries until the budget holds again; the newest entry itself is never
                evicted by its own insertion, so one oversized value may exceed the budget until the next insert
                (callers that must refuse oversized values check size against budget() first). */
            std::pair<ValuePtr, bool> put(const std::string &id, ValuePtr value, std::size_t bytes)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = index_.find(id);
                if (it != index_.end())
                {
                    order_.splice(order_.begin(), order_, it->second);
                    return {it->second->value, true};
                }
                order_.push_front(Entry{id, std::move(value), bytes});
                index_.emplace(id, order_.begin());
                stats_.bytes += bytes;
                while (stats_.bytes > budget_ && order_.size() > 1)
                {
                    const Entry &victim = order_.back();
                    stats_.bytes -= victim.bytes;
                    index_.erase(victim.id);
                    order_.pop_back();
                    ++stats_.evictions;
                }
                return {order_.front().value, false};
            }

            /** Removes an id; returns false if it was absent. Users holding the value keep it. */
            bool erase(const std::string &id)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = index_.find(id);
                if (it == index_.end())
                {
                    return false;
                }
                stats_.bytes -= it->second->bytes;
                order_.erase(it->second);
                index_.erase(it);
                return true;
            }

            /** Ids with their sizes, most recently used first. */
            std::vector<std::pair<std::string, ValuePtr>> list() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                std::vector<std::pair<std::string, ValuePtr>> out;
                out.reserve(order_.size());
                for (const Entry &entry : order_)
                {
                    out.emplace_back(entry.id, entry.value);
                }
                return out;
            }

            CacheStatistics statistics() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                CacheStatistics copy = stats_;
                copy.entries = order_.size();
                return copy;
            }

        private:
            struct Entry
            {
                std::string id;
                ValuePtr value;
                std::size_t bytes;
            };

            const std::size_t budget_;
            mutable std::mutex mutex_;
            std::list<Entry> order_;
            std::unordered_map<std::string, typename std::list<Entry>::iterator> index_;
            CacheStatistics stats_;
        };
    }  // namespace server
}  // namespace gitstar
