#include <stdexcept>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/server/PlanningService.h"

namespace gitstar
{
    namespace server
    {
        std::vector<std::string> heuristicNames()
        {
            return heuristic::builtinHeuristicNames();
        }

        grpc::Status checkHeuristic(const std::string &text, const std::string &field)
        {
            if (text.empty() || heuristic::builtinHeuristicText(text))
            {
                return grpc::Status::OK;
            }
            // Not a built-in name: it must be heuristic text. Unlike the command-line tools, the server never
            // treats it as a path, so a request cannot make it read files.
            try
            {
                heuristic::parseHeuristic(text);
                return grpc::Status::OK;
            }
            catch (const std::invalid_argument &error)
            {
                return invalidField(field, std::string("unknown heuristic: not a built-in name and not valid "
                                                       "heuristic text (") +
                                               error.what() + ")");
            }
        }
    }  // namespace server
}  // namespace gitstar
