#pragma once

// Engine configurations for tests: a planner class that takes any key, policy and features (as GITstar will),
// features that count notifications, and keys and policies that differ from EIT*'s.

#include <cmath>
#include <string>

#include <boost/math/constants/constants.hpp>

#include "gitstar/planner/informed/EitForwardPolicy.h"
#include "gitstar/planner/informed/EitReverseKey.h"
#include "gitstar/planner/informed/InformedTreePlanner.h"

namespace gitstar
{
    namespace eitstar_test
    {
        /** The engine with injected objects, configured exactly like a future GITstar would be. */
        class InjectedPlanner : public informed::InformedTreePlanner
        {
        public:
            InjectedPlanner(const ompl::base::SpaceInformationPtr &si, informed::ReverseKeyPtr key,
                            informed::ForwardPolicyPtr policy, informed::SearchFeaturesPtr features)
                : informed::InformedTreePlanner(si, "Injected", std::move(key), std::move(policy), std::move(features))
            {
            }
        };

        /** Counts every notification and answers potential/importance queries with id-dependent values. */
        class CountingFeatures : public informed::SearchFeatures
        {
        public:
            void onInvalidSample(const ompl::base::State *) override { ++invalidSamples; }
            void onStateAdded(informed::StateId, const ompl::base::State *state) override
            {
                ++addedStates;
                lastAddedValid = lastAddedValid && state != nullptr;
            }
            void onReverseExpansion(informed::StateId, const informed::StateId *, std::size_t count) override
            {
                ++expansions;
                expandedNeighbours += count;
            }
            void onStateRemoved(informed::StateId) override { ++removedStates; }
            void onClear() override { ++clears; }
            double potential(informed::StateId id) const override
            {
                ++potentialQueries;
                return 1.0 + static_cast<double>(id % 7u);
            }
            double importance(informed::StateId id) const override
            {
                ++importanceQueries;
                return static_cast<double>(id % 3u);
            }

            unsigned long invalidSamples{0u}, addedStates{0u}, expansions{0u}, expandedNeighbours{0u},
                removedStates{0u}, clears{0u};
            mutable unsigned long potentialQueries{0u}, importanceQueries{0u};
            bool lastAddedValid{true};
        };

        /** Orders by EIT*'s key but declares that it reads potential and importance, and checks they arrive. */
        class FeatureReadingKey : public informed::ReverseKey
        {
        public:
            void compute(const informed::ReverseEdgeTerms &terms, informed::ReverseKeyValue &key) const override
            {
                sawPotential = sawPotential || terms.targetPotential > 0.0;
                sawImportance = sawImportance || terms.targetImportance > 0.0;
                eit.compute(terms, key);
            }
            unsigned int numComponents() const override { return 3u; }
            bool needsPotential() const override { return true; }
            bool needsImportance() const override { return true; }
            std::string name() const override { return "feature_reading"; }
            informed::EitReverseKey eit;
            mutable bool sawPotential{false};
            mutable bool sawImportance{false};
        };

        /** A key that ignores costs entirely: the smallest remaining effort first. Not admissible-leading. */
        class EffortOnlyKey : public informed::ReverseKey
        {
        public:
            void compute(const informed::ReverseEdgeTerms &terms, informed::ReverseKeyValue &key) const override
            {
                key[0] = terms.sourceEffortToGo + terms.edgeEffort + terms.targetEffortToCome;
            }
            unsigned int numComponents() const override { return 1u; }
            std::string name() const override { return "effort_only"; }
        };

        /** GIT*'s adaptive inflation and truncation (git-star.md §1). */
        class AdaptivePolicy : public informed::ForwardPolicy
        {
        public:
            double inflationFactor(const informed::ForwardPolicyInputs &in) const override
            {
                if (!in.hasSolution)
                {
                    return std::numeric_limits<double>::infinity();
                }
                const double d = static_cast<double>(in.dimension), n = static_cast<double>(in.numSamples);
                return 1.0 + (std::log(d) + std::sqrt(d)) / (std::sqrt(n) + std::log(n) + 1.0);
            }
            double truncationFactor(const informed::ForwardPolicyInputs &in) const override
            {
                return 1.0 + 3.0 * boost::math::constants::pi<double>() / static_cast<double>(in.numSamples);
            }
            std::string name() const override { return "adaptive"; }
        };
    }  // namespace eitstar_test
}  // namespace gitstar
