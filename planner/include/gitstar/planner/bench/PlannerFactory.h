#pragma once

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace gitstar
{
    /** Creates planners by their wire and command-line names: gitstar, eitstar, rrtconnect, rrtstar,
        informedrrtstar, bitstar, abitstar, aitstar. A name may carry a heuristic, "gitstar:paper", and declared
        parameters after '@', "gitstar:paper@use_potential_field=0@batch_size=200". This is the one place that maps
        names to planners, shared by gitstar-bench, the server and the RGP trainer. */
    class PlannerFactory
    {
    public:
        /** Throws std::invalid_argument naming the planner, heuristic or parameter that is unknown or bad. */
        static ompl::base::PlannerPtr create(const std::string &name, const ompl::base::SpaceInformationPtr &si);

        /** Throws the std::invalid_argument that create() would throw for this name, without building anything.
            Parameters after '@' are checked only by create(), which has a planner to check them against. */
        static void validate(const std::string &name);

        /** True if create() would accept this name. */
        static bool isKnown(const std::string &name);

        /** All planner names, without heuristic suffixes. */
        static std::vector<std::string> names();
    };
}  // namespace gitstar
