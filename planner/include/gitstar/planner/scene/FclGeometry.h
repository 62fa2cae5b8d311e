#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gitstar/planner/scene/FclShape.h"
#include "gitstar/planner/scene/Scene.h"

namespace gitstar
{
    namespace scene
    {
        class FclGeometry;
        using FclGeometryPtr = std::shared_ptr<const FclGeometry>;

        /** The FCL side of one scene snapshot: every shape's geometry (mesh BVHs and octrees included) with its
            world pose and world box. Built once per snapshot and afterwards only read, so the service can cache
            it next to the Scene and hand it to any number of CollisionWorlds on any threads. */
        class FclGeometry
        {
        public:
            /** One placed shape of the scene. */
            struct Entry
            {
                FclShape shape;
                Eigen::Isometry3d shapeToWorld;
                Eigen::AlignedBox3d worldBox;
                /** Index into scene()->objects(). */
                std::size_t objectIndex;
                /** Index into that object's shapes. */
                std::size_t shapeIndex;
            };

            /** The scene shape an entry was built from. */
            const ShapeGeometry &sourceGeometry(const Entry &entry) const
            {
                return scene_->objects()[entry.objectIndex].shapes[entry.shapeIndex].geometry;
            }

            /** Builds all geometry. Throws std::invalid_argument naming the object whose shape FCL rejects. */
            static FclGeometryPtr build(const ScenePtr &scene);

            const ScenePtr &scene() const { return scene_; }

            const std::vector<Entry> &entries() const { return entries_; }

            const std::string &objectName(const Entry &entry) const
            {
                return scene_->objects()[entry.objectIndex].name;
            }

        private:
            explicit FclGeometry(ScenePtr scene);

            ScenePtr scene_;
            std::vector<Entry> entries_;
        };
    }  // namespace scene
}  // namespace gitstar
