#include "gitstar/server/SceneGeometry.h"

#include <array>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <octomap/OcTree.h>
#include <openssl/evp.h>

namespace gitstar
{
    namespace server
    {
        namespace
        {
            /** RAII for an OpenSSL digest context. */
            struct DigestContext
            {
                DigestContext() : context(EVP_MD_CTX_new()) {}
                ~DigestContext() { EVP_MD_CTX_free(context); }
                DigestContext(const DigestContext &) = delete;
                DigestContext &operator=(const DigestContext &) = delete;
                EVP_MD_CTX *context;
            };

            fcl::Transform3d toTransform(const v1::Pose &pose)
            {
                fcl::Transform3d transform = fcl::Transform3d::Identity();
                transform.translation() = fcl::Vector3d(pose.x(), pose.y(), pose.z());
                const bool identity = pose.qx() == 0.0 && pose.qy() == 0.0 && pose.qz() == 0.0 && pose.qw() == 0.0;
                if (!identity)
                {
                    transform.linear() =
                        fcl::Quaterniond(pose.qw(), pose.qx(), pose.qy(), pose.qz()).normalized().toRotationMatrix();
                }
                return transform;
            }

            std::shared_ptr<fcl::CollisionGeometryd> makeMesh(const v1::Mesh &mesh)
            {
                const double scale = mesh.scale() == 0.0 ? 1.0 : mesh.scale();
                std::vector<fcl::Vector3d> vertices;
                vertices.reserve(static_cast<std::size_t>(mesh.vertices_size() / 3));
                for (int i = 0; i + 2 < mesh.vertices_size(); i += 3)
                {
                    vertices.emplace_back(scale * mesh.vertices(i), scale * mesh.vertices(i + 1),
                                          scale * mesh.vertices(i + 2));
                }
                std::vector<fcl::Triangle> triangles;
                triangles.reserve(static_cast<std::size_t>(mesh.triangles_size() / 3));
                for (int i = 0; i + 2 < mesh.triangles_size(); i += 3)
                {
                    triangles.emplace_back(mesh.triangles(i), mesh.triangles(i + 1), mesh.triangles(i + 2));
                }
                auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
                model->addSubModel(vertices, triangles);
                model->endModel();
                return model;
            }

            std::shared_ptr<fcl::CollisionGeometryd> makeOctree(const v1::Octree &message)
            {
                auto tree = std::make_shared<octomap::OcTree>(message.resolution());
                if (!message.octomap_binary().empty())
                {
                    std::istringstream in(message.octomap_binary());
                    if (!tree->readBinaryData(in))
                    {
                        throw std::invalid_argument("octree.octomap_binary: not a readable OctoMap binary tree");
                    }
                }
                else
                {
                    for (int i = 0; i + 2 < message.occupied_centers_size(); i += 3)
                    {
                        tree->updateNode(octomap::point3d(static_cast<float>(message.occupied_centers(i)),
                                                          static_cast<float>(message.occupied_centers(i + 1)),
                                                          static_cast<float>(message.occupied_centers(i + 2))),
                                         true);
                    }
                }
                return std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
            }

            std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const v1::CollisionObject &object,
                                                                  std::size_t &extraBytes)
            {
                switch (object.shape_case())
                {
                    case v1::CollisionObject::kBox:
                        return std::make_shared<fcl::Boxd>(object.box().size_x(), object.box().size_y(),
                                                           object.box().size_z());
                    case v1::CollisionObject::kSphere:
                        return std::make_shared<fcl::Sphered>(object.sphere().radius());
                    case v1::CollisionObject::kCylinder:
                        return std::make_shared<fcl::Cylinderd>(object.cylinder().radius(), object.cylinder().length());
                    case v1::CollisionObject::kCapsule:
                        return std::make_shared<fcl::Capsuled>(object.capsule().radius(), object.capsule().length());
                    case v1::CollisionObject::kCone:
                        return std::make_shared<fcl::Coned>(object.cone().radius(), object.cone().length());
                    case v1::CollisionObject::kPlane:
                    {
                        const auto &plane = object.plane();
                        return std::make_shared<fcl::Halfspaced>(fcl::Vector3d(plane.nx(), plane.ny(), plane.nz()),
                                                                 plane.d());
                    }
                    case v1::CollisionObject::kMesh:
                        // The BVH keeps vertices, triangles and about two bounding volumes per triangle.
                        extraBytes +=
                            static_cast<std::size_t>(object.mesh().vertices_size()) * sizeof(double) * 2 +
                            static_cast<std::size_t>(object.mesh().triangles_size() / 3) * 2 * sizeof(fcl::OBBRSSd);
                        return makeMesh(object.mesh());
                    case v1::CollisionObject::kOctree:
                        extraBytes += object.octree().octomap_binary().size() * 4 +
                                      static_cast<std::size_t>(object.octree().occupied_centers_size()) * 32;
                        return makeOctree(object.octree());
                    case v1::CollisionObject::SHAPE_NOT_SET:
                        break;
                }
                throw std::invalid_argument("no shape set");
            }
        }  // namespace

        std::string sceneContentId(const v1::Scene &scene)
        {
            std::string bytes;
            {
                google::protobuf::io::StringOutputStream stream(&bytes);
                google::protobuf::io::CodedOutputStream coded(&stream);
                coded.SetSerializationDeterministic(true);
                scene.SerializeToCodedStream(&coded);
            }
            DigestContext digest;
            std::array<unsigned char, EVP_MAX_MD_SIZE> hash{};
            unsigned int length = 0;
            if (digest.context == nullptr || EVP_DigestInit_ex(digest.context, EVP_sha256(), nullptr) != 1 ||
                EVP_DigestUpdate(digest.context, bytes.data(), bytes.size()) != 1 ||
                EVP_DigestFinal_ex(digest.context, hash.data(), &length) != 1)
            {
                throw std::runtime_error("SHA-256 failed");
            }
            std::string hex;
            hex.reserve(2 * length);
            for (unsigned int i = 0; i < length; ++i)
            {
                char pair[3];
                std::snprintf(pair, sizeof pair, "%02x", hash[i]);
                hex += pair;
            }
            return hex;
        }

        SceneGeometry::SceneGeometry(v1::Scene scene) : scene_(std::move(scene))
        {
            id_ = sceneContentId(scene_);
            std::size_t extraBytes = 0;
            fcl::AABBd bounds;
            bool haveBounds = false;
            for (int i = 0; i < scene_.objects_size(); ++i)
            {
                const auto &object = scene_.objects(i);
                std::shared_ptr<fcl::CollisionGeometryd> geometry;
                try
                {
                    geometry = makeGeometry(object, extraBytes);
                }
                catch (const std::invalid_argument &error)
                {
                    throw std::invalid_argument("objects[" + std::to_string(i) + "]." + error.what());
                }
                geometry->computeLocalAABB();
                auto collisionObject = std::make_shared<fcl::CollisionObjectd>(geometry, toTransform(object.pose()));
                collisionObject->computeAABB();
                const bool unbounded = object.shape_case() == v1::CollisionObject::kPlane;
                if (!unbounded)
                {
                    bounds = haveBounds ? bounds + collisionObject->getAABB() : collisionObject->getAABB();
                    haveBounds = true;
                }
                unbounded_.push_back(unbounded);
                objects_.push_back(std::move(collisionObject));
            }
            if (scene_.has_workspace())
            {
                const auto &w = scene_.workspace();
                workspace_ = fcl::AABBd(fcl::Vector3d(w.min_x(), w.min_y(), w.min_z()),
                                        fcl::Vector3d(w.max_x(), w.max_y(), w.max_z()));
            }
            else if (haveBounds)
            {
                const fcl::Vector3d margin = 0.1 * (bounds.max_ - bounds.min_) + fcl::Vector3d::Constant(1e-3);
                workspace_ = fcl::AABBd(bounds.min_ - margin, bounds.max_ + margin);
            }
            else
            {
                workspace_ = fcl::AABBd(fcl::Vector3d::Zero(), fcl::Vector3d::Ones());
            }
            sizeBytes_ = scene_.ByteSizeLong() + objects_.size() * 512 + extraBytes + sizeof(*this);
        }

        bool SceneGeometry::collides(const fcl::CollisionObjectd &probe) const
        {
            const fcl::AABBd &probeBox = probe.getAABB();
            fcl::CollisionRequestd request;
            for (std::size_t i = 0; i < objects_.size(); ++i)
            {
                if (!unbounded_[i] && !objects_[i]->getAABB().overlap(probeBox))
                {
                    continue;
                }
                fcl::CollisionResultd result;
                if (fcl::collide(objects_[i].get(), &probe, request, result) > 0)
                {
                    return true;
                }
            }
            return false;
        }
    }  // namespace server
}  // namespace gitstar
