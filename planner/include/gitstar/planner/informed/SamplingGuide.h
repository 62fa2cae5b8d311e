#pragma once

#include <memory>
#include <vector>

namespace gitstar
{
    namespace informed
    {
        /** Which root a guide path leaves from. */
        enum class GuideAnchor
        {
            Start,
            Goal
        };

        /** Collision-free configurations next to a start or a goal that uniform sampling almost never draws, such
            as the Cartesian approach of a hand into a 5 mm slot. Planners are given them as their first samples
            (GuidedInformedSampler, GuidedStateSampler), so the root's pocket is connected from the first batch;
            they stay ordinary samples afterwards, so the planner's guarantees do not change. */
        struct GuidePath
        {
            GuideAnchor anchor{GuideAnchor::Goal};
            /** State coordinates (as StateSpace::copyFromReals takes them), ordered away from the root, which
                itself is not included. Consecutive entries are joined by collision-free motions. */
            std::vector<std::vector<double>> waypoints;
        };

        /** Immutable, so one guide serves every worker planning the same problem. */
        class SamplingGuide
        {
        public:
            explicit SamplingGuide(std::vector<GuidePath> paths) : paths_(std::move(paths)) {}

            const std::vector<GuidePath> &paths() const { return paths_; }

            /** Every waypoint, in the order a sampler hands them out: the paths one after another. */
            std::vector<std::vector<double>> waypoints() const;

            /** The same guide without the paths of one anchor (used when a request replaces the goals). */
            std::shared_ptr<const SamplingGuide> without(GuideAnchor anchor) const;

            bool empty() const;

        private:
            std::vector<GuidePath> paths_;
        };

        using SamplingGuidePtr = std::shared_ptr<const SamplingGuide>;
    }  // namespace informed
}  // namespace gitstar
