#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "gitstar/planner/informed/SamplingGuide.h"

namespace gitstar
{
    namespace informed
    {
        /** Path length, whose informed samplers start with a SamplingGuide's waypoints. OMPL's informed planners
            (BIT*, ABIT*, AIT*) and ours all obtain their samplers from the objective, so one objective guides
            them all; the costs, heuristics and the threshold are those of PathLengthOptimizationObjective. */
        class GuidedPathLengthObjective : public ompl::base::PathLengthOptimizationObjective
        {
        public:
            GuidedPathLengthObjective(const ompl::base::SpaceInformationPtr &si, SamplingGuidePtr guide);

            const SamplingGuidePtr &guide() const { return guide_; }

            ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &pdef,
                                                                     unsigned int maxNumberCalls) const override;

        private:
            SamplingGuidePtr guide_;
        };
    }  // namespace informed
}  // namespace gitstar
