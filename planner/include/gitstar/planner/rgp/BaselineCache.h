#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/rgp/Metrics.h"
#include "gitstar/planner/rgp/TrainingSet.h"

namespace gitstar
{
    namespace rgp
    {
        /** The baseline's (EIT*'s) metrics, computed once per problem, budget and seed set and reused for every
            heuristic compared against them. Saved in checkpoints, so that a resumed run compares against the
            very numbers the interrupted one used. */
        class BaselineCache
        {
        public:
            /** The key of a problem, budget, seed set and baseline planner, e.g.
                "eitstar|DW-R4|dividing_walls/4/1@0.3|seeds 1-10". */
            static std::string key(const std::string &planner, const ProblemEntry &problem,
                                   const std::vector<std::uint32_t> &seeds);

            std::optional<PerformanceMetrics> find(const std::string &key) const;

            void insert(const std::string &key, const PerformanceMetrics &metrics) { entries_[key] = metrics; }

            const std::map<std::string, PerformanceMetrics> &entries() const { return entries_; }

        private:
            std::map<std::string, PerformanceMetrics> entries_;
        };
    }  // namespace rgp
}  // namespace gitstar
