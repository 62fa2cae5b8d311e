#include "gitstar/planner/informed/SparseCollisionChecker.h"

#include <algorithm>
#include <typeinfo>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            /** Polling the termination condition costs about as much as a box validity check, so poll only this
                often: at ~50 ns per check that is well under a millisecond between polls. */
            constexpr std::uint32_t kTerminationPollInterval = 256u;

            /** Longer edges keep to the bisection schedule for their full check too, so that the bit set of
                checked positions stays below 2 MiB. */
            constexpr std::uint32_t kMaxSweptSegments = 1u << 24;

            /** The coarsest stride of the full sweep: a power of two with one to three multiples in the edge. */
            std::uint32_t coarsestStride(std::uint32_t interior)
            {
                std::uint32_t stride = 1u;
                while (stride <= interior / 4u)
                {
                    stride <<= 1u;
                }
                return stride;
            }
        }  // namespace

        SparseCollisionChecker::SparseCollisionChecker(ompl::base::SpaceInformationPtr si)
            : si_(std::move(si)), scratch_(si_->allocState(), StateDeleter{si_.get()})
        {
            const ompl::base::StateSpace &space = *si_->getStateSpace();
            // Only OMPL's own class: a subclass may interpolate differently.
            if (typeid(space) == typeid(ompl::base::RealVectorStateSpace))
            {
                realVectorSpace_ = static_cast<const ompl::base::RealVectorStateSpace *>(&space);
                difference_.resize(realVectorSpace_->getDimension());
            }
        }

        SparseCollisionChecker::~SparseCollisionChecker() = default;

        void SparseCollisionChecker::beginEdge(const ompl::base::State *a, const ompl::base::State *b)
        {
            from_ = a;
            to_ = b;
            if (realVectorSpace_ != nullptr)
            {
                const double *from = a->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                const double *to = b->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                for (std::size_t d = 0u; d < difference_.size(); ++d)
                {
                    difference_[d] = to[d] - from[d];
                }
            }
        }

        bool SparseCollisionChecker::isValidAt(std::uint32_t position, double inverseSegments)
        {
            const double t = static_cast<double>(position) * inverseSegments;
            if (realVectorSpace_ != nullptr)
            {
                // RealVectorStateSpace::interpolate's arithmetic, from + (to - from) * t.
                const double *from = from_->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                double *out = scratch_->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                for (std::size_t d = 0u; d < difference_.size(); ++d)
                {
                    out[d] = from[d] + difference_[d] * t;
                }
            }
            else
            {
                si_->getStateSpace()->interpolate(from_, to_, t, scratch_.get());
            }
            ++numStateChecks_;
            return si_->isValid(scratch_.get());
        }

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
            beginEdge(a, b);
            if (end < interior || segments > kMaxSweptSegments)
            {
                return checkSchedulePrefix(segments, checksDone, end, ptc);
            }
            return checkRemainder(segments, checksDone, ptc);
        }

        EdgeCheckResult SparseCollisionChecker::checkSchedulePrefix(std::uint32_t segments, std::uint32_t &checksDone,
                                                                    std::uint32_t end,
                                                                    const ompl::base::PlannerTerminationCondition *ptc)
        {
            schedule_.reset(segments);
            schedule_.skip(checksDone);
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
                if (!isValidAt(position, inverseSegments))
                {
                    return EdgeCheckResult::Invalid;
                }
                ++checksDone;
            }
            return EdgeCheckResult::Valid;
        }

        EdgeCheckResult SparseCollisionChecker::checkRemainder(std::uint32_t segments, std::uint32_t &checksDone,
                                                               const ompl::base::PlannerTerminationCondition *ptc)
        {
            const std::uint32_t interior = segments - 1u;
            const bool skipPrefix = checksDone > 0u;
            if (skipPrefix)
            {
                checkedPositions_.assign(segments / 64u + 1u, 0u);
                schedule_.reset(segments);
                std::uint32_t position = 0u;
                for (std::uint32_t i = 0u; i < checksDone && schedule_.next(position); ++i)
                {
                    checkedPositions_[position / 64u] |= std::uint64_t{1} << (position % 64u);
                }
            }
            const double inverseSegments = 1.0 / static_cast<double>(segments);
            const std::uint32_t coarsest = coarsestStride(interior);
            std::uint32_t sincePoll = 0u;
            // Pass k visits the odd multiples of coarsest / 2^k (the first pass every multiple), so every position
            // comes exactly once and the edge is covered evenly before it is covered finely.
            for (std::uint32_t stride = coarsest; stride > 0u; stride >>= 1u)
            {
                const std::uint64_t step = stride == coarsest ? stride : 2u * static_cast<std::uint64_t>(stride);
                for (std::uint64_t position = stride; position <= interior; position += step)
                {
                    if (skipPrefix && (checkedPositions_[position / 64u] >> (position % 64u) & 1u) != 0u)
                    {
                        continue;
                    }
                    if (ptc != nullptr && ++sincePoll == kTerminationPollInterval)
                    {
                        sincePoll = 0u;
                        if ((*ptc)())
                        {
                            return EdgeCheckResult::Interrupted;
                        }
                    }
                    if (!isValidAt(static_cast<std::uint32_t>(position), inverseSegments))
                    {
                        return EdgeCheckResult::Invalid;
                    }
                }
            }
            checksDone = interior;
            return EdgeCheckResult::Valid;
        }
    }  // namespace informed
}  // namespace gitstar
