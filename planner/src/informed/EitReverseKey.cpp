#include "gitstar/planner/informed/EitReverseKey.h"

namespace gitstar
{
    namespace informed
    {
        void EitReverseKey::compute(const ReverseEdgeTerms &terms, ReverseKeyValue &key) const
        {
            const double costToGoThroughEdge = terms.sourceCostToGo + terms.edgeCost;
            key[0] = costToGoThroughEdge + terms.targetCostToCome;
            key[1] = costToGoThroughEdge;
            key[2] = terms.sourceEffortToGo + terms.edgeEffort + terms.targetEffortToCome;
        }
    }  // namespace informed
}  // namespace gitstar
