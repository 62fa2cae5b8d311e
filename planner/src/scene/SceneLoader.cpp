#include "gitstar/planner/scene/SceneLoader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/PackagePath.h"
#include "gitstar/planner/scene/MeshFiles.h"

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            /** Where in the file a value lives, for messages: the object (if any) and the field path. */
            struct Where
            {
                std::string object;
                std::string field;

                Where operator/(const std::string &child) const
                {
                    return Where{object, field.empty() ? child : field + "." + child};
                }
                Where operator[](std::size_t index) const
                {
                    return Where{object, field + "[" + std::to_string(index) + "]"};
                }
                [[noreturn]] void fail(const std::string &message) const
                {
                    std::string prefix = object.empty() ? "" : "object '" + object + "': ";
                    throw SceneLoadError(prefix + "field '" + field + "': " + message);
                }
            };

            std::string describe(const YAML::Node &node)
            {
                switch (node.Type())
                {
                    case YAML::NodeType::Null:
                        return "nothing";
                    case YAML::NodeType::Scalar:
                        return "'" + node.Scalar().substr(0, 40) + "'";
                    case YAML::NodeType::Sequence:
                        return "a list";
                    case YAML::NodeType::Map:
                        return "a map";
                    default:
                        return "an undefined value";
                }
            }

            void requireMap(const YAML::Node &node, const Where &where, const std::set<std::string> &allowed)
            {
                if (!node.IsMap())
                {
                    where.fail("expected a map, got " + describe(node));
                }
                for (const auto &item : node)
                {
                    if (!item.first.IsScalar())
                    {
                        where.fail("keys must be plain names");
                    }
                    const std::string key = item.first.Scalar();
                    if (allowed.count(key) == 0)
                    {
                        (where / key).fail("unknown field");
                    }
                }
            }

            double number(const YAML::Node &node, const Where &where)
            {
                if (!node.IsScalar())
                {
                    where.fail("expected a number, got " + describe(node));
                }
                double value = 0.0;
                try
                {
                    value = node.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    where.fail("expected a number, got " + describe(node));
                }
                if (!std::isfinite(value))
                {
                    where.fail("must be a finite number, got " + describe(node));
                }
                return value;
            }

            double positive(const YAML::Node &node, const Where &where)
            {
                const double value = number(node, where);
                if (!(value > 0.0))
                {
                    where.fail("must be positive, got " + node.Scalar());
                }
                return value;
            }

            bool boolean(const YAML::Node &node, const Where &where)
            {
                bool value = false;
                if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
                {
                    where.fail("expected true or false, got " + describe(node));
                }
                return value;
            }

            std::string text(const YAML::Node &node, const Where &where)
            {
                if (!node.IsScalar() || node.Scalar().empty())
                {
                    where.fail("expected a non-empty string, got " + describe(node));
                }
                return node.Scalar();
            }

            std::vector<double> numbers(const YAML::Node &node, const Where &where, std::size_t expected = 0)
            {
                if (!node.IsSequence())
                {
                    where.fail("expected a list of numbers, got " + describe(node));
                }
                if (expected != 0 && node.size() != expected)
                {
                    where.fail("expected " + std::to_string(expected) + " numbers, got " + std::to_string(node.size()));
                }
                std::vector<double> values;
                for (std::size_t i = 0; i < node.size(); ++i)
                {
                    values.push_back(number(node[i], where[i]));
                }
                return values;
            }

            Eigen::Vector3d vector3(const YAML::Node &node, const Where &where)
            {
                const auto v = numbers(node, where, 3);
                return Eigen::Vector3d(v[0], v[1], v[2]);
            }

            Eigen::Vector3d positive3(const YAML::Node &node, const Where &where)
            {
                const Eigen::Vector3d v = vector3(node, where);
                for (int i = 0; i < 3; ++i)
                {
                    if (!(v[i] > 0.0))
                    {
                        where[i].fail("must be positive, got " + node[i].Scalar());
                    }
                }
                return v;
            }

            Eigen::Vector3d unitVector(const YAML::Node &node, const Where &where)
            {
                const Eigen::Vector3d v = vector3(node, where);
                if (std::abs(v.norm() - 1.0) > 1e-6)
                {
                    where.fail("must be a unit vector, its norm is " + std::to_string(v.norm()));
                }
                return v.normalized();
            }

            Pose pose(const YAML::Node &node, const Where &where)
            {
                Pose result;
                if (!node)
                {
                    return result;
                }
                requireMap(node, where, {"position", "orientation", "rpy"});
                if (node["position"])
                {
                    result.position = vector3(node["position"], where / "position");
                }
                if (node["orientation"] && node["rpy"])
                {
                    where.fail("give either 'orientation' or 'rpy', not both");
                }
                if (const YAML::Node q = node["orientation"])
                {
                    const Where qw = where / "orientation";
                    requireMap(q, qw, {"w", "x", "y", "z"});
                    for (const char *key : {"w", "x", "y", "z"})
                    {
                        if (!q[key])
                        {
                            (qw / key).fail("missing");
                        }
                    }
                    const Eigen::Quaterniond quaternion(number(q["w"], qw / "w"), number(q["x"], qw / "x"),
                                                        number(q["y"], qw / "y"), number(q["z"], qw / "z"));
                    if (std::abs(quaternion.norm() - 1.0) > 1e-6)
                    {
                        qw.fail("must be a unit quaternion, its norm is " + std::to_string(quaternion.norm()));
                    }
                    result.orientation = quaternion.normalized();
                }
                if (const YAML::Node rpy = node["rpy"])
                {
                    const Eigen::Vector3d a = vector3(rpy, where / "rpy");
                    // URDF convention: fixed-axis roll about x, then pitch about y, then yaw about z.
                    result.orientation = Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX());
                }
                return result;
            }

            std::string resolvePath(const std::string &path, const std::string &base)
            {
                const std::filesystem::path p(path);
                return p.is_absolute() ? path : (std::filesystem::path(base) / p).string();
            }

            /** Turns the file names of one scene file into paths: relative names against the file's directory,
                file:// URIs and absolute names as they are, package:// URIs through the package search path.
                That path is the file's own package_path lists in the order they were added (top level, then
                the robot's), then the tool's; see docs/scenes.md. */
            class FileNames
            {
            public:
                FileNames(std::string base, std::vector<std::string> toolPackagePath)
                    : base_(std::move(base)), toolPackagePath_(std::move(toolPackagePath))
                {
                }

                const std::string &base() const { return base_; }

                void addPackageDirectories(const std::vector<std::string> &directories)
                {
                    filePackagePath_.insert(filePackagePath_.end(), directories.begin(), directories.end());
                    packages_.reset();
                }

                /** kind names the file in messages: "mesh", "octree", "URDF". */
                std::string path(const std::string &name, const std::string &kind, const Where &where)
                {
                    if (robot::isPackageUri(name))
                    {
                        try
                        {
                            return resolver().resolve(name);
                        }
                        catch (const std::invalid_argument &error)
                        {
                            where.fail(kind + " " + error.what());
                        }
                    }
                    const std::string fileScheme = "file://";
                    const bool fileUri = name.compare(0, fileScheme.size(), fileScheme) == 0;
                    return resolvePath(fileUri ? name.substr(fileScheme.size()) : name, base_);
                }

            private:
                robot::PackageResolver &resolver()
                {
                    if (!packages_)
                    {
                        std::vector<std::string> searchPath = filePackagePath_;
                        searchPath.insert(searchPath.end(), toolPackagePath_.begin(), toolPackagePath_.end());
                        packages_.emplace(std::move(searchPath),
                                          "set package_path in the scene file, "
                                          "GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH");
                    }
                    return *packages_;
                }

                std::string base_;
                std::vector<std::string> filePackagePath_;
                std::vector<std::string> toolPackagePath_;
                /** Made at the first package:// name, so packages are walked only for files that use them. */
                std::optional<robot::PackageResolver> packages_;
            };

            /** A package_path list: directories that must exist, relative ones against the file's directory. */
            std::vector<std::string> directories(const YAML::Node &node, const Where &where, const std::string &base)
            {
                if (!node.IsSequence())
                {
                    where.fail("expected a list of directories, got " + describe(node));
                }
                std::vector<std::string> result;
                for (std::size_t i = 0; i < node.size(); ++i)
                {
                    const std::string directory = resolvePath(text(node[i], where[i]), base);
                    std::error_code error;
                    if (!std::filesystem::is_directory(directory, error))
                    {
                        where[i].fail("directory '" + directory + "' not found");
                    }
                    result.push_back(directory);
                }
                return result;
            }

            std::vector<Eigen::Vector3d> points(const YAML::Node &node, const Where &where)
            {
                if (!node.IsSequence() || node.size() == 0)
                {
                    where.fail("expected a non-empty list of [x, y, z] points, got " + describe(node));
                }
                std::vector<Eigen::Vector3d> result;
                for (std::size_t i = 0; i < node.size(); ++i)
                {
                    result.push_back(vector3(node[i], where[i]));
                }
                return result;
            }

            Mesh inlineMesh(const YAML::Node &node, const Where &where)
            {
                Mesh mesh;
                mesh.vertices = points(node["vertices"], where / "vertices");
                const YAML::Node triangles = node["triangles"];
                const Where tw = where / "triangles";
                if (!triangles || !triangles.IsSequence() || triangles.size() == 0)
                {
                    tw.fail("expected a non-empty list of [i, j, k] vertex indices");
                }
                for (std::size_t i = 0; i < triangles.size(); ++i)
                {
                    const auto v = numbers(triangles[i], tw[i], 3);
                    std::array<int, 3> t{};
                    for (int k = 0; k < 3; ++k)
                    {
                        if (v[k] != std::floor(v[k]) || v[k] < 0 || v[k] >= static_cast<double>(mesh.vertices.size()))
                        {
                            tw[i][k].fail("must be a vertex index from 0 to " +
                                          std::to_string(mesh.vertices.size() - 1));
                        }
                        t[k] = static_cast<int>(v[k]);
                    }
                    mesh.triangles.push_back(t);
                }
                return mesh;
            }

            Shape shape(const YAML::Node &node, const Where &where, FileNames &files)
            {
                if (!node.IsMap())
                {
                    where.fail("expected a map, got " + describe(node));
                }
                if (!node["type"])
                {
                    (where / "type").fail("missing");
                }
                const std::string type = text(node["type"], where / "type");
                Shape result;
                auto require = [&](const char *key)
                {
                    if (!node[key])
                    {
                        (where / key).fail("missing");
                    }
                    return node[key];
                };
                if (type == "box")
                {
                    requireMap(node, where, {"type", "pose", "size"});
                    result.geometry = Box{positive3(require("size"), where / "size")};
                }
                else if (type == "sphere")
                {
                    requireMap(node, where, {"type", "pose", "radius"});
                    result.geometry = Sphere{positive(require("radius"), where / "radius")};
                }
                else if (type == "cylinder" || type == "capsule" || type == "cone")
                {
                    requireMap(node, where, {"type", "pose", "radius", "length"});
                    const double r = positive(require("radius"), where / "radius");
                    const double l = positive(require("length"), where / "length");
                    if (type == "cylinder")
                    {
                        result.geometry = Cylinder{r, l};
                    }
                    else if (type == "capsule")
                    {
                        result.geometry = Capsule{r, l};
                    }
                    else
                    {
                        result.geometry = Cone{r, l};
                    }
                }
                else if (type == "plane" || type == "halfspace")
                {
                    requireMap(node, where, {"type", "pose", "normal", "offset"});
                    const Eigen::Vector3d n = unitVector(require("normal"), where / "normal");
                    const double d = node["offset"] ? number(node["offset"], where / "offset") : 0.0;
                    if (type == "plane")
                    {
                        result.geometry = Plane{n, d};
                    }
                    else
                    {
                        result.geometry = Halfspace{n, d};
                    }
                }
                else if (type == "mesh")
                {
                    requireMap(node, where, {"type", "pose", "file", "scale", "vertices", "triangles"});
                    if (node["file"])
                    {
                        if (node["vertices"] || node["triangles"])
                        {
                            where.fail("give either 'file' or 'vertices' and 'triangles', not both");
                        }
                        const Eigen::Vector3d scale =
                            node["scale"] ? positive3(node["scale"], where / "scale") : Eigen::Vector3d::Ones();
                        try
                        {
                            result.geometry = loadMeshFile(
                                files.path(text(node["file"], where / "file"), "mesh", where / "file"), scale);
                        }
                        catch (const std::runtime_error &error)
                        {
                            if (dynamic_cast<const SceneLoadError *>(&error) != nullptr)
                            {
                                throw;
                            }
                            (where / "file").fail(error.what());
                        }
                    }
                    else
                    {
                        if (node["scale"])
                        {
                            (where / "scale").fail("only applies to mesh files");
                        }
                        result.geometry = inlineMesh(node, where);
                    }
                }
                else if (type == "octree")
                {
                    requireMap(node, where, {"type", "pose", "file", "resolution", "points"});
                    if (node["file"])
                    {
                        if (node["points"] || node["resolution"])
                        {
                            where.fail("give either 'file' or 'points' and 'resolution', not both");
                        }
                        try
                        {
                            result.geometry = loadOctreeFile(
                                files.path(text(node["file"], where / "file"), "octree", where / "file"));
                        }
                        catch (const std::runtime_error &error)
                        {
                            if (dynamic_cast<const SceneLoadError *>(&error) != nullptr)
                            {
                                throw;
                            }
                            (where / "file").fail(error.what());
                        }
                    }
                    else
                    {
                        const double resolution = positive(require("resolution"), where / "resolution");
                        if (resolution < 1e-4)
                        {
                            (where / "resolution").fail("must be at least 1e-4 m");
                        }
                        const auto cloud = points(require("points"), where / "points");
                        for (std::size_t i = 0; i < cloud.size(); ++i)
                        {
                            // OctoMap's default 16-level tree covers +-(2^15 resolution).
                            if (cloud[i].cwiseAbs().maxCoeff() >= 32000.0 * resolution)
                            {
                                (where / "points")[i].fail("outside the octree's range");
                            }
                        }
                        result.geometry = octreeFromPoints(cloud, resolution);
                    }
                }
                else
                {
                    (where / "type")
                        .fail("unknown shape '" + type +
                              "' (expected box, sphere, cylinder, capsule, cone, plane, halfspace, mesh or octree)");
                }
                result.pose = pose(node["pose"], where / "pose");
                return result;
            }

            std::vector<Shape> shapes(const YAML::Node &node, const Where &where, FileNames &files)
            {
                if (!node || !node.IsSequence() || node.size() == 0)
                {
                    where.fail("expected a non-empty list of shapes, got " + describe(node));
                }
                std::vector<Shape> result;
                for (std::size_t i = 0; i < node.size(); ++i)
                {
                    result.push_back(shape(node[i], where[i], files));
                }
                return result;
            }

            SceneObject object(const YAML::Node &node, const Where &where, FileNames &files)
            {
                if (!node.IsMap())
                {
                    where.fail("expected a map, got " + describe(node));
                }
                SceneObject result;
                if (!node["name"])
                {
                    (where / "name").fail("missing");
                }
                result.name = text(node["name"], where / "name");
                const Where inside{result.name, ""};
                requireMap(node, inside, {"name", "pose", "shapes"});
                result.pose = pose(node["pose"], inside / "pose");
                result.shapes = shapes(node["shapes"], inside / "shapes", files);
                return result;
            }

            std::string readFile(const std::string &path, const Where &where)
            {
                // Only regular files of sane size: a path like /dev/zero must not hang the loader.
                std::error_code error;
                if (!std::filesystem::is_regular_file(path, error))
                {
                    where.fail("file '" + path + "' not found");
                }
                const auto size = std::filesystem::file_size(path, error);
                if (error || size > (64u << 20))
                {
                    where.fail("file '" + path + "' is unreadable or larger than 64 MB");
                }
                std::ifstream in(path, std::ios::binary);
                if (!in)
                {
                    where.fail("file '" + path + "' not found");
                }
                std::ostringstream content;
                content << in.rdbuf();
                return content.str();
            }

            RobotSpec robot(const YAML::Node &node, const Where &where, FileNames &files)
            {
                RobotSpec spec;
                if (!node.IsMap())
                {
                    where.fail("expected a map, got " + describe(node));
                }
                if (node["type"])
                {
                    spec.type = text(node["type"], where / "type");
                }
                if (spec.type == "chain")
                {
                    requireMap(
                        node, where,
                        {"type", "urdf", "base", "padding", "self_collision", "allowed_collisions", "package_path"});
                    // Before the URDF, which may itself be a package:// name.
                    if (const YAML::Node list = node["package_path"])
                    {
                        spec.packagePath = directories(list, where / "package_path", files.base());
                        files.addPackageDirectories(spec.packagePath);
                    }
                    const std::string urdf =
                        node["urdf"] ? text(node["urdf"], where / "urdf") : std::string(robot::builtinArmName);
                    spec.urdfSource = urdf;
                    spec.urdfXml = urdf == robot::builtinArmName
                                       ? robot::builtinArmUrdf()
                                       : readFile(files.path(urdf, "URDF", where / "urdf"), where / "urdf");
                    spec.base = pose(node["base"], where / "base");
                    if (node["padding"])
                    {
                        spec.padding = number(node["padding"], where / "padding");
                        if (spec.padding < 0.0)
                        {
                            (where / "padding").fail("must not be negative");
                        }
                    }
                    if (node["self_collision"])
                    {
                        spec.selfCollision = boolean(node["self_collision"], where / "self_collision");
                    }
                    if (const YAML::Node pairs = node["allowed_collisions"])
                    {
                        const Where pw = where / "allowed_collisions";
                        if (!pairs.IsSequence())
                        {
                            pw.fail("expected a list of [link, link] pairs");
                        }
                        for (std::size_t i = 0; i < pairs.size(); ++i)
                        {
                            if (!pairs[i].IsSequence() || pairs[i].size() != 2)
                            {
                                pw[i].fail("expected a [link, link] pair");
                            }
                            spec.allowedCollisions.emplace_back(text(pairs[i][0], pw[i][0]),
                                                                text(pairs[i][1], pw[i][1]));
                        }
                    }
                }
                else if (spec.type == "rigid_body")
                {
                    requireMap(node, where, {"type", "space", "shapes", "lower", "upper", "height"});
                    if (node["space"])
                    {
                        spec.space = text(node["space"], where / "space");
                    }
                    if (spec.space != "se2" && spec.space != "se3")
                    {
                        (where / "space").fail("expected se2 or se3, got '" + spec.space + "'");
                    }
                    spec.shapes = shapes(node["shapes"], where / "shapes", files);
                    if (!node["lower"] || !node["upper"])
                    {
                        (where / (node["lower"] ? "upper" : "lower")).fail("missing");
                    }
                    spec.lower = vector3(node["lower"], where / "lower");
                    spec.upper = vector3(node["upper"], where / "upper");
                    const int used = spec.space == "se2" ? 2 : 3;
                    for (int i = 0; i < used; ++i)
                    {
                        if (!(spec.lower[i] < spec.upper[i]))
                        {
                            (where / "upper")[i].fail("must be greater than lower");
                        }
                    }
                    if (node["height"])
                    {
                        spec.height = number(node["height"], where / "height");
                    }
                }
                else if (spec.type == "point")
                {
                    requireMap(node, where, {"type", "lower", "upper", "boxes"});
                    if (!node["lower"] || !node["upper"])
                    {
                        (where / (node["lower"] ? "upper" : "lower")).fail("missing");
                    }
                    spec.pointLower = numbers(node["lower"], where / "lower");
                    spec.pointUpper = numbers(node["upper"], where / "upper", spec.pointLower.size());
                    if (spec.pointLower.empty() || spec.pointLower.size() > 64)
                    {
                        (where / "lower").fail("expected 1 to 64 numbers");
                    }
                    for (std::size_t i = 0; i < spec.pointLower.size(); ++i)
                    {
                        if (!(spec.pointLower[i] < spec.pointUpper[i]))
                        {
                            (where / "upper")[i].fail("must be greater than lower");
                        }
                    }
                    if (const YAML::Node boxes = node["boxes"])
                    {
                        const Where bw = where / "boxes";
                        if (!boxes.IsSequence())
                        {
                            bw.fail("expected a list of {lower, upper} boxes");
                        }
                        for (std::size_t i = 0; i < boxes.size(); ++i)
                        {
                            requireMap(boxes[i], bw[i], {"lower", "upper"});
                            if (!boxes[i]["lower"] || !boxes[i]["upper"])
                            {
                                (bw[i] / (boxes[i]["lower"] ? "upper" : "lower")).fail("missing");
                            }
                            auto lo = numbers(boxes[i]["lower"], bw[i] / "lower", spec.pointLower.size());
                            auto hi = numbers(boxes[i]["upper"], bw[i] / "upper", spec.pointLower.size());
                            for (std::size_t k = 0; k < lo.size(); ++k)
                            {
                                if (!(lo[k] < hi[k]))
                                {
                                    (bw[i] / "upper")[k].fail("must be greater than lower");
                                }
                            }
                            spec.boxes.emplace_back(std::move(lo), std::move(hi));
                        }
                    }
                }
                else
                {
                    (where / "type")
                        .fail("unknown robot type '" + spec.type + "' (expected chain, rigid_body or point)");
                }
                return spec;
            }

            /** yaml-cpp parses recursively; refuse deep flow nesting before it can exhaust the stack. */
            void checkNesting(const std::string &text)
            {
                int depth = 0;
                int deepest = 0;
                for (char c : text)
                {
                    if (c == '[' || c == '{')
                    {
                        deepest = std::max(deepest, ++depth);
                    }
                    else if ((c == ']' || c == '}') && depth > 0)
                    {
                        --depth;
                    }
                }
                if (deepest > 32)
                {
                    throw SceneLoadError("scene file: brackets nested deeper than 32 levels");
                }
            }

            LinearMotionSpec linearMotion(const YAML::Node &node, const Where &where)
            {
                requireMap(node, where, {"link", "direction", "frame", "distance"});
                for (const char *key : {"link", "direction", "distance"})
                {
                    if (!node[key])
                    {
                        (where / key).fail("missing");
                    }
                }
                LinearMotionSpec motion;
                motion.link = text(node["link"], where / "link");
                const Eigen::Vector3d direction = vector3(node["direction"], where / "direction");
                if (!(direction.norm() > 1e-9))
                {
                    (where / "direction").fail("must not be the zero vector");
                }
                motion.direction = direction.normalized();
                if (node["frame"])
                {
                    const std::string frame = text(node["frame"], where / "frame");
                    if (frame != "world" && frame != "link")
                    {
                        (where / "frame").fail("unknown frame '" + frame + "' (expected world or link)");
                    }
                    motion.inLinkFrame = frame == "link";
                }
                motion.distance = positive(node["distance"], where / "distance");
                if (motion.distance > 1.0)
                {
                    (where / "distance").fail("must be at most 1 m, got " + node["distance"].Scalar());
                }
                return motion;
            }

            SceneFile parseDocument(const YAML::Node &root, FileNames &files)
            {
                const Where top;
                requireMap(root, Where{"", "(top level)"},
                           {"name", "budget", "resolution", "package_path", "robot", "start", "goal", "goal_approach",
                            "start_retreat", "objects"});
                SceneFile file;
                // First: the robot's and the objects' file names may be package:// names.
                if (const YAML::Node list = root["package_path"])
                {
                    files.addPackageDirectories(directories(list, top / "package_path", files.base()));
                }
                if (root["name"])
                {
                    file.name = text(root["name"], top / "name");
                }
                if (root["budget"])
                {
                    file.budget = positive(root["budget"], top / "budget");
                }
                if (root["resolution"])
                {
                    file.resolution = positive(root["resolution"], top / "resolution");
                }
                file.robot = root["robot"] ? robot(root["robot"], top / "robot", files) : RobotSpec{};
                if (file.robot.urdfXml.empty() && file.robot.type == "chain")
                {
                    file.robot.urdfSource = robot::builtinArmName;
                    file.robot.urdfXml = robot::builtinArmUrdf();
                }
                for (const char *key : {"start", "goal"})
                {
                    if (!root[key])
                    {
                        (top / key).fail("missing");
                    }
                }
                file.start = numbers(root["start"], top / "start");
                file.goal = numbers(root["goal"], top / "goal");
                if (file.start.empty() || file.start.size() != file.goal.size())
                {
                    (top / "goal")
                        .fail("must have as many values as start (" + std::to_string(file.start.size()) + ")");
                }
                for (const char *key : {"goal_approach", "start_retreat"})
                {
                    if (!root[key])
                    {
                        continue;
                    }
                    if (file.robot.type != "chain")
                    {
                        (top / key).fail("only a chain robot has links to move along a line");
                    }
                    (key == std::string("goal_approach") ? file.goalApproach : file.startRetreat) =
                        linearMotion(root[key], top / key);
                }
                std::vector<SceneObject> objects;
                if (const YAML::Node list = root["objects"])
                {
                    if (!list.IsSequence())
                    {
                        (top / "objects").fail("expected a list of objects, got " + describe(list));
                    }
                    for (std::size_t i = 0; i < list.size(); ++i)
                    {
                        objects.push_back(object(list[i], (top / "objects")[i], files));
                    }
                }
                try
                {
                    file.scene = Scene::create(std::move(objects));
                }
                catch (const std::invalid_argument &error)
                {
                    (top / "objects").fail(error.what());
                }
                return file;
            }
        }  // namespace

        SceneFile parseSceneYaml(const std::string &text, const std::string &baseDirectory,
                                 const std::vector<std::string> &packagePath)
        {
            checkNesting(text);
            try
            {
                const YAML::Node root = YAML::Load(text);
                FileNames files(baseDirectory, packagePath);
                return parseDocument(root, files);
            }
            catch (const SceneLoadError &)
            {
                throw;
            }
            catch (const YAML::Exception &error)
            {
                throw SceneLoadError(std::string("scene file: not valid YAML: ") + error.what());
            }
            catch (const std::exception &error)
            {
                throw SceneLoadError(std::string("scene file: ") + error.what());
            }
        }

        SceneFile loadSceneFile(const std::string &path, const std::vector<std::string> &packagePath)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
            {
                throw SceneLoadError("scene file '" + path + "' not found");
            }
            std::ostringstream content;
            content << in.rdbuf();
            const std::string base = std::filesystem::path(path).parent_path().string();
            return parseSceneYaml(content.str(), base.empty() ? "." : base, packagePath);
        }
    }  // namespace scene
}  // namespace gitstar
