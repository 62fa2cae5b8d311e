#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/rgp/Evaluation.h"
#include "gitstar/planner/rgp/Individual.h"

namespace gitstar
{
    namespace rgp
    {
        /** A heuristic remembered by the hall of fame. */
        struct HallOfFameEntry
        {
            /** Canonical heuristic text. */
            std::string heuristic;
            std::string origin;
            /** Generation in which it was last evaluated. */
            std::size_t generation{0u};
            Evaluation training;
            std::optional<Evaluation> validation;
        };

        /** The best distinct heuristics seen over the whole run, best (lowest training fitness) first; ties keep
            the earlier entry first. A heuristic offered again replaces its entry with the newer evaluation
            (later generations may use more runs). */
        class HallOfFame
        {
        public:
            explicit HallOfFame(std::size_t capacity = 10u) : capacity_(capacity) {}

            /** Offers an evaluated individual. */
            void offer(const Individual &individual, std::size_t generation);

            /** Attaches a validation result to the entry of `heuristicText`, if it is a member. */
            void setValidation(const std::string &heuristicText, const Evaluation &validation);

            const std::vector<HallOfFameEntry> &entries() const { return entries_; }

            /** Replaces the entries (when a checkpoint is loaded). */
            void setEntries(std::vector<HallOfFameEntry> entries) { entries_ = std::move(entries); }

            std::size_t capacity() const { return capacity_; }

        private:
            std::size_t capacity_;
            std::vector<HallOfFameEntry> entries_;
        };
    }  // namespace rgp
}  // namespace gitstar
