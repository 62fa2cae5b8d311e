#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace scene
    {
        /** A named rigid obstacle: a pose in the world and the shapes it is made of. */
        struct SceneObject
        {
            std::string name;
            Pose pose;
            std::vector<Shape> shapes;
        };

        class Scene;
        using ScenePtr = std::shared_ptr<const Scene>;

        /** An immutable snapshot of the obstacles. Objects are kept sorted by name, and the content hash is
            computed once at construction, so a snapshot can be shared freely between threads and used as a cache
            key. */
        class Scene
        {
        public:
            /** Throws std::invalid_argument if two objects share a name or an object has no name. */
            static ScenePtr create(std::vector<SceneObject> objects);

            /** The objects, sorted by name. */
            const std::vector<SceneObject> &objects() const { return objects_; }

            /** Lower-case hex SHA-256 of the canonical serialisation (see SceneHash.h). */
            const std::string &hash() const { return hash_; }

            /** Total number of shapes over all objects. */
            std::size_t shapeCount() const;

        private:
            explicit Scene(std::vector<SceneObject> objects);

            std::vector<SceneObject> objects_;
            std::string hash_;
        };
    }  // namespace scene
}  // namespace gitstar
