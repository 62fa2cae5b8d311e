#include "gitstar/planner/scene/Scene.h"

#include <algorithm>
#include <stdexcept>

#include "gitstar/planner/scene/SceneHash.h"

namespace gitstar
{
    namespace scene
    {
        ScenePtr Scene::create(std::vector<SceneObject> objects)
        {
            std::sort(objects.begin(), objects.end(),
                      [](const SceneObject &a, const SceneObject &b) { return a.name < b.name; });
            for (std::size_t i = 0; i < objects.size(); ++i)
            {
                if (objects[i].name.empty())
                {
                    throw std::invalid_argument("scene: an object has an empty name");
                }
                if (i > 0 && objects[i].name == objects[i - 1].name)
                {
                    throw std::invalid_argument("scene: object '" + objects[i].name + "' is defined twice");
                }
            }
            return ScenePtr(new Scene(std::move(objects)));
        }

        Scene::Scene(std::vector<SceneObject> objects)
            : objects_(std::move(objects)), hash_(sha256Hex(canonicalSerialisation(objects_)))
        {
        }

        std::size_t Scene::shapeCount() const
        {
            std::size_t count = 0;
            for (const auto &object : objects_)
            {
                count += object.shapes.size();
            }
            return count;
        }
    }  // namespace scene
}  // namespace gitstar
