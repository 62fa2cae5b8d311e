#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace features
    {
        /** Constants of the artificial potential field (git-star.md §2.4). All default to the product's choices. */
        struct PotentialFieldParameters
        {
            /** k_a: gain of the attractive term. */
            double attractiveGain{1.0};
            /** k_r: gain of the repulsive term. */
            double repulsiveGain{1.0};
            /** q: charge of the planner's state. */
            double stateCharge{1.0};
            /** q_anchor: charge of the attracting anchor state. */
            double anchorCharge{1.0};
            /** q_obs: charge of each invalid sample. */
            double obstacleCharge{1.0};
            /** ρ0: invalid samples farther than this exert nothing. 0 means "automatic": the r-disc connection
                radius of a random geometric graph with the current number of states. */
            double influenceRadius{0.0};
            /** r_min: distances are clamped below by this, so a state on top of a sample stays finite. */
            double minimumDistance{1e-6};
        };

        /** The potential U[x] = U_attr(x) + Σ U_rep(x, x_inv) over invalid samples within ρ0 of x, with
            U_attr = k_a·q·q_anchor / max(r, r_min) and U_rep = −k_r·q·q_obs / max(r, r_min).

            Invalid samples live in a nearest-neighbour structure, so one evaluation costs one radius query, not a
            pass over every invalid sample. Values are cached per state id and recomputed lazily once the field
            has changed (new invalid samples, a new radius), which in a batch planner means at most once per state
            per batch. */
        class PotentialField
        {
        public:
            PotentialField(ompl::base::SpaceInformationPtr spaceInformation, PotentialFieldParameters parameters);
            ~PotentialField();
            PotentialField(const PotentialField &) = delete;
            PotentialField &operator=(const PotentialField &) = delete;

            /** The attracting state (the start: the reverse search heads towards it). Copied. */
            void setAnchor(const ompl::base::State *anchor);

            /** Records a sample that failed the validity check. Copied. */
            void addInvalidSample(const ompl::base::State *sample);

            /** Starts tracking a graph state. The pointer must stay valid until removeState(id). */
            void addState(informed::StateId id, const ompl::base::State *state);

            /** Stops tracking a graph state. */
            void removeState(informed::StateId id);

            /** Forgets every state, every invalid sample and the anchor. */
            void clear();

            /** U of a tracked state, from the cache when it is current. */
            double potential(informed::StateId id) const;

            /** U of any state, computed afresh. */
            double potentialAt(const ompl::base::State *state) const;

            /** The radius ρ0 in force now. */
            double influenceRadius() const;

            std::size_t numInvalidSamples() const;

            /** How many potentials were computed rather than read from the cache (for overhead measurements). */
            std::size_t numEvaluations() const { return numEvaluations_; }

        private:
            struct CachedPotential
            {
                const ompl::base::State *state{nullptr};
                double value{0.0};
                std::size_t generation{0u};
            };

            void refreshIfChanged() const;
            double automaticRadius() const;

            ompl::base::SpaceInformationPtr si_;
            PotentialFieldParameters parameters_;
            std::unique_ptr<ompl::NearestNeighbors<ompl::base::State *>> invalidSamples_;
            ompl::base::State *anchor_{nullptr};
            mutable std::vector<CachedPotential> cache_;
            std::size_t numTrackedStates_{0u};
            /** Bumped whenever cached values may be stale; 0 is never current. */
            mutable std::size_t generation_{1u};
            mutable bool changed_{true};
            mutable double radius_{0.0};
            mutable std::vector<ompl::base::State *> neighbourScratch_;
            mutable std::size_t numEvaluations_{0u};
        };
    }  // namespace features
}  // namespace gitstar
