#include "gitstar/planner/informed/GuidedInformedSampler.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>

namespace gitstar
{
    namespace informed
    {
        GuidedInformedSampler::GuidedInformedSampler(const ompl::base::ProblemDefinitionPtr &pdef,
                                                     unsigned int maxNumberCalls, ompl::base::InformedSamplerPtr base,
                                                     const SamplingGuidePtr &guide)
            : InformedSampler(pdef, maxNumberCalls), base_(std::move(base))
        {
            if (guide)
            {
                waypoints_ = guide->waypoints();
            }
        }

        bool GuidedInformedSampler::nextWaypoint(ompl::base::State *state, const ompl::base::Cost &minCost,
                                                 const ompl::base::Cost &maxCost)
        {
            while (next_ < waypoints_.size())
            {
                space_->copyFromReals(state, waypoints_[next_++]);
                const ompl::base::Cost cost = heuristicSolnCost(state);
                if (!opt_->isCostBetterThan(maxCost, cost) && !opt_->isCostBetterThan(cost, minCost))
                {
                    return true;
                }
            }
            return false;
        }

        bool GuidedInformedSampler::sampleUniform(ompl::base::State *state, const ompl::base::Cost &maxCost)
        {
            if (nextWaypoint(state, opt_->identityCost(), maxCost))
            {
                return true;
            }
            return base_->sampleUniform(state, maxCost);
        }

        bool GuidedInformedSampler::sampleUniform(ompl::base::State *state, const ompl::base::Cost &minCost,
                                                  const ompl::base::Cost &maxCost)
        {
            if (nextWaypoint(state, minCost, maxCost))
            {
                return true;
            }
            return base_->sampleUniform(state, minCost, maxCost);
        }

        bool GuidedInformedSampler::hasInformedMeasure() const
        {
            return base_->hasInformedMeasure();
        }

        double GuidedInformedSampler::getInformedMeasure(const ompl::base::Cost &currentCost) const
        {
            return base_->getInformedMeasure(currentCost);
        }

        double GuidedInformedSampler::getInformedMeasure(const ompl::base::Cost &minCost,
                                                         const ompl::base::Cost &maxCost) const
        {
            return base_->getInformedMeasure(minCost, maxCost);
        }
    }  // namespace informed
}  // namespace gitstar
