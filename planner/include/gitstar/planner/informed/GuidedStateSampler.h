#pragma once

#include <cstddef>
#include <vector>

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include "gitstar/planner/informed/SamplingGuide.h"

namespace gitstar
{
    namespace informed
    {
        /** The uniform-sampling counterpart of GuidedInformedSampler, for planners that draw from the state
            space's sampler (RRT-Connect, RRT*, PRM...): a guide's waypoints first, each once, then the space's
            default sampler. */
        class GuidedStateSampler : public ompl::base::StateSampler
        {
        public:
            GuidedStateSampler(const ompl::base::StateSpace *space, const SamplingGuidePtr &guide);

            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

            /** Makes every sampler the space allocates from now on a GuidedStateSampler with this guide. The
                space's informed samplers are not affected: GuidedPathLengthObjective covers those. */
            static void install(ompl::base::StateSpace &space, const SamplingGuidePtr &guide);

        private:
            ompl::base::StateSamplerPtr base_;
            std::vector<std::vector<double>> waypoints_;
            std::size_t next_{0u};
        };
    }  // namespace informed
}  // namespace gitstar
