#include "gitstar/planner/rgp/HallOfFame.h"

#include <algorithm>

namespace gitstar
{
    namespace rgp
    {
        void HallOfFame::offer(const Individual &individual, std::size_t generation)
        {
            if (!individual.evaluation || capacity_ == 0u)
            {
                return;
            }
            const std::string text = individual.heuristic.toString();
            std::optional<Evaluation> validation;
            const auto existing =
                std::find_if(entries_.begin(), entries_.end(),
                             [&text](const HallOfFameEntry &entry) { return entry.heuristic == text; });
            if (existing != entries_.end())
            {
                if (existing->training.runs == individual.evaluation->runs)
                {
                    // The same measurement again (an elite or a cache hit): nothing new to remember.
                    return;
                }
                entries_.erase(existing);
            }
            HallOfFameEntry entry{text, individual.origin, generation, *individual.evaluation, validation};
            const auto position = std::upper_bound(entries_.begin(), entries_.end(), entry.training.fitness,
                                                   [](double fitness, const HallOfFameEntry &other)
                                                   { return fitness < other.training.fitness; });
            entries_.insert(position, std::move(entry));
            if (entries_.size() > capacity_)
            {
                entries_.pop_back();
            }
        }

        void HallOfFame::setValidation(const std::string &heuristicText, const Evaluation &validation)
        {
            for (HallOfFameEntry &entry : entries_)
            {
                if (entry.heuristic == heuristicText)
                {
                    entry.validation = validation;
                }
            }
        }
    }  // namespace rgp
}  // namespace gitstar
