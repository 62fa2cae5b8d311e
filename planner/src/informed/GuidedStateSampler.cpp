#include "gitstar/planner/informed/GuidedStateSampler.h"

namespace gitstar
{
    namespace informed
    {
        GuidedStateSampler::GuidedStateSampler(const ompl::base::StateSpace *space, const SamplingGuidePtr &guide)
            : StateSampler(space), base_(space->allocDefaultStateSampler())
        {
            if (guide)
            {
                waypoints_ = guide->waypoints();
            }
        }

        void GuidedStateSampler::sampleUniform(ompl::base::State *state)
        {
            if (next_ < waypoints_.size())
            {
                space_->copyFromReals(state, waypoints_[next_++]);
                return;
            }
            base_->sampleUniform(state);
        }

        void GuidedStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                   double distance)
        {
            base_->sampleUniformNear(state, near, distance);
        }

        void GuidedStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
        {
            base_->sampleGaussian(state, mean, stdDev);
        }

        void GuidedStateSampler::install(ompl::base::StateSpace &space, const SamplingGuidePtr &guide)
        {
            // The allocator receives the space as a raw pointer, so capturing nothing of it avoids a cycle.
            space.setStateSamplerAllocator([guide](const ompl::base::StateSpace *owner)
                                           { return std::make_shared<GuidedStateSampler>(owner, guide); });
        }
    }  // namespace informed
}  // namespace gitstar
