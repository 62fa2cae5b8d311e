#include "gitstar/planner/informed/EitForwardPolicy.h"

#include <limits>

namespace gitstar
{
    namespace informed
    {
        double EitForwardPolicy::inflationFactor(const ForwardPolicyInputs &inputs) const
        {
            // EIT* found empirically that switching straight to ε = 1 after the first solution converges fastest.
            return inputs.hasSolution ? 1.0 : std::numeric_limits<double>::infinity();
        }

        double EitForwardPolicy::truncationFactor(const ForwardPolicyInputs & /*inputs*/) const
        {
            return 1.0;
        }
    }  // namespace informed
}  // namespace gitstar
