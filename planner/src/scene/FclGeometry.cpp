#include "gitstar/planner/scene/FclGeometry.h"

#include <stdexcept>

namespace gitstar
{
    namespace scene
    {
        FclGeometryPtr FclGeometry::build(const ScenePtr &scene)
        {
            if (!scene)
            {
                throw std::invalid_argument("FclGeometry: null scene");
            }
            return FclGeometryPtr(new FclGeometry(scene));
        }

        FclGeometry::FclGeometry(ScenePtr scene) : scene_(std::move(scene))
        {
            const auto &objects = scene_->objects();
            entries_.reserve(scene_->shapeCount());
            for (std::size_t i = 0; i < objects.size(); ++i)
            {
                const Eigen::Isometry3d objectToWorld = objects[i].pose.toIsometry();
                for (std::size_t s = 0; s < objects[i].shapes.size(); ++s)
                {
                    const Shape &shape = objects[i].shapes[s];
                    try
                    {
                        FclShape fclShape(shape.geometry);
                        const Eigen::Isometry3d shapeToWorld = objectToWorld * shape.pose.toIsometry();
                        const Eigen::AlignedBox3d box = fclShape.worldBox(shapeToWorld);
                        entries_.push_back(Entry{std::move(fclShape), shapeToWorld, box, i, s});
                    }
                    catch (const std::invalid_argument &error)
                    {
                        throw std::invalid_argument("object '" + objects[i].name + "': shapes[" + std::to_string(s) +
                                                    "]: " + error.what());
                    }
                }
            }
        }
    }  // namespace scene
}  // namespace gitstar
