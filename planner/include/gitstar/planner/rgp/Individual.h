#pragma once

#include <optional>
#include <string>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/Evaluation.h"

namespace gitstar
{
    namespace rgp
    {
        /** A member of the population: a G-heuristic, where it came from and, once evaluated, its fitness. */
        struct Individual
        {
            heuristic::Heuristic heuristic;
            /** "seed:eit", "seed:paper", "init", "elite", "crossover", "mutation", "crossover+mutation" or
                "copy": lets the log show which operators pay off. */
            std::string origin;
            std::optional<Evaluation> evaluation;

            /** The training fitness; requires evaluation. */
            double fitness() const { return evaluation->fitness; }
        };
    }  // namespace rgp
}  // namespace gitstar
