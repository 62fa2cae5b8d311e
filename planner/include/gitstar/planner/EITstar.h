#pragma once

#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/informed/InformedTreePlanner.h"

namespace gitstar
{
    /** Effort Informed Trees (EIT*, Strub & Gammell 2022) for OMPL 1.5.2: the informed-trees engine with EIT*'s
        reverse key (ĥ_s + ĉ + ĝ_t, ĥ_s + ĉ, ē_s + ē_st + d̄_t), EIT*'s forward policy (effort-greedy until the first
        solution, A* on the admissible bound after) and no search features. Usable like OMPL's own planners. */
    class EITstar : public informed::InformedTreePlanner
    {
    public:
        explicit EITstar(const ompl::base::SpaceInformationPtr &si);
        ~EITstar() override;
    };
}  // namespace gitstar
