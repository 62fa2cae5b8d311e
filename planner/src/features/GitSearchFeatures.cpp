#include "gitstar/planner/features/GitSearchFeatures.h"

namespace gitstar
{
    namespace features
    {
        GitSearchFeatures::GitSearchFeatures(const ompl::base::SpaceInformationPtr &spaceInformation,
                                             std::optional<PotentialFieldParameters> potentialParameters,
                                             bool useImportance)
        {
            configure(spaceInformation, potentialParameters, useImportance);
        }

        void GitSearchFeatures::configure(const ompl::base::SpaceInformationPtr &spaceInformation,
                                          std::optional<PotentialFieldParameters> potentialParameters,
                                          bool useImportance)
        {
            potential_.reset();
            if (potentialParameters)
            {
                potential_ = std::make_unique<PotentialField>(spaceInformation, *potentialParameters);
            }
            importance_.reset();
            if (useImportance)
            {
                importance_.emplace();
            }
        }

        void GitSearchFeatures::setAnchor(const ompl::base::State *anchor)
        {
            if (potential_)
            {
                potential_->setAnchor(anchor);
            }
        }

        void GitSearchFeatures::onInvalidSample(const ompl::base::State *state)
        {
            if (potential_)
            {
                potential_->addInvalidSample(state);
            }
        }

        void GitSearchFeatures::onStateAdded(informed::StateId id, const ompl::base::State *state)
        {
            if (potential_)
            {
                potential_->addState(id, state);
            }
            if (importance_)
            {
                importance_->forget(id);
            }
        }

        void GitSearchFeatures::onReverseExpansion(informed::StateId /*source*/, const informed::StateId *neighbours,
                                                   std::size_t count)
        {
            if (importance_)
            {
                importance_->countExpansion(neighbours, count);
            }
        }

        void GitSearchFeatures::onStateRemoved(informed::StateId id)
        {
            if (potential_)
            {
                potential_->removeState(id);
            }
            if (importance_)
            {
                importance_->forget(id);
            }
        }

        void GitSearchFeatures::onClear()
        {
            // The anchor belongs to the query, which clear() also forgets; the planner sets it again.
            if (potential_)
            {
                potential_->clear();
            }
            if (importance_)
            {
                importance_->clear();
            }
        }

        double GitSearchFeatures::potential(informed::StateId id) const
        {
            return potential_ ? potential_->potential(id) : 0.0;
        }

        double GitSearchFeatures::importance(informed::StateId id) const
        {
            return importance_ ? importance_->importance(id) : 0.0;
        }
    }  // namespace features
}  // namespace gitstar
