// libFuzzer target for the scene loader: any input must either parse or throw SceneLoadError. Anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug. Built by run_scene_loader_fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gitstar/planner/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        // Relative file names resolve into a directory that does not exist.
        gitstar::scene::parseSceneYaml(text, "/nonexistent-gitstar-fuzz");
    }
    catch (const gitstar::scene::SceneLoadError &)
    {
    }
    return 0;
}
