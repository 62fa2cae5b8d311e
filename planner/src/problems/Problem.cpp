#include "gitstar/planner/problems/Problem.h"

#include <cmath>
#include <stdexcept>

#include "gitstar/planner/problems/DividingWalls.h"
#include "gitstar/planner/problems/GoalEnclosure.h"
#include "gitstar/planner/problems/RandomRectangles.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace gitstar
{
    namespace problems
    {
        namespace
        {
            /** Hypercube problems are defined for any n >= 2; the cap only guards against typos such as 1000. */
            constexpr unsigned int maxDimension = 64u;
            /** The seed scan for instance k tries O(k) layouts; beyond this it is more likely a mistake. */
            constexpr unsigned int maxInstance = 1000u;

            std::string joined(const std::vector<std::string> &names)
            {
                std::string text;
                for (const std::string &name : names)
                {
                    text += (text.empty() ? "" : ", ") + name;
                }
                return text;
            }

            bool endsWith(const std::string &text, const std::string &suffix)
            {
                return text.size() >= suffix.size() &&
                       text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
            }

            /** Robot scenes: the built-in ones by name, or a scene file. */
            bool namesScene(const std::string &name)
            {
                for (const std::string &scene : scene::builtinSceneNames())
                {
                    if (name == scene)
                    {
                        return true;
                    }
                }
                return endsWith(name, ".yaml") || endsWith(name, ".yml");
            }

            void validateCommonFields(const ProblemSpec &spec)
            {
                if (spec.instance < 1u || spec.instance > maxInstance)
                {
                    throw std::invalid_argument("instance: must be in [1, " + std::to_string(maxInstance) + "], got " +
                                                std::to_string(spec.instance));
                }
                if (!std::isfinite(spec.resolution) || spec.resolution <= 0.0 || spec.resolution > 1.0)
                {
                    throw std::invalid_argument(
                        "resolution: must be in (0, 1] (a fraction of the maximum extent), got " +
                        std::to_string(spec.resolution));
                }
            }

            void validateDimension(const ProblemSpec &spec)
            {
                if (spec.dimension < 2u || spec.dimension > maxDimension)
                {
                    throw std::invalid_argument("dim: must be in [2, " + std::to_string(maxDimension) + "] for " +
                                                spec.name + ", got " + std::to_string(spec.dimension));
                }
            }
        }  // namespace

        std::vector<std::string> builtinProblemNames()
        {
            std::vector<std::string> names{"dividing_walls", "random_rectangles", "random_rectangles_pdt",
                                           "goal_enclosure", "goal_enclosure_wide"};
            for (const std::string &scene : scene::builtinSceneNames())
            {
                names.push_back(scene);
            }
            return names;
        }

        ProblemPtr makeProblem(const ProblemSpec &spec)
        {
            if (namesScene(spec.name))
            {
                // The robot's own model fixes the dimension and the collision resolution of a scene.
                ProblemPtr problem = scene::makeSceneProblem(spec.name, spec.packagePath);
                const auto *sceneProblem = dynamic_cast<const scene::SceneProblem *>(problem.get());
                if (!spec.samplingGuide && sceneProblem != nullptr)
                {
                    return sceneProblem->withoutGuide();
                }
                return problem;
            }
            const std::vector<std::string> known = builtinProblemNames();
            bool isKnown = false;
            for (const std::string &name : known)
            {
                isKnown = isKnown || name == spec.name;
            }
            if (!isKnown)
            {
                throw std::invalid_argument("unknown problem '" + spec.name + "'; expected one of " + joined(known) +
                                            ", or a scene file (.yaml)");
            }
            validateCommonFields(spec);
            validateDimension(spec);

            const unsigned int n = spec.dimension;
            if (spec.name == "dividing_walls")
            {
                return makeDividingWalls(n, spec.resolution);
            }
            if (spec.name == "random_rectangles")
            {
                return makeRandomRectangles(RandomRectanglesVariant::Paper, n, spec.instance, spec.resolution);
            }
            if (spec.name == "random_rectangles_pdt")
            {
                return makeRandomRectangles(RandomRectanglesVariant::Pdt, n, spec.instance, spec.resolution);
            }
            if (spec.name == "goal_enclosure")
            {
                return makeGoalEnclosure(n, spec.resolution, GoalEnclosureVariant::Pdt);
            }
            return makeGoalEnclosure(n, spec.resolution, GoalEnclosureVariant::Wide);
        }
    }  // namespace problems
}  // namespace gitstar
