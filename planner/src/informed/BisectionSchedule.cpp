#include "gitstar/planner/informed/BisectionSchedule.h"

namespace gitstar
{
    namespace informed
    {
        void BisectionSchedule::reset(std::uint32_t numSegments)
        {
            numPositions_ = numSegments > 1u ? numSegments - 1u : 0u;
            intervals_.clear();
            head_ = 0u;
            if (numPositions_ > 0u)
            {
                intervals_.emplace_back(1u, numPositions_);
            }
        }

        bool BisectionSchedule::next(std::uint32_t &position)
        {
            if (head_ == intervals_.size())
            {
                return false;
            }
            const auto [low, high] = intervals_[head_++];
            const std::uint32_t middle = low + (high - low) / 2u;
            if (low < middle)
            {
                intervals_.emplace_back(low, middle - 1u);
            }
            if (middle < high)
            {
                intervals_.emplace_back(middle + 1u, high);
            }
            position = middle;
            return true;
        }

        void BisectionSchedule::skip(std::uint32_t count)
        {
            std::uint32_t ignored = 0u;
            for (std::uint32_t i = 0u; i < count && next(ignored); ++i)
            {
            }
        }
    }  // namespace informed
}  // namespace gitstar
