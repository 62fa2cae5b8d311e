#pragma once

#include <cstddef>
#include <vector>

#include <ompl/base/samplers/InformedStateSampler.h>

#include "gitstar/planner/informed/SamplingGuide.h"

namespace gitstar
{
    namespace informed
    {
        /** An informed sampler that hands out a SamplingGuide's waypoints first, each once and only while it
            can still improve the solution (its heuristic solution cost is within the bound), and then defers to
            the sampler it wraps for good. The informed measure is the wrapped sampler's: a finite number of
            extra states does not change the density a planner's connection radius is computed from. */
        class GuidedInformedSampler : public ompl::base::InformedSampler
        {
        public:
            GuidedInformedSampler(const ompl::base::ProblemDefinitionPtr &pdef, unsigned int maxNumberCalls,
                                  ompl::base::InformedSamplerPtr base, const SamplingGuidePtr &guide);

            bool sampleUniform(ompl::base::State *state, const ompl::base::Cost &maxCost) override;
            bool sampleUniform(ompl::base::State *state, const ompl::base::Cost &minCost,
                               const ompl::base::Cost &maxCost) override;
            bool hasInformedMeasure() const override;
            double getInformedMeasure(const ompl::base::Cost &currentCost) const override;
            double getInformedMeasure(const ompl::base::Cost &minCost, const ompl::base::Cost &maxCost) const override;

            /** Waypoints not handed out yet. */
            std::size_t pendingWaypoints() const { return waypoints_.size() - next_; }

        private:
            /** Writes the next waypoint whose heuristic cost lies in [minCost, maxCost] into state, skipping (for
                good) the ones outside; false once none is left. */
            bool nextWaypoint(ompl::base::State *state, const ompl::base::Cost &minCost,
                              const ompl::base::Cost &maxCost);

            ompl::base::InformedSamplerPtr base_;
            std::vector<std::vector<double>> waypoints_;
            std::size_t next_{0u};
        };
    }  // namespace informed
}  // namespace gitstar
