#pragma once

#include <cstdint>
#include <utility>

#include <ompl/base/StateValidityChecker.h>

namespace gitstar
{
    namespace bench
    {
        /** Forwards to another validity checker and counts the calls. Not thread-safe: one planner thread checks,
            and the count is read once the planner has returned. */
        class CountingValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            CountingValidityChecker(ompl::base::SpaceInformation *si, ompl::base::StateValidityCheckerPtr inner)
                : ompl::base::StateValidityChecker(si), inner_(std::move(inner))
            {
                specs_ = inner_->getSpecs();
            }

            bool isValid(const ompl::base::State *state) const override
            {
                ++calls_;
                return inner_->isValid(state);
            }

            bool isValid(const ompl::base::State *state, double &dist) const override
            {
                ++calls_;
                return inner_->isValid(state, dist);
            }

            bool isValid(const ompl::base::State *state, double &dist, ompl::base::State *validState,
                         bool &validStateAvailable) const override
            {
                ++calls_;
                return inner_->isValid(state, dist, validState, validStateAvailable);
            }

            double clearance(const ompl::base::State *state) const override { return inner_->clearance(state); }

            double clearance(const ompl::base::State *state, ompl::base::State *validState,
                             bool &validStateAvailable) const override
            {
                return inner_->clearance(state, validState, validStateAvailable);
            }

            std::uint64_t calls() const { return calls_; }

        private:
            ompl::base::StateValidityCheckerPtr inner_;
            mutable std::uint64_t calls_{0u};
        };
    }  // namespace bench
}  // namespace gitstar
