#pragma once

#include <stdexcept>
#include <string>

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
            paths are resolved against the file's directory. Throws SceneLoadError and nothing else for any
            input. */
        SceneFile loadSceneFile(const std::string &path);

        /** The same for YAML text; relative paths are resolved against baseDirectory. */
        SceneFile parseSceneYaml(const std::string &text, const std::string &baseDirectory = ".");
    }  // namespace scene
}  // namespace gitstar
