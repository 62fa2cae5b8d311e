#include "gitstar/planner/features/PotentialField.h"

#include <algorithm>
#include <cmath>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/GeometricEquations.h>

namespace gitstar
{
    namespace features
    {
        PotentialField::PotentialField(ompl::base::SpaceInformationPtr spaceInformation,
                                       PotentialFieldParameters parameters)
            : si_(std::move(spaceInformation)),
              parameters_(parameters),
              invalidSamples_(std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<ompl::base::State *>>())
        {
            invalidSamples_->setDistanceFunction([this](const ompl::base::State *a, const ompl::base::State *b)
                                                 { return si_->distance(a, b); });
        }

        PotentialField::~PotentialField()
        {
            clear();
        }

        void PotentialField::setAnchor(const ompl::base::State *anchor)
        {
            if (anchor_ == nullptr)
            {
                anchor_ = si_->allocState();
            }
            si_->copyState(anchor_, anchor);
            changed_ = true;
        }

        void PotentialField::addInvalidSample(const ompl::base::State *sample)
        {
            invalidSamples_->add(si_->cloneState(sample));
            changed_ = true;
        }

        void PotentialField::addState(informed::StateId id, const ompl::base::State *state)
        {
            if (id >= cache_.size())
            {
                cache_.resize(static_cast<std::size_t>(id) + 1u);
            }
            if (cache_[id].state == nullptr)
            {
                ++numTrackedStates_;
            }
            cache_[id] = CachedPotential{state, 0.0, 0u};
            // Only the automatic radius depends on how many states there are.
            changed_ = changed_ || parameters_.influenceRadius <= 0.0;
        }

        void PotentialField::removeState(informed::StateId id)
        {
            if (id < cache_.size() && cache_[id].state != nullptr)
            {
                cache_[id] = CachedPotential{};
                --numTrackedStates_;
                changed_ = changed_ || parameters_.influenceRadius <= 0.0;
            }
        }

        void PotentialField::clear()
        {
            std::vector<ompl::base::State *> samples;
            invalidSamples_->list(samples);
            for (auto *sample : samples)
            {
                si_->freeState(sample);
            }
            invalidSamples_->clear();
            if (anchor_ != nullptr)
            {
                si_->freeState(anchor_);
                anchor_ = nullptr;
            }
            cache_.clear();
            numTrackedStates_ = 0u;
            changed_ = true;
        }

        std::size_t PotentialField::numInvalidSamples() const
        {
            return invalidSamples_->size();
        }

        double PotentialField::automaticRadius() const
        {
            // The r-disc radius of an RGG over the whole space with the current number of states: the scale at
            // which the graph connects states, hence the scale at which obstacles matter to its edges.
            const double n = std::max<double>(2.0, static_cast<double>(numTrackedStates_));
            const double dimension = static_cast<double>(si_->getStateDimension());
            const double measure = si_->getSpaceMeasure();
            const double ballMeasure = ompl::unitNBallMeasure(si_->getStateDimension());
            return 2.0 *
                   std::pow((1.0 + 1.0 / dimension) * (measure / ballMeasure) * (std::log(n) / n), 1.0 / dimension);
        }

        void PotentialField::refreshIfChanged() const
        {
            if (!changed_)
            {
                return;
            }
            radius_ = parameters_.influenceRadius > 0.0 ? parameters_.influenceRadius : automaticRadius();
            ++generation_;
            changed_ = false;
        }

        double PotentialField::influenceRadius() const
        {
            refreshIfChanged();
            return radius_;
        }

        double PotentialField::potentialAt(const ompl::base::State *state) const
        {
            refreshIfChanged();
            ++numEvaluations_;
            const double rMin = parameters_.minimumDistance;
            double value = 0.0;
            if (anchor_ != nullptr)
            {
                const double r = std::max(si_->distance(state, anchor_), rMin);
                value += parameters_.attractiveGain * parameters_.stateCharge * parameters_.anchorCharge / r;
            }
            if (invalidSamples_->size() > 0u)
            {
                // nearestR takes a non-const element; the query state is only read.
                invalidSamples_->nearestR(const_cast<ompl::base::State *>(state), radius_, neighbourScratch_);
                const double repulsion =
                    parameters_.repulsiveGain * parameters_.stateCharge * parameters_.obstacleCharge;
                for (const auto *sample : neighbourScratch_)
                {
                    value -= repulsion / std::max(si_->distance(state, sample), rMin);
                }
            }
            return value;
        }

        double PotentialField::potential(informed::StateId id) const
        {
            refreshIfChanged();
            if (id >= cache_.size() || cache_[id].state == nullptr)
            {
                return 0.0;
            }
            CachedPotential &entry = cache_[id];
            if (entry.generation != generation_)
            {
                entry.value = potentialAt(entry.state);
                entry.generation = generation_;
            }
            return entry.value;
        }
    }  // namespace features
}  // namespace gitstar
