#include "gitstar/planner/EITstar.h"

#include "gitstar/planner/informed/EitForwardPolicy.h"
#include "gitstar/planner/informed/EitReverseKey.h"

namespace gitstar
{
    EITstar::EITstar(const ompl::base::SpaceInformationPtr &si)
        : informed::InformedTreePlanner(si, "EITstar", std::make_unique<informed::EitReverseKey>(),
                                        std::make_unique<informed::EitForwardPolicy>(), nullptr)
    {
    }

    EITstar::~EITstar() = default;
}  // namespace gitstar
