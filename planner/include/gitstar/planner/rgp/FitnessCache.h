#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/Evaluation.h"

namespace gitstar
{
    namespace rgp
    {
        /** Evaluations already paid for, keyed by the canonical expression hash (Heuristic::hash()) and the
            context they were measured in (problem set and run count, e.g. "train/r5"), so that a duplicate
            heuristic is never run twice. An entry also keeps the canonical text: a hash collision is detected
            and treated as a miss instead of returning another heuristic's fitness. Ordered, so that it
            serialises identically every time. */
        class FitnessCache
        {
        public:
            struct Entry
            {
                std::string text;
                Evaluation evaluation;
            };

            /** The cached evaluation of `heuristic` in `context`, if any; counts a hit or a miss. */
            std::optional<Evaluation> find(const heuristic::Heuristic &heuristic, const std::string &context);

            void insert(const heuristic::Heuristic &heuristic, const std::string &context, Evaluation evaluation);

            /** Inserts an entry as serialised (used when a checkpoint is loaded). */
            void insertEntry(std::uint64_t hash, const std::string &context, Entry entry);

            std::size_t size() const { return entries_.size(); }

            std::size_t hits() const { return hits_; }

            std::size_t misses() const { return misses_; }

            /** Entries by (hash, context). */
            const std::map<std::pair<std::uint64_t, std::string>, Entry> &entries() const { return entries_; }

        private:
            std::map<std::pair<std::uint64_t, std::string>, Entry> entries_;
            std::size_t hits_{0u};
            std::size_t misses_{0u};
        };
    }  // namespace rgp
}  // namespace gitstar
