#pragma once

#include "gitstar/planner/informed/ForwardPolicy.h"

namespace gitstar
{
    namespace informed
    {
        /** EIT*'s forward search: effort-greedy (ε = ∞) until the first solution, then ordered by the admissible
            lower bound (ε = 1); no truncation beyond "nothing left can improve the solution". */
        class EitForwardPolicy final : public ForwardPolicy
        {
        public:
            double inflationFactor(const ForwardPolicyInputs &inputs) const override;
            double truncationFactor(const ForwardPolicyInputs &inputs) const override;
            std::string name() const override { return "eitstar"; }
        };
    }  // namespace informed
}  // namespace gitstar
