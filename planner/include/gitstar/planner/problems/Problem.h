#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>

namespace gitstar
{
    namespace problems
    {
        /** What names a benchmark problem: the names and defaults that gitstar-bench, the server and the RGP
            trainer share. */
        struct ProblemSpec
        {
            /** dividing_walls, random_rectangles, random_rectangles_pdt, goal_enclosure, goal_enclosure_wide, a
                built-in scene name, or a scene file path. */
            std::string name{"dividing_walls"};
            /** Dimension of the hypercube problems; ignored by robot scenes. */
            unsigned int dimension{4u};
            /** Random Rectangles: the k-th solvable seed, counting from 1. */
            unsigned int instance{1u};
            /** Validity-checking resolution as a fraction of the space's maximum extent (PDT's 5e-6). */
            double resolution{5e-6};
            /** Scene files: directories searched for package:// names (URDF meshes, object meshes and octrees)
                after the file's own package_path lists.
                gitstar-bench fills it from GITSTAR_PACKAGE_PATH and ROS_PACKAGE_PATH; the server leaves it
                empty, because it reads no files for clients. */
            std::vector<std::string> packagePath{};
            /** Scenes: give the planners the file's goal_approach / start_retreat waypoints (SceneProblem).
                gitstar-bench --no-sampling-guide clears it to measure the planners without them. */
            bool samplingGuide{true};
        };

        /** A planning problem that can hand out any number of independent, ready-to-plan SimpleSetups. It is
            immutable once built, so one instance may be shared by threads. */
        class Problem
        {
        public:
            virtual ~Problem() = default;

            /** Canonical name, e.g. "dividing_walls". */
            virtual std::string name() const = 0;

            /** Short label for tables, e.g. "DW-R4" or "RR-R8#3". */
            virtual std::string label() const = 0;

            /** Dimension of the state space. */
            virtual unsigned int dimension() const = 0;

            /** The paper's time budget for this problem, in seconds. */
            virtual double defaultBudget() const = 0;

            /** A fresh SimpleSetup: state space, validity checker at the problem's resolution, start, goal and a
                path-length objective whose threshold is 0 (never satisfied), already set up. Each call returns a
                new, independent object; the validity checker is safe to use from the thread that owns it. */
            virtual ompl::geometric::SimpleSetupPtr makeSetup() const = 0;
        };

        using ProblemPtr = std::shared_ptr<const Problem>;

        /** Builds the problem named by spec. Throws std::invalid_argument whose message names the bad field
            ("problem", "dim", "instance" or "resolution") and what was expected. */
        ProblemPtr makeProblem(const ProblemSpec &spec);

        /** Names of the built-in problems, in the order tools list them. */
        std::vector<std::string> builtinProblemNames();
    }  // namespace problems
}  // namespace gitstar
