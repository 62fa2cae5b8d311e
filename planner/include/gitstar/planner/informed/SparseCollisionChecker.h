#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/informed/BisectionSchedule.h"

namespace ompl
{
    namespace base
    {
        class RealVectorStateSpace;
    }
}  // namespace ompl

namespace gitstar
{
    namespace informed
    {
        /** Outcome of checking (part of) an edge. */
        enum class EdgeCheckResult
        {
            /** Every requested position is valid. */
            Valid,
            /** A position is invalid. */
            Invalid,
            /** The termination condition fired; the positions checked so far are valid. */
            Interrupted
        };

        /** Checks the interior states of edges, resuming where an earlier check of the same edge stopped. It does
            not remember anything per edge itself: the caller stores the count.

            Sparse levels (fewer checks than the edge has interior states) visit a prefix of the BisectionSchedule,
            so that levels nest and a count describes exactly what has been checked. A full-resolution check only
            has to visit every remaining position once, in any order: it marks the checked prefix in a bit set and
            sweeps the rest with power-of-two strides, coarse to fine. That costs a few instructions per position
            instead of a walk of the bisection tree, which matters because full checks of the forward search are
            most of the states an informed planner checks. */
        class SparseCollisionChecker
        {
        public:
            explicit SparseCollisionChecker(ompl::base::SpaceInformationPtr si);
            ~SparseCollisionChecker();
            SparseCollisionChecker(const SparseCollisionChecker &) = delete;
            SparseCollisionChecker &operator=(const SparseCollisionChecker &) = delete;

            /** Checks schedule positions [checksDone, min(target, segments - 1)) of the edge a -> b with the given
                segment count, and advances checksDone past every valid position checked. ptc (may be null) is
                polled every few hundred states so that long edges can be abandoned quickly. A full check that is
                interrupted leaves checksDone where it was: its positions are not a schedule prefix. */
            EdgeCheckResult check(const ompl::base::State *a, const ompl::base::State *b, std::uint32_t segments,
                                  std::uint32_t &checksDone, std::uint32_t target,
                                  const ompl::base::PlannerTerminationCondition *ptc);

            /** Number of interior states tested so far. */
            std::uint64_t numStateChecks() const { return numStateChecks_; }

        private:
            struct StateDeleter
            {
                ompl::base::SpaceInformation *si;
                void operator()(ompl::base::State *state) const { si->freeState(state); }
            };

            /** Checks the next positions of the bisection schedule until checksDone reaches end. */
            EdgeCheckResult checkSchedulePrefix(std::uint32_t segments, std::uint32_t &checksDone, std::uint32_t end,
                                                const ompl::base::PlannerTerminationCondition *ptc);

            /** Checks every interior position that the first checksDone schedule positions did not cover. */
            EdgeCheckResult checkRemainder(std::uint32_t segments, std::uint32_t &checksDone,
                                           const ompl::base::PlannerTerminationCondition *ptc);

            /** Sets up interpolation along a -> b. */
            void beginEdge(const ompl::base::State *a, const ompl::base::State *b);

            /** Tests the state at grid position `position` of `segments`. */
            bool isValidAt(std::uint32_t position, double inverseSegments);

            ompl::base::SpaceInformationPtr si_;
            /** Set when the space is exactly OMPL's RealVectorStateSpace: its interpolation is then done here
                without a virtual call, with the same arithmetic, so results are bit-for-bit unchanged. */
            const ompl::base::RealVectorStateSpace *realVectorSpace_{nullptr};
            std::unique_ptr<ompl::base::State, StateDeleter> scratch_;
            BisectionSchedule schedule_;
            const ompl::base::State *from_{nullptr};
            const ompl::base::State *to_{nullptr};
            std::vector<double> difference_;
            std::vector<std::uint64_t> checkedPositions_;
            std::uint64_t numStateChecks_{0u};
        };
    }  // namespace informed
}  // namespace gitstar
