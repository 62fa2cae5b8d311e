#pragma once

#include <string>
#include <vector>

namespace gitstar
{
    namespace scene
    {
        /** Names of the built-in scenes for the 7-DoF arm: cup_placement, shelf_insertion, kitchen. */
        std::vector<std::string> builtinSceneNames();

        /** The YAML text of a built-in scene (the same as planner/scenes/<name>.yaml), or "" if unknown. */
        std::string builtinSceneYaml(const std::string &name);
    }  // namespace scene
}  // namespace gitstar
