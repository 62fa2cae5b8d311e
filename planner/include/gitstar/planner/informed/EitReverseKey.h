#pragma once

#include "gitstar/planner/informed/ReverseKey.h"

namespace gitstar
{
    namespace informed
    {
        /** EIT*'s reverse-queue order: (ĥ_s + ĉ + ĝ_t, ĥ_s + ĉ, ē_s + ē_st + d̄_t). The first component makes the
            reverse search an A* towards the start on admissible costs; effort breaks the remaining ties. */
        class EitReverseKey final : public ReverseKey
        {
        public:
            void compute(const ReverseEdgeTerms &terms, ReverseKeyValue &key) const override;
            unsigned int numComponents() const override { return 3u; }
            bool leadsWithAdmissibleCost() const override { return true; }
            std::string name() const override { return "eitstar"; }
        };
    }  // namespace informed
}  // namespace gitstar
