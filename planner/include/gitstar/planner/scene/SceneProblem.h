#pragma once

#include <string>
#include <vector>

#include "gitstar/planner/informed/SamplingGuide.h"
#include "gitstar/planner/problems/Problem.h"
#include "gitstar/planner/robot/RobotModel.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/FclGeometry.h"
#include "gitstar/planner/scene/SceneFile.h"

namespace gitstar
{
    namespace scene
    {
        /** A planning problem from a scene file: the scene snapshot, its FCL geometry and the robot are built
            once; every makeSetup() gives a new SpaceInformation with its own validity checker, so setups may
            be used on different threads at the same time. */
        class SceneProblem : public problems::Problem
        {
        public:
            /** Throws std::invalid_argument if the robot cannot be built, start/goal have the wrong size or a
                goal_approach / start_retreat cannot be followed collision-free.
                packagePath is searched for package:// meshes after the file's own package_path. */
            SceneProblem(SceneFile file, const std::string &baseDirectory,
                         const std::vector<std::string> &packagePath = {});

            std::string name() const override;
            std::string label() const override;
            unsigned int dimension() const override;
            double defaultBudget() const override;
            ompl::geometric::SimpleSetupPtr makeSetup() const override;

            const SceneFile &file() const { return file_; }
            const FclGeometryPtr &geometry() const { return geometry_; }
            const robot::RobotModelPtr &robot() const { return robot_; }
            /** Waypoints of the file's goal_approach and start_retreat (empty without them): makeSetup() gives
                them to every planner through a GuidedPathLengthObjective and the state space's sampler. */
            const informed::SamplingGuidePtr &guide() const { return guide_; }

            /** The same problem (sharing geometry and robot) without goal_approach and start_retreat, for
                measuring what the guide is worth. */
            problems::ProblemPtr withoutGuide() const;

        private:
            SceneFile file_;
            FclGeometryPtr geometry_;
            robot::RobotModelPtr robot_;
            informed::SamplingGuidePtr guide_;
        };

        /** A built-in scene by name (see builtinSceneNames()) or a scene file path (ending in .yaml or .yml).
            packagePath: directories searched for package:// names (URDF meshes, object meshes and octrees)
            after the file's own package_path lists (tools pass robot::packagePathFromEnvironment()). Throws
           std::invalid_argument naming the problem, or SceneLoadError for a bad file. */
        problems::ProblemPtr makeSceneProblem(const std::string &nameOrFile,
                                              const std::vector<std::string> &packagePath = {});
    }  // namespace scene
}  // namespace gitstar
