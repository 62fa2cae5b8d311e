#include "gitstar/planner/robot/KinematicChain.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "gitstar/planner/robot/PackagePath.h"
#include "gitstar/planner/scene/MeshFiles.h"

namespace gitstar
{
    namespace robot
    {
        namespace
        {
            Eigen::Isometry3d toIsometry(const urdf::Pose &pose)
            {
                Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
                transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
                transform.linear() =
                    Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                        .normalized()
                        .toRotationMatrix();
                return transform;
            }

            /** The file a URDF mesh name refers to: package:// URIs through the package search path, file://
                URIs and absolute names as they are, other names relative to the mesh directory. */
            std::string resolveMeshPath(std::string name, const ChainOptions &options, PackageResolver &packages)
            {
                if (isPackageUri(name))
                {
                    try
                    {
                        return packages.resolve(name);
                    }
                    catch (const std::invalid_argument &error)
                    {
                        throw std::invalid_argument(std::string("mesh ") + error.what());
                    }
                }
                const std::string fileScheme = "file://";
                if (name.compare(0, fileScheme.size(), fileScheme) == 0)
                {
                    name = name.substr(fileScheme.size());
                }
                const std::filesystem::path path(name);
                return path.is_absolute() ? name : (std::filesystem::path(options.meshDirectory) / path).string();
            }

            scene::ShapeGeometry linkGeometry(const urdf::Collision &collision, const std::string &linkName,
                                              const ChainOptions &options, PackageResolver &packages)
            {
                const urdf::Geometry *geometry = collision.geometry.get();
                if (geometry == nullptr)
                {
                    throw std::invalid_argument("link '" + linkName + "': collision without geometry");
                }
                switch (geometry->type)
                {
                    case urdf::Geometry::BOX:
                    {
                        const auto &box = static_cast<const urdf::Box &>(*geometry);
                        return scene::Box{Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z)};
                    }
                    case urdf::Geometry::SPHERE:
                        return scene::Sphere{static_cast<const urdf::Sphere &>(*geometry).radius};
                    case urdf::Geometry::CYLINDER:
                    {
                        const auto &cylinder = static_cast<const urdf::Cylinder &>(*geometry);
                        // URDF has no capsule; our convention marks capsules by the collision's name.
                        if (collision.name.compare(0, 7, "capsule") == 0)
                        {
                            return scene::Capsule{cylinder.radius, cylinder.length};
                        }
                        return scene::Cylinder{cylinder.radius, cylinder.length};
                    }
                    case urdf::Geometry::MESH:
                    {
                        const auto &mesh = static_cast<const urdf::Mesh &>(*geometry);
                        try
                        {
                            return scene::loadMeshFile(resolveMeshPath(mesh.filename, options, packages),
                                                       Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z));
                        }
                        catch (const std::invalid_argument &error)
                        {
                            throw std::invalid_argument("link '" + linkName + "': " + error.what());
                        }
                        catch (const std::runtime_error &error)
                        {
                            throw std::invalid_argument("link '" + linkName + "': mesh '" + mesh.filename +
                                                        "': " + error.what());
                        }
                    }
                    default:
                        throw std::invalid_argument("link '" + linkName + "': unsupported collision geometry");
                }
            }

            bool positiveSizes(const scene::ShapeGeometry &geometry)
            {
                if (const auto *b = std::get_if<scene::Box>(&geometry))
                {
                    return (b->size.array() > 0.0).all();
                }
                if (const auto *s = std::get_if<scene::Sphere>(&geometry))
                {
                    return s->radius > 0.0;
                }
                if (const auto *c = std::get_if<scene::Cylinder>(&geometry))
                {
                    return c->radius > 0.0 && c->length > 0.0;
                }
                if (const auto *c = std::get_if<scene::Capsule>(&geometry))
                {
                    return c->radius > 0.0 && c->length >= 0.0;
                }
                return true;
            }
        }  // namespace

        KinematicChainPtr KinematicChain::fromUrdf(const std::string &urdfXml, const ChainOptions &options)
        {
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdfXml);
            if (!model || !model->getRoot())
            {
                throw std::invalid_argument("URDF: could not be parsed");
            }
            if (!(options.padding >= 0.0) || !std::isfinite(options.padding))
            {
                throw std::invalid_argument("chain: padding must be a non-negative number");
            }
            std::shared_ptr<KinematicChain> chain(new KinematicChain());
            // One resolver for all links, so a workspace is walked once however many meshes name its packages.
            PackageResolver packages(options.packagePath);

            // Depth-first from the root keeps every parent before its children.
            std::function<void(const urdf::LinkConstSharedPtr &, int)> visit =
                [&](const urdf::LinkConstSharedPtr &link, int parent)
            {
                Link entry;
                entry.name = link->name;
                entry.parent = parent;
                if (const auto &joint = link->parent_joint)
                {
                    entry.jointName = joint->name;
                    entry.origin = toIsometry(joint->parent_to_joint_origin_transform);
                    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
                    switch (joint->type)
                    {
                        case urdf::Joint::FIXED:
                            entry.joint = JointType::Fixed;
                            break;
                        case urdf::Joint::REVOLUTE:
                        case urdf::Joint::CONTINUOUS:
                        case urdf::Joint::PRISMATIC:
                        {
                            if (!(axis.norm() > 1e-9))
                            {
                                throw std::invalid_argument("joint '" + joint->name + "': zero axis");
                            }
                            if (joint->mimic)
                            {
                                throw std::invalid_argument("joint '" + joint->name +
                                                            "': mimic joints are not supported");
                            }
                            entry.axis = axis.normalized();
                            entry.joint =
                                joint->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
                            double lower = -M_PI, upper = M_PI;
                            if (joint->type != urdf::Joint::CONTINUOUS)
                            {
                                if (!joint->limits)
                                {
                                    throw std::invalid_argument("joint '" + joint->name + "': missing <limit>");
                                }
                                lower = joint->limits->lower;
                                upper = joint->limits->upper;
                            }
                            if (!(lower < upper) || !std::isfinite(lower) || !std::isfinite(upper))
                            {
                                throw std::invalid_argument("joint '" + joint->name +
                                                            "': lower limit must be below the upper limit");
                            }
                            entry.variable = static_cast<int>(chain->lower_.size());
                            chain->lower_.push_back(lower);
                            chain->upper_.push_back(upper);
                            chain->variableNames_.push_back(joint->name);
                            break;
                        }
                        default:
                            throw std::invalid_argument("joint '" + joint->name +
                                                        "': floating and planar joints are not supported");
                    }
                }
                const int index = static_cast<int>(chain->links_.size());
                chain->links_.push_back(entry);
                for (const auto &collision : link->collision_array)
                {
                    LinkShape shape;
                    shape.link = static_cast<std::size_t>(index);
                    shape.origin = toIsometry(collision->origin);
                    scene::ShapeGeometry geometry = linkGeometry(*collision, link->name, options, packages);
                    if (!positiveSizes(geometry))
                    {
                        throw std::invalid_argument("link '" + link->name + "': collision sizes must be positive");
                    }
                    shape.geometry = scene::padded(geometry, options.padding);
                    shape.fcl = std::make_shared<const scene::FclShape>(shape.geometry);
                    chain->shapes_.push_back(std::move(shape));
                }
                for (const auto &child : link->child_links)
                {
                    visit(child, index);
                }
            };
            visit(model->getRoot(), -1);
            chain->links_[0].origin = options.base;

            // Rigid groups, adjacency and the allowed-collision matrix.
            const std::size_t n = chain->links_.size();
            chain->group_.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const Link &link = chain->links_[i];
                chain->group_[i] = (link.parent >= 0 && link.joint == JointType::Fixed)
                                       ? chain->group_[static_cast<std::size_t>(link.parent)]
                                       : i;
            }
            chain->allowed_.assign(n * n, false);
            auto allow = [&](std::size_t a, std::size_t b)
            {
                chain->allowed_[a * n + b] = true;
                chain->allowed_[b * n + a] = true;
            };
            for (std::size_t i = 0; i < n; ++i)
            {
                for (std::size_t j = 0; j < n; ++j)
                {
                    const std::size_t gi = chain->group_[i], gj = chain->group_[j];
                    const int parentOfGi = chain->links_[gi].parent;
                    const int parentOfGj = chain->links_[gj].parent;
                    const bool adjacent =
                        gi == gj || (parentOfGi >= 0 && chain->group_[static_cast<std::size_t>(parentOfGi)] == gj) ||
                        (parentOfGj >= 0 && chain->group_[static_cast<std::size_t>(parentOfGj)] == gi);
                    if (adjacent)
                    {
                        allow(i, j);
                    }
                }
            }
            for (const auto &pair : options.allowedCollisions)
            {
                const int a = chain->linkIndex(pair.first);
                const int b = chain->linkIndex(pair.second);
                if (a < 0 || b < 0)
                {
                    throw std::invalid_argument("allowed collision: unknown link '" +
                                                (a < 0 ? pair.first : pair.second) + "'");
                }
                allow(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
            }
            for (std::size_t a = 0; a < chain->shapes_.size(); ++a)
            {
                for (std::size_t b = a + 1; b < chain->shapes_.size(); ++b)
                {
                    if (!chain->isAllowed(chain->shapes_[a].link, chain->shapes_[b].link))
                    {
                        chain->selfCheckPairs_.emplace_back(static_cast<std::uint32_t>(a),
                                                            static_cast<std::uint32_t>(b));
                    }
                }
            }

            // Reach of each variable: a path-length bound from the joint to every shape it carries.
            chain->reach_.assign(chain->lower_.size(), 0.0);
            for (std::size_t c = 0; c < n; ++c)
            {
                const Link &joint = chain->links_[c];
                if (joint.variable < 0)
                {
                    continue;
                }
                double &reach = chain->reach_[static_cast<std::size_t>(joint.variable)];
                if (joint.joint == JointType::Prismatic)
                {
                    reach = 1.0;
                    continue;
                }
                for (const auto &shape : chain->shapes_)
                {
                    double path = 0.0;
                    int link = static_cast<int>(shape.link);
                    while (link >= 0 && static_cast<std::size_t>(link) != c)
                    {
                        path += chain->links_[static_cast<std::size_t>(link)].origin.translation().norm();
                        link = chain->links_[static_cast<std::size_t>(link)].parent;
                    }
                    if (link < 0)
                    {
                        continue;  // not carried by this joint
                    }
                    const double radius = scene::boundingRadius(shape.geometry);
                    reach = std::max(reach, path + shape.origin.translation().norm() + radius);
                }
            }
            return chain;
        }

        int KinematicChain::linkIndex(const std::string &name) const
        {
            for (std::size_t i = 0; i < links_.size(); ++i)
            {
                if (links_[i].name == name)
                {
                    return static_cast<int>(i);
                }
            }
            return -1;
        }

        bool KinematicChain::isAllowed(std::size_t a, std::size_t b) const
        {
            return allowed_[a * links_.size() + b];
        }

        void KinematicChain::forwardKinematics(const double *q, Eigen::Isometry3d *linkToWorld) const
        {
            linkToWorld[0] = links_[0].origin;
            for (std::size_t i = 1; i < links_.size(); ++i)
            {
                const Link &link = links_[i];
                Eigen::Isometry3d &out = linkToWorld[i];
                out = linkToWorld[link.parent] * link.origin;
                if (link.joint == JointType::Revolute)
                {
                    out.linear() = out.linear() * Eigen::AngleAxisd(q[link.variable], link.axis).toRotationMatrix();
                }
                else if (link.joint == JointType::Prismatic)
                {
                    out.translation() += out.linear() * (link.axis * q[link.variable]);
                }
            }
        }

        double KinematicChain::displacementBound(const double *a, const double *b) const
        {
            double bound = 0.0;
            for (std::size_t i = 0; i < reach_.size(); ++i)
            {
                bound += std::abs(b[i] - a[i]) * reach_[i];
            }
            return bound;
        }
    }  // namespace robot
}  // namespace gitstar
