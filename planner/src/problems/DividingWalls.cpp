#include "gitstar/planner/problems/DividingWalls.h"

#include <array>
#include <string>

#include "gitstar/planner/problems/PaperBudget.h"

namespace gitstar
{
    namespace problems
    {
        namespace
        {
            /** A slab: thin along one axis, and wider than the bounds along every other one, so it spans them. */
            AlignedBox slab(unsigned int n, unsigned int axis, double centre, double thickness)
            {
                std::vector<double> centres(n, 0.5);
                std::vector<double> widths(n, 3.0);
                centres[axis] = centre;
                widths[axis] = thickness;
                return AlignedBox::fromCentre(centres, widths);
            }
        }  // namespace

        std::shared_ptr<const BoxProblem> makeDividingWalls(unsigned int n, double resolution)
        {
            auto world = std::make_shared<BoxWorld>(BoxWorld::unitHypercube(n));
            const std::array<double, 3> wallCentres{0.25, 0.50, 0.75};
            const std::array<double, 3> wallThicknesses{0.05, 0.10, 0.05};
            for (std::size_t i = 0u; i < wallCentres.size(); ++i)
            {
                world->addObstacle(slab(n, 0u, wallCentres[i], wallThicknesses[i]));
            }
            const std::array<double, 6> gapWidths{0.05, 0.03, 0.01, 0.01, 0.03, 0.05};
            for (std::size_t k = 1u; k <= gapWidths.size(); ++k)
            {
                world->addAntiObstacle(slab(n, 1u, static_cast<double>(k) / 7.0, gapWidths[k - 1u]));
            }

            BoxProblemDefinition definition;
            definition.name = "dividing_walls";
            definition.label = "DW-R" + std::to_string(n);
            definition.world = world;
            definition.start.assign(n, 0.5);
            definition.goal.assign(n, 0.5);
            definition.start[0] = 0.05;
            definition.goal[0] = 0.95;
            definition.budget = paperBudget(n, 0.3, 0.6);
            definition.resolution = resolution;
            return std::make_shared<const BoxProblem>(std::move(definition));
        }
    }  // namespace problems
}  // namespace gitstar
