#pragma once

#include <cstddef>

#include "gitstar/planner/informed/ForwardPolicy.h"

namespace gitstar
{
    namespace genetic
    {
        /** ε_infl(D, N) = 1 + (log D + √D) / (√N + log N + 1), GIT*'s evolved inflation factor (git-star.md §1). */
        double adaptiveInflationFactor(unsigned int dimension, std::size_t numSamples);

        /** ε_trunc(N) = 1 + 3π / N, GIT*'s evolved truncation factor. */
        double adaptiveTruncationFactor(std::size_t numSamples);

        /** GIT*'s forward policy: effort-greedy (ε = ∞) before the first solution, then the adaptive inflation;
            ABIT*-style truncation with the adaptive factor. Either factor can be switched off (factor 1), which
            with both off is exactly EIT*'s policy. */
        class AdaptiveForwardPolicy final : public informed::ForwardPolicy
        {
        public:
            AdaptiveForwardPolicy(bool adaptiveInflation, bool adaptiveTruncation)
                : adaptiveInflation_(adaptiveInflation), adaptiveTruncation_(adaptiveTruncation)
            {
            }

            /** Only between queries. */
            void setAdaptiveInflation(bool on) { adaptiveInflation_ = on; }
            void setAdaptiveTruncation(bool on) { adaptiveTruncation_ = on; }
            bool adaptiveInflation() const { return adaptiveInflation_; }
            bool adaptiveTruncation() const { return adaptiveTruncation_; }

            double inflationFactor(const informed::ForwardPolicyInputs &inputs) const override;
            double truncationFactor(const informed::ForwardPolicyInputs &inputs) const override;
            std::string name() const override { return "gitstar"; }

        private:
            bool adaptiveInflation_;
            bool adaptiveTruncation_;
        };
    }  // namespace genetic
}  // namespace gitstar
