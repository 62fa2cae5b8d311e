#include "gitstar/server/UrdfRobotWorld.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <octomap/OcTree.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <tinyxml.h>

#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/scene/FclGeometry.h"
#include "gitstar/planner/scene/Scene.h"

namespace gitstar
{
    namespace server
    {
        namespace
        {
            /** Metres a joint-space motion may move any robot point between two state checks: the built-in
                arm scenes' resolution, so a contact shallower than about a millimetre can go unseen. */
            constexpr double kMotionResolution = 0.002;

            /** Refuses <collision> meshes: they name files, and the server reads none. */
            void refuseCollisionMeshes(const std::string &urdf)
            {
                TiXmlDocument document;
                document.Parse(urdf.c_str());
                if (document.Error())
                {
                    throw UrdfRejected("robot.urdf: not well-formed XML (line " + std::to_string(document.ErrorRow()) +
                                       ", column " + std::to_string(document.ErrorCol()) +
                                       "): " + document.ErrorDesc());
                }
                const TiXmlElement *robot = document.RootElement();
                if (robot == nullptr || std::string(robot->Value()) != "robot")
                {
                    throw UrdfRejected("robot.urdf: the root element must be <robot>");
                }
                for (const TiXmlElement *link = robot->FirstChildElement("link"); link != nullptr;
                     link = link->NextSiblingElement("link"))
                {
                    for (const TiXmlElement *collision = link->FirstChildElement("collision"); collision != nullptr;
                         collision = collision->NextSiblingElement("collision"))
                    {
                        const TiXmlElement *geometry = collision->FirstChildElement("geometry");
                        const TiXmlElement *mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
                        if (mesh != nullptr)
                        {
                            const char *name = link->Attribute("name");
                            const char *file = mesh->Attribute("filename");
                            throw UrdfRejected("robot.urdf: link '" + std::string(name ? name : "") +
                                               "': collision mesh '" + std::string(file ? file : "") +
                                               "' refers to a file, and the server reads no files; use box, "
                                               "sphere or cylinder collision shapes");
                        }
                    }
                }
            }

            scene::Pose toPose(const v1::Pose &pose)
            {
                scene::Pose result;
                result.position = Eigen::Vector3d(pose.x(), pose.y(), pose.z());
                const bool identity = pose.qx() == 0.0 && pose.qy() == 0.0 && pose.qz() == 0.0 && pose.qw() == 0.0;
                if (!identity)
                {
                    result.orientation = Eigen::Quaterniond(pose.qw(), pose.qx(), pose.qy(), pose.qz()).normalized();
                }
                return result;
            }

            scene::Octree toOctree(const v1::Octree &message)
            {
                scene::Octree octree;
                octree.resolution = message.resolution();
                if (message.octomap_binary().empty())
                {
                    for (int i = 0; i + 2 < message.occupied_centers_size(); i += 3)
                    {
                        octree.occupiedCentres.emplace_back(message.occupied_centers(i),
                                                            message.occupied_centers(i + 1),
                                                            message.occupied_centers(i + 2));
                    }
                    return octree;
                }
                octomap::OcTree tree(message.resolution());
                std::istringstream in(message.octomap_binary());
                if (!tree.readBinaryData(in))
                {
                    throw std::invalid_argument("octree.octomap_binary: not a readable OctoMap binary tree");
                }
                // Pruned leaves stand for many voxels; the library's octree lists finest-level voxels.
                tree.expand();
                octree.resolution = tree.getResolution();
                for (auto leaf = tree.begin_leafs(); leaf != tree.end_leafs(); ++leaf)
                {
                    if (tree.isNodeOccupied(*leaf))
                    {
                        octree.occupiedCentres.emplace_back(leaf.getX(), leaf.getY(), leaf.getZ());
                    }
                }
                return octree;
            }

            scene::ShapeGeometry toShape(const v1::CollisionObject &object)
            {
                switch (object.shape_case())
                {
                    case v1::CollisionObject::kBox:
                        return scene::Box{
                            Eigen::Vector3d(object.box().size_x(), object.box().size_y(), object.box().size_z())};
                    case v1::CollisionObject::kSphere:
                        return scene::Sphere{object.sphere().radius()};
                    case v1::CollisionObject::kCylinder:
                        return scene::Cylinder{object.cylinder().radius(), object.cylinder().length()};
                    case v1::CollisionObject::kCapsule:
                        return scene::Capsule{object.capsule().radius(), object.capsule().length()};
                    case v1::CollisionObject::kCone:
                        return scene::Cone{object.cone().radius(), object.cone().length()};
                    case v1::CollisionObject::kPlane:
                    {
                        const auto &plane = object.plane();
                        return scene::Halfspace{Eigen::Vector3d(plane.nx(), plane.ny(), plane.nz()), plane.d()};
                    }
                    case v1::CollisionObject::kMesh:
                    {
                        const auto &mesh = object.mesh();
                        const double scale = mesh.scale() == 0.0 ? 1.0 : mesh.scale();
                        scene::Mesh result;
                        for (int i = 0; i + 2 < mesh.vertices_size(); i += 3)
                        {
                            result.vertices.emplace_back(scale * mesh.vertices(i), scale * mesh.vertices(i + 1),
                                                         scale * mesh.vertices(i + 2));
                        }
                        for (int i = 0; i + 2 < mesh.triangles_size(); i += 3)
                        {
                            result.triangles.push_back({static_cast<int>(mesh.triangles(i)),
                                                        static_cast<int>(mesh.triangles(i + 1)),
                                                        static_cast<int>(mesh.triangles(i + 2))});
                        }
                        return result;
                    }
                    case v1::CollisionObject::kOctree:
                        return toOctree(object.octree());
                    case v1::CollisionObject::SHAPE_NOT_SET:
                        break;
                }
                throw std::invalid_argument("object '" + object.id() + "': no shape");
            }

            /** The stored scene as the planner library's scene. Object names get their index, because the library
                requires unique, non-empty names and the API does not. */
            scene::FclGeometryPtr libraryGeometry(const v1::Scene &message)
            {
                std::vector<scene::SceneObject> objects;
                for (int i = 0; i < message.objects_size(); ++i)
                {
                    const auto &object = message.objects(i);
                    scene::SceneObject converted;
                    converted.name = std::to_string(i) + ":" + object.id();
                    converted.pose = toPose(object.pose());
                    converted.shapes.push_back(scene::Shape{toShape(object), scene::Pose{}});
                    objects.push_back(std::move(converted));
                }
                return scene::FclGeometry::build(scene::Scene::create(std::move(objects)));
            }

            class UrdfRobotWorld : public PlanningWorld
            {
            public:
                UrdfRobotWorld(const SceneGeometryPtr &scene, robot::KinematicChainPtr chain,
                               const std::string &urdfHash)
                    : robot_(std::make_shared<robot::ChainRobot>(chain, libraryGeometry(scene->scene()), true)),
                      key_("scene:" + scene->id() + "/urdf:" + urdfHash),
                      label_("scene:" + scene->id().substr(0, 12) + "/urdf:" + urdfHash.substr(0, 8)),
                      jointNames_(chain->variableNames())
                {
                }

                const std::string &key() const override { return key_; }
                const std::string &label() const override { return label_; }
                const std::vector<std::string> &jointNames() const override { return jointNames_; }
                bool hasDefaultQuery() const override { return false; }
                std::shared_ptr<const robot::ChainRobot> chainRobot() const override { return robot_; }

                ompl::geometric::SimpleSetupPtr makeSetup() const override
                {
                    // The motion validator's step count is also what our planners check edges at
                    // (informed::MotionResolution).
                    auto si = robot_->makeSpaceInformation(kMotionResolution);
                    return std::make_shared<ompl::geometric::SimpleSetup>(si);
                }

            private:
                std::shared_ptr<const robot::ChainRobot> robot_;
                std::string key_;
                std::string label_;
                std::vector<std::string> jointNames_;
            };
        }  // namespace

        robot::KinematicChainPtr parseRequestUrdf(const std::string &urdf)
        {
            refuseCollisionMeshes(urdf);
            robot::KinematicChainPtr chain;
            try
            {
                chain = robot::KinematicChain::fromUrdf(urdf);
            }
            catch (const std::invalid_argument &error)
            {
                std::string message = std::string("robot.urdf: ") + error.what();
                if (message.find("could not be parsed") != std::string::npos)
                {
                    // urdfdom logs its reason instead of returning it; say what it checks.
                    message +=
                        " (urdfdom rejected the model: every link and joint needs a unique name, every joint a "
                        "type and existing parent and child links, and the links one root)";
                }
                throw UrdfRejected(message);
            }
            if (chain->variableCount() == 0)
            {
                throw UrdfRejected("robot.urdf: no movable joint (revolute, continuous or prismatic); nothing to plan");
            }
            return chain;
        }

        PlanningWorldPtr makeUrdfRobotWorld(const SceneGeometryPtr &scene, robot::KinematicChainPtr chain,
                                            const std::string &urdfHash)
        {
            return std::make_shared<UrdfRobotWorld>(scene, std::move(chain), urdfHash);
        }
    }  // namespace server
}  // namespace gitstar
