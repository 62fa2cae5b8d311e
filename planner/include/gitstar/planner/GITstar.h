#pragma once

#include <memory>
#include <string>

#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/features/PotentialField.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/informed/InformedTreePlanner.h"

namespace gitstar
{
    namespace features
    {
        class GitSearchFeatures;
    }
    namespace genetic
    {
        class GHeuristicKey;
        class AdaptiveForwardPolicy;
    }  // namespace genetic

    /** Genetic Informed Trees (GIT*): the EIT* engine whose reverse queue is ordered by a G-heuristic, with the
        artificial potential field of invalid samples, the dynamic importance of states, and the adaptive
        inflation and truncation factors of git-star.md §2.3-2.5. Each feature is a declared parameter that can be
        switched off; with heuristic `eit` and every feature off it behaves exactly like EITstar.

        Parameters (besides EIT*'s): `heuristic` (a built-in name such as `paper` or `eit`, a file, or heuristic
        text), `use_potential_field`, `use_dynamic_importance`, `use_adaptive_inflation`, `use_adaptive_truncation`,
        `potential_radius` (ρ0; 0 = the graph's r-disc radius), `potential_min_distance` (r_min),
        `attractive_gain` (k_a) and `repulsive_gain` (k_r). Changing any of them clears the planner. */
    class GITstar : public informed::InformedTreePlanner
    {
    public:
        /** heuristic: as for setHeuristic(). */
        explicit GITstar(const ompl::base::SpaceInformationPtr &si, const std::string &heuristic = "paper");
        ~GITstar() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        /** A built-in name, a heuristic file, or heuristic text. Throws std::invalid_argument saying what is
            wrong, and keeps the previous heuristic. */
        void setHeuristic(const std::string &heuristic);
        /** The argument of the last successful setHeuristic(). */
        std::string getHeuristic() const;
        /** The heuristic in force. */
        const heuristic::Heuristic &heuristic() const;

        void setUsePotentialField(bool use);
        bool getUsePotentialField() const;
        void setUseDynamicImportance(bool use);
        bool getUseDynamicImportance() const;
        void setUseAdaptiveInflation(bool use);
        bool getUseAdaptiveInflation() const;
        void setUseAdaptiveTruncation(bool use);
        bool getUseAdaptiveTruncation() const;

        void setPotentialRadius(double radius);
        double getPotentialRadius() const;
        void setPotentialMinDistance(double distance);
        double getPotentialMinDistance() const;
        void setAttractiveGain(double gain);
        double getAttractiveGain() const;
        void setRepulsiveGain(double gain);
        double getRepulsiveGain() const;

        /** Resolves a heuristic argument (built-in name, file, or text), as setHeuristic() does. */
        static heuristic::Heuristic resolveHeuristic(const std::string &heuristic);

    private:
        struct Components;
        GITstar(const ompl::base::SpaceInformationPtr &si, Components components, const std::string &heuristic);

        /** Rebuilds the features after a parameter change and forgets the search. */
        void reconfigure();

        genetic::GHeuristicKey *key_;
        genetic::AdaptiveForwardPolicy *policy_;
        std::shared_ptr<features::GitSearchFeatures> features_;
        std::string heuristicArgument_;
        bool usePotentialField_{true};
        bool useDynamicImportance_{true};
        features::PotentialFieldParameters potentialParameters_;
    };
}  // namespace gitstar
