#include "gitstar/planner/informed/SeededPathLengthSampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            std::vector<double> coordinates(const ompl::base::State *state, unsigned int dimension)
            {
                const double *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                return std::vector<double>(values, values + dimension);
            }
        }  // namespace

        bool SeededPathLengthSampler::supports(const ompl::base::ProblemDefinitionPtr &pdef)
        {
            if (!pdef || !pdef->hasOptimizationObjective())
            {
                return false;
            }
            const auto *objective = dynamic_cast<const ompl::base::PathLengthOptimizationObjective *>(
                pdef->getOptimizationObjective().get());
            const ompl::base::StateSpacePtr &space = pdef->getSpaceInformation()->getStateSpace();
            // The exact type, because a subclass may measure distance another way than the ellipses do.
            return objective != nullptr && space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR &&
                   dynamic_cast<const ompl::base::RealVectorStateSpace *>(space.get()) != nullptr;
        }

        SeededPathLengthSampler::SeededPathLengthSampler(const ompl::base::ProblemDefinitionPtr &pdef,
                                                         unsigned int maxNumberCalls,
                                                         const std::vector<const ompl::base::State *> &starts,
                                                         const std::vector<const ompl::base::State *> &goals,
                                                         ompl::RNG &rng)
            : InformedSampler(pdef, maxNumberCalls), rng_(rng)
        {
            const auto &bounds = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
            lower_ = bounds.low;
            upper_ = bounds.high;
            boundsMeasure_ = bounds.getVolume();
            const auto dimension = static_cast<unsigned int>(lower_.size());
            for (const ompl::base::State *start : starts)
            {
                starts_.push_back(coordinates(start, dimension));
            }
            for (const ompl::base::State *goal : goals)
            {
                goals_.push_back(coordinates(goal, dimension));
            }
            for (const auto &start : starts_)
            {
                for (const auto &goal : goals_)
                {
                    ellipses_.push_back(
                        std::make_shared<ompl::ProlateHyperspheroid>(dimension, start.data(), goal.data()));
                }
            }
            point_.resize(dimension);
        }

        void SeededPathLengthSampler::prepareEllipses(double maxCost)
        {
            if (maxCost == preparedCost_)
            {
                return;
            }
            preparedCost_ = maxCost;
            usable_.clear();
            cumulativeMeasure_.clear();
            double sum = 0.0;
            for (std::size_t i = 0; i < ellipses_.size(); ++i)
            {
                // A pair whose straight line already costs maxCost or more has an empty informed set.
                if (ellipses_[i]->getMinTransverseDiameter() <= 0.0 ||
                    ellipses_[i]->getMinTransverseDiameter() >= maxCost)
                {
                    continue;
                }
                ellipses_[i]->setTransverseDiameter(maxCost);
                sum += ellipses_[i]->getPhsMeasure();
                usable_.push_back(i);
                cumulativeMeasure_.push_back(sum);
            }
        }

        double SeededPathLengthSampler::heuristicCost(const std::vector<double> &point) const
        {
            auto distance = [](const std::vector<double> &a, const std::vector<double> &b)
            {
                double sum = 0.0;
                for (std::size_t i = 0; i < a.size(); ++i)
                {
                    sum += (a[i] - b[i]) * (a[i] - b[i]);
                }
                return std::sqrt(sum);
            };
            double toCome = std::numeric_limits<double>::infinity();
            for (const auto &start : starts_)
            {
                toCome = std::min(toCome, distance(start, point));
            }
            double toGo = std::numeric_limits<double>::infinity();
            for (const auto &goal : goals_)
            {
                toGo = std::min(toGo, distance(point, goal));
            }
            return toCome + toGo;
        }

        void SeededPathLengthSampler::drawInBounds(std::vector<double> &point)
        {
            for (std::size_t i = 0; i < point.size(); ++i)
            {
                point[i] = rng_.uniformReal(lower_[i], upper_[i]);
            }
        }

        bool SeededPathLengthSampler::inBounds(const std::vector<double> &point) const
        {
            for (std::size_t i = 0; i < point.size(); ++i)
            {
                if (point[i] < lower_[i] || point[i] > upper_[i])
                {
                    return false;
                }
            }
            return true;
        }

        void SeededPathLengthSampler::copyToState(const std::vector<double> &point, ompl::base::State *state) const
        {
            std::copy(point.begin(), point.end(), state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }

        bool SeededPathLengthSampler::sampleUniform(ompl::base::State *state, const ompl::base::Cost &maxCost)
        {
            const double cost = maxCost.value();
            if (!std::isfinite(cost))
            {
                drawInBounds(point_);
                copyToState(point_, state);
                return true;
            }
            prepareEllipses(cost);
            if (usable_.empty())
            {
                return false;
            }
            const double ellipsesMeasure = cumulativeMeasure_.back();
            for (unsigned int call = 0u; call < numIters_; ++call)
            {
                if (ellipsesMeasure >= boundsMeasure_)
                {
                    // The ellipses cover more than the bounds: rejecting uniform samples wastes fewer draws.
                    drawInBounds(point_);
                    if (heuristicCost(point_) < cost)
                    {
                        copyToState(point_, state);
                        return true;
                    }
                    continue;
                }
                const double pick = rng_.uniformReal(0.0, ellipsesMeasure);
                const auto slot = static_cast<std::size_t>(
                    std::upper_bound(cumulativeMeasure_.begin(), cumulativeMeasure_.end(), pick) -
                    cumulativeMeasure_.begin());
                const auto &ellipse = ellipses_[usable_[std::min(slot, usable_.size() - 1u)]];
                rng_.uniformProlateHyperspheroid(ellipse, point_.data());
                if (!inBounds(point_))
                {
                    continue;
                }
                unsigned int containing = 0u;
                for (const std::size_t i : usable_)
                {
                    containing += ellipses_[i]->isInPhs(point_.data()) ? 1u : 0u;
                }
                // A point in K overlapping ellipses could be drawn from any of them; keeping it with probability
                // 1/K makes the union's density uniform.
                if (containing > 1u && rng_.uniform01() * containing >= 1.0)
                {
                    continue;
                }
                copyToState(point_, state);
                return true;
            }
            return false;
        }

        bool SeededPathLengthSampler::sampleUniform(ompl::base::State *state, const ompl::base::Cost &minCost,
                                                    const ompl::base::Cost &maxCost)
        {
            for (unsigned int call = 0u; call < numIters_; ++call)
            {
                if (!sampleUniform(state, maxCost))
                {
                    return false;
                }
                const double *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                if (heuristicCost(std::vector<double>(values, values + point_.size())) >= minCost.value())
                {
                    return true;
                }
            }
            return false;
        }

        double SeededPathLengthSampler::getInformedMeasure(const ompl::base::Cost &currentCost) const
        {
            const double cost = currentCost.value();
            if (!std::isfinite(cost))
            {
                return boundsMeasure_;
            }
            double sum = 0.0;
            for (const auto &ellipse : ellipses_)
            {
                if (ellipse->getMinTransverseDiameter() > 0.0 && ellipse->getMinTransverseDiameter() < cost)
                {
                    sum += ellipse->getPhsMeasure(cost);
                }
            }
            return std::min(sum, boundsMeasure_);
        }
    }  // namespace informed
}  // namespace gitstar
