#pragma once

#include <memory>
#include <optional>

#include "gitstar/planner/features/DynamicImportance.h"
#include "gitstar/planner/features/PotentialField.h"
#include "gitstar/planner/informed/SearchFeatures.h"

namespace gitstar
{
    namespace features
    {
        /** GIT*'s environment features behind the engine's SearchFeatures hooks: the potential field fed by invalid
            samples and the dynamic importance fed by reverse expansions. Each is maintained only when enabled, so a
            heuristic that reads neither costs the engine nothing. */
        class GitSearchFeatures final : public informed::SearchFeatures
        {
        public:
            /** potentialParameters empty: no potential field (U reads 0). */
            GitSearchFeatures(const ompl::base::SpaceInformationPtr &spaceInformation,
                              std::optional<PotentialFieldParameters> potentialParameters, bool useImportance);

            /** Switches the features on or off; forgets what they had learnt. Only between queries. */
            void configure(const ompl::base::SpaceInformationPtr &spaceInformation,
                           std::optional<PotentialFieldParameters> potentialParameters, bool useImportance);

            /** The potential field's attracting state. */
            void setAnchor(const ompl::base::State *anchor);

            void onInvalidSample(const ompl::base::State *state) override;
            void onStateAdded(informed::StateId id, const ompl::base::State *state) override;
            void onReverseExpansion(informed::StateId source, const informed::StateId *neighbours,
                                    std::size_t count) override;
            void onStateRemoved(informed::StateId id) override;
            void onClear() override;
            double potential(informed::StateId id) const override;
            double importance(informed::StateId id) const override;

            /** The potential field, or null when it is off. */
            const PotentialField *potentialField() const { return potential_.get(); }

        private:
            std::unique_ptr<PotentialField> potential_;
            std::optional<DynamicImportance> importance_;
        };
    }  // namespace features
}  // namespace gitstar
