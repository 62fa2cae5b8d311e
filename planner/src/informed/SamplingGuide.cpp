#include "gitstar/planner/informed/SamplingGuide.h"

namespace gitstar
{
    namespace informed
    {
        std::vector<std::vector<double>> SamplingGuide::waypoints() const
        {
            std::vector<std::vector<double>> all;
            for (const GuidePath &path : paths_)
            {
                all.insert(all.end(), path.waypoints.begin(), path.waypoints.end());
            }
            return all;
        }

        std::shared_ptr<const SamplingGuide> SamplingGuide::without(GuideAnchor anchor) const
        {
            std::vector<GuidePath> kept;
            for (const GuidePath &path : paths_)
            {
                if (path.anchor != anchor)
                {
                    kept.push_back(path);
                }
            }
            return std::make_shared<const SamplingGuide>(std::move(kept));
        }

        bool SamplingGuide::empty() const
        {
            for (const GuidePath &path : paths_)
            {
                if (!path.waypoints.empty())
                {
                    return false;
                }
            }
            return true;
        }
    }  // namespace informed
}  // namespace gitstar
