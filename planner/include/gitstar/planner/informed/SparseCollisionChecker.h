#pragma once

#include <cstdint>
#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/informed/BisectionSchedule.h"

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

        /** Checks the interior states of edges in BisectionSchedule order, resuming where an earlier check of the
            same edge stopped. It does not remember anything per edge itself: the caller stores the count. */
        class SparseCollisionChecker
        {
        public:
            explicit SparseCollisionChecker(ompl::base::SpaceInformationPtr si);
            ~SparseCollisionChecker();
            SparseCollisionChecker(const SparseCollisionChecker &) = delete;
            SparseCollisionChecker &operator=(const SparseCollisionChecker &) = delete;

            /** Checks schedule positions [checksDone, min(target, segments - 1)) of the edge a -> b with the given
                segment count, and advances checksDone past every valid position checked. ptc (may be null) is
                polled every few hundred states so that long edges can be abandoned quickly. */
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

            ompl::base::SpaceInformationPtr si_;
            std::unique_ptr<ompl::base::State, StateDeleter> scratch_;
            BisectionSchedule schedule_;
            std::uint64_t numStateChecks_{0u};
        };
    }  // namespace informed
}  // namespace gitstar
