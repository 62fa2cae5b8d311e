#pragma once

#include <array>
#include <memory>
#include <string>

namespace gitstar
{
    namespace informed
    {
        /** Everything the engine knows about a reverse edge (x_s -> x_t) when it queues it. x_s is in the reverse
            tree, x_t is the state it would reach. Efforts are converted to doubles (unknown effort = infinity).
            Potential and importance are filled only when the key asks for them; otherwise they are 0. */
        struct ReverseEdgeTerms
        {
            double sourceCostToCome{0.0};    ///< ĝ_s
            double targetCostToCome{0.0};    ///< ĝ_t
            double sourceCostToGo{0.0};      ///< ĥ_s
            double targetCostToGo{0.0};      ///< ĥ_t (infinity while x_t is not in the reverse tree)
            double edgeCost{0.0};            ///< ĉ_st
            double sourceEffortToGo{0.0};    ///< ē_s
            double edgeEffort{0.0};          ///< ē_st
            double targetEffortToCome{0.0};  ///< d̄_t
            double sourcePotential{0.0};     ///< U_s
            double targetPotential{0.0};     ///< U_t
            double targetImportance{0.0};    ///< w_t
            double dimension{0.0};           ///< D
            double numSamples{0.0};          ///< N

            /** The admissible solution cost through the edge, k1 = ĥ_s + ĉ_st + ĝ_t. The engine reads this for
                suspension, pruning and as a lower bound whatever the key orders by. */
            double admissibleCost() const { return sourceCostToGo + edgeCost + targetCostToCome; }
        };

        /** Up to three doubles compared lexicographically; unused trailing components stay 0. */
        using ReverseKeyValue = std::array<double, 3>;

        /** Orders the reverse queue: the smallest key is expanded first. This is the one point where GIT* differs
            from EIT* in the reverse search. Implementations must be cheap and must not keep state that depends
            on the order of calls, because the engine recomputes keys whenever their terms change. */
        class ReverseKey
        {
        public:
            virtual ~ReverseKey() = default;

            /** Writes the key of an edge. */
            virtual void compute(const ReverseEdgeTerms &terms, ReverseKeyValue &key) const = 0;

            /** How many of the three components compute() writes (1 to 3). */
            virtual unsigned int numComponents() const = 0;

            /** Whether compute() reads the potentials U_s, U_t. If not, the engine does not ask for them. */
            virtual bool needsPotential() const { return false; }

            /** Whether compute() reads the importance w_t. */
            virtual bool needsImportance() const { return false; }

            /** True if the first component is exactly the admissible cost k1. The queue then finds its minimum
                admissible cost at the top and needs no second heap. Only say so if it is exactly true. */
            virtual bool leadsWithAdmissibleCost() const { return false; }

            /** A short name for logs. */
            virtual std::string name() const = 0;
        };

        using ReverseKeyPtr = std::unique_ptr<ReverseKey>;
    }  // namespace informed
}  // namespace gitstar
