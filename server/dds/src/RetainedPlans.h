#pragma once

#include <cstddef>
#include <list>
#include <optional>
#include <string>
#include <unordered_map>

namespace gitstar
{
    namespace dds
    {
        /** The request ids of the most recently published plans, most recent first. Each DDS instance a writer
            registers costs memory until it is unregistered, so the mirror unregisters the plan that falls off
            the end. Not thread-safe; the owning writer's mutex guards it. */
        class RetainedPlans
        {
        public:
            explicit RetainedPlans(std::size_t capacity) : capacity_(capacity) {}

            /** Marks requestId as the most recent plan; returns the plan that no longer fits, if any. */
            std::optional<std::string> touch(const std::string &requestId)
            {
                if (const auto it = index_.find(requestId); it != index_.end())
                {
                    order_.splice(order_.begin(), order_, it->second);
                    return std::nullopt;
                }
                order_.push_front(requestId);
                index_.emplace(requestId, order_.begin());
                if (order_.size() <= capacity_)
                {
                    return std::nullopt;
                }
                std::string evicted = std::move(order_.back());
                order_.pop_back();
                index_.erase(evicted);
                return evicted;
            }

            std::size_t size() const noexcept { return order_.size(); }

        private:
            std::size_t capacity_;
            std::list<std::string> order_;
            std::unordered_map<std::string, std::list<std::string>::iterator> index_;
        };
    }  // namespace dds
}  // namespace gitstar
