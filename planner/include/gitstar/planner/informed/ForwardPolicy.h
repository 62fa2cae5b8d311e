#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace gitstar
{
    namespace informed
    {
        /** What a forward policy may base its factors on. */
        struct ForwardPolicyInputs
        {
            /** D: dimension of the state space. */
            unsigned int dimension{0u};
            /** N: number of states in the graph (samples, starts and goals). */
            std::size_t numSamples{0u};
            /** Whether an exact solution has been found in this query. */
            bool hasSolution{false};
        };

        /** Shapes the forward search: how greedily it selects edges (inflation) and when the current batch's
            forward search is considered done (truncation). */
        class ForwardPolicy
        {
        public:
            virtual ~ForwardPolicy() = default;

            /** ε in the forward edge selection: infinity means "greedy on effort", 1 means "A* on the admissible
                lower bound", values in between trade the two. */
            virtual double inflationFactor(const ForwardPolicyInputs &inputs) const = 0;

            /** The batch's forward search ends once c_best <= factor * (smallest forward lower bound). 1 is EIT*'s
                own rule: stop when no queued edge can improve the solution. */
            virtual double truncationFactor(const ForwardPolicyInputs &inputs) const = 0;

            virtual std::string name() const = 0;
        };

        using ForwardPolicyPtr = std::unique_ptr<ForwardPolicy>;
    }  // namespace informed
}  // namespace gitstar
