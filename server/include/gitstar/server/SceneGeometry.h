#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <fcl/narrowphase/collision_object.h>

#include "gitstar/v1/scene.pb.h"

namespace gitstar
{
    namespace server
    {
        /** A scene as the server keeps it: the message it came from, its content id, and FCL collision objects
            built once. Immutable after construction, so every worker may read it concurrently (FCL's collide()
            only reads const objects; each checker owns its own robot object). */
        class SceneGeometry
        {
        public:
            /** Builds the geometry. The scene must have passed validateScene(). Throws std::invalid_argument
                naming the object when FCL refuses a shape (e.g. an unreadable octomap). */
            explicit SceneGeometry(v1::Scene scene);

            const v1::Scene &scene() const { return scene_; }
            const std::string &id() const { return id_; }
            /** Approximate bytes held: the message plus the geometry built from it. */
            std::size_t sizeBytes() const { return sizeBytes_; }
            const std::vector<std::shared_ptr<const fcl::CollisionObjectd>> &objects() const { return objects_; }

            /** The workspace box: the scene's own, or the bounding box of its finite objects, grown by 10 %
                (the unit cube for an empty scene). */
            const fcl::AABBd &workspace() const { return workspace_; }

            /** True if the probe (a caller-owned object whose AABB is up to date) touches any object. */
            bool collides(const fcl::CollisionObjectd &probe) const;

        private:
            v1::Scene scene_;
            std::string id_;
            std::size_t sizeBytes_{0};
            std::vector<std::shared_ptr<const fcl::CollisionObjectd>> objects_;
            std::vector<bool> unbounded_;
            fcl::AABBd workspace_;
        };

        using SceneGeometryPtr = std::shared_ptr<const SceneGeometry>;

        /** The content id of a scene: lower-case hex SHA-256 of its deterministic serialisation. */
        std::string sceneContentId(const v1::Scene &scene);
    }  // namespace server
}  // namespace gitstar
