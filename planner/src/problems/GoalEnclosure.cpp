#include "gitstar/planner/problems/GoalEnclosure.h"

#include <string>

#include "gitstar/planner/problems/PaperBudget.h"

namespace gitstar
{
    namespace problems
    {
        std::shared_ptr<const BoxProblem> makeGoalEnclosure(unsigned int n, double resolution,
                                                            GoalEnclosureVariant variant)
        {
            const bool wide = variant == GoalEnclosureVariant::Wide;
            const double startX0 = wide ? 0.1 : 0.3;
            const double goalX0 = wide ? 0.6 : 0.7;
            const double outerSide = wide ? 0.4 : 0.25;
            const double cavitySide = 0.2;

            std::vector<double> goal(n, 0.5);
            goal[0] = goalX0;
            auto world = std::make_shared<BoxWorld>(BoxWorld::unitHypercube(n));
            world->addObstacle(AlignedBox::fromCentre(goal, std::vector<double>(n, outerSide)));
            world->addAntiObstacle(AlignedBox::fromCentre(goal, std::vector<double>(n, cavitySide)));

            // The opening spans the +x0 wall's thickness and is as wide as the cavity in every other dimension.
            // Its x0 faces are computed with the same expressions as the cavity's and the shell's faces, so the
            // three boxes meet exactly, without a rounding sliver between them.
            AlignedBox opening =
                AlignedBox::fromCentre(std::vector<double>(n, 0.5), std::vector<double>(n, cavitySide));
            opening.lower[0] = goalX0 + 0.5 * cavitySide;
            opening.upper[0] = goalX0 + 0.5 * outerSide;
            world->addAntiObstacle(opening);

            BoxProblemDefinition definition;
            definition.name = wide ? "goal_enclosure_wide" : "goal_enclosure";
            definition.label = (wide ? "GEW-R" : "GE-R") + std::to_string(n);
            definition.world = world;
            definition.start.assign(n, 0.5);
            definition.start[0] = startX0;
            definition.goal = goal;
            definition.budget = paperBudget(n, 0.1, 0.5);
            definition.resolution = resolution;
            return std::make_shared<const BoxProblem>(std::move(definition));
        }
    }  // namespace problems
}  // namespace gitstar
