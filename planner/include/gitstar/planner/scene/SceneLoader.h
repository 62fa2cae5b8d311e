#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "gitstar/planner/scene/SceneFile.h"

namespace gitstar
{
    namespace scene
    {
        /** A scene file that is not valid. The message names the object (if any) and the field, e.g.
            "object 'shelf': field 'shapes[1].size': must be positive, got -0.2". */
        class SceneLoadError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** Reads and validates a YAML scene file (format in docs/scenes.md). Relative mesh, octree and URDF
            paths are resolved against the file's directory. package:// names in them are looked up in the
            file's top-level package_path, then the robot's package_path, then packagePath: the directories the
            tool took from its environment (robot::packagePathFromEnvironment()); the loader reads no
            environment itself. Throws SceneLoadError and nothing else for any input. */
        SceneFile loadSceneFile(const std::string &path, const std::vector<std::string> &packagePath = {});

        /** The same for YAML text; relative paths are resolved against baseDirectory. */
        SceneFile parseSceneYaml(const std::string &text, const std::string &baseDirectory = ".",
                                 const std::vector<std::string> &packagePath = {});
    }  // namespace scene
}  // namespace gitstar
