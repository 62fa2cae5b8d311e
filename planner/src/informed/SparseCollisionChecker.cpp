#include "gitstar/planner/informed/SparseCollisionChecker.h"

#include <algorithm>

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            /** Polling the termination condition costs about as much as a box validity check, so poll only this
                often: at ~50 ns per check that is well under a millisecond between polls. */
            constexpr std::uint32_t kTerminationPollInterval = 256u;
        }  // namespace

        SparseCollisionChecker::SparseCollisionChecker(ompl::base::SpaceInformationPtr si)
            : si_(std::move(si)), scratch_(si_->allocState(), StateDeleter{si_.get()})
        {
        }

        SparseCollisionChecker::~SparseCollisionChecker() = default;

        EdgeCheckResult SparseCollisionChecker::check(const ompl::base::State *a, const ompl::base::State *b,
                                                      std::uint32_t segments, std::uint32_t &checksDone,
                                                      std::uint32_t target,
                                                      const ompl::base::PlannerTerminationCondition *ptc)
        {
            const std::uint32_t interior = segments > 1u ? segments - 1u : 0u;
            const std::uint32_t end = std::min(target, interior);
            if (checksDone >= end)
            {
                return EdgeCheckResult::Valid;
            }
            schedule_.reset(segments);
            schedule_.skip(checksDone);
            const ompl::base::StateSpacePtr &space = si_->getStateSpace();
            const double inverseSegments = 1.0 / static_cast<double>(segments);
            std::uint32_t position = 0u;
            std::uint32_t sincePoll = 0u;
            while (checksDone < end && schedule_.next(position))
            {
                if (ptc != nullptr && ++sincePoll == kTerminationPollInterval)
                {
                    sincePoll = 0u;
                    if ((*ptc)())
                    {
                        return EdgeCheckResult::Interrupted;
                    }
                }
                space->interpolate(a, b, static_cast<double>(position) * inverseSegments, scratch_.get());
                ++numStateChecks_;
                if (!si_->isValid(scratch_.get()))
                {
                    return EdgeCheckResult::Invalid;
                }
                ++checksDone;
            }
            return EdgeCheckResult::Valid;
        }
    }  // namespace informed
}  // namespace gitstar
