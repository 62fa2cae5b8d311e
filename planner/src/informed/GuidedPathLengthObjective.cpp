#include "gitstar/planner/informed/GuidedPathLengthObjective.h"

#include "gitstar/planner/informed/GuidedInformedSampler.h"

namespace gitstar
{
    namespace informed
    {
        GuidedPathLengthObjective::GuidedPathLengthObjective(const ompl::base::SpaceInformationPtr &si,
                                                             SamplingGuidePtr guide)
            : PathLengthOptimizationObjective(si), guide_(std::move(guide))
        {
            description_ = "Path Length (guided sampling)";
        }

        ompl::base::InformedSamplerPtr GuidedPathLengthObjective::allocInformedStateSampler(
            const ompl::base::ProblemDefinitionPtr &pdef, unsigned int maxNumberCalls) const
        {
            return std::make_shared<GuidedInformedSampler>(
                pdef, maxNumberCalls, PathLengthOptimizationObjective::allocInformedStateSampler(pdef, maxNumberCalls),
                guide_);
        }
    }  // namespace informed
}  // namespace gitstar
