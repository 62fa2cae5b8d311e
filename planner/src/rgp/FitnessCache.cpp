#include "gitstar/planner/rgp/FitnessCache.h"

namespace gitstar
{
    namespace rgp
    {
        std::optional<Evaluation> FitnessCache::find(const heuristic::Heuristic &heuristic, const std::string &context)
        {
            const auto found = entries_.find({heuristic.hash(), context});
            if (found == entries_.end() || found->second.text != heuristic.toString())
            {
                ++misses_;
                return std::nullopt;
            }
            ++hits_;
            return found->second.evaluation;
        }

        void FitnessCache::insert(const heuristic::Heuristic &heuristic, const std::string &context,
                                  Evaluation evaluation)
        {
            insertEntry(heuristic.hash(), context, Entry{heuristic.toString(), std::move(evaluation)});
        }

        void FitnessCache::insertEntry(std::uint64_t hash, const std::string &context, Entry entry)
        {
            entries_[{hash, context}] = std::move(entry);
        }
    }  // namespace rgp
}  // namespace gitstar
