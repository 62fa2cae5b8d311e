#include "gitstar/server/Validation.h"

#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>

namespace gitstar
{
    namespace server
    {
        namespace
        {
            bool finite(double value)
            {
                return std::isfinite(value);
            }

            std::string indexed(const std::string &field, std::size_t index)
            {
                return field + "[" + std::to_string(index) + "]";
            }

            /** Text from a client, made safe to quote in an error message (bounded, printable ASCII). */
            std::string quote(const std::string &text)
            {
                std::string out;
                for (std::size_t i = 0; i < text.size() && i < 64; ++i)
                {
                    const unsigned char c = static_cast<unsigned char>(text[i]);
                    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
                }
                if (text.size() > 64)
                {
                    out += "...";
                }
                return "'" + out + "'";
            }

            grpc::Status checkFinite(const google::protobuf::RepeatedField<double> &values, const std::string &field)
            {
                for (int i = 0; i < values.size(); ++i)
                {
                    if (!finite(values.Get(i)))
                    {
                        return invalidField(indexed(field, static_cast<std::size_t>(i)), "not a finite number");
                    }
                }
                return grpc::Status::OK;
            }

            grpc::Status checkPositive(double value, const std::string &field)
            {
                if (!finite(value) || value <= 0.0)
                {
                    return invalidField(field, "must be a finite number > 0");
                }
                return grpc::Status::OK;
            }

            grpc::Status checkPose(const v1::Pose &pose, const std::string &field)
            {
                const double values[] = {pose.x(), pose.y(), pose.z(), pose.qx(), pose.qy(), pose.qz(), pose.qw()};
                const char *names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
                for (int i = 0; i < 7; ++i)
                {
                    if (!finite(values[i]))
                    {
                        return invalidField(field + "." + names[i], "not a finite number");
                    }
                }
                const double norm2 =
                    pose.qx() * pose.qx() + pose.qy() * pose.qy() + pose.qz() * pose.qz() + pose.qw() * pose.qw();
                if (norm2 != 0.0 && std::abs(norm2 - 1.0) > 1e-3)
                {
                    return invalidField(field, "quaternion must be unit length (or all zero for identity)");
                }
                return grpc::Status::OK;
            }

            grpc::Status checkObject(const v1::CollisionObject &object, const std::string &field)
            {
                if (auto status = checkPose(object.pose(), field + ".pose"); !status.ok())
                {
                    return status;
                }
                switch (object.shape_case())
                {
                    case v1::CollisionObject::kBox:
                    {
                        const auto &box = object.box();
                        for (auto [value, name] : {std::pair<double, const char *>{box.size_x(), "size_x"},
                                                   {box.size_y(), "size_y"},
                                                   {box.size_z(), "size_z"}})
                        {
                            if (auto status = checkPositive(value, field + ".box." + name); !status.ok())
                            {
                                return status;
                            }
                        }
                        return grpc::Status::OK;
                    }
                    case v1::CollisionObject::kSphere:
                        return checkPositive(object.sphere().radius(), field + ".sphere.radius");
                    case v1::CollisionObject::kCylinder:
                        if (auto status = checkPositive(object.cylinder().radius(), field + ".cylinder.radius");
                            !status.ok())
                        {
                            return status;
                        }
                        return checkPositive(object.cylinder().length(), field + ".cylinder.length");
                    case v1::CollisionObject::kCapsule:
                        if (auto status = checkPositive(object.capsule().radius(), field + ".capsule.radius");
                            !status.ok())
                        {
                            return status;
                        }
                        if (!finite(object.capsule().length()) || object.capsule().length() < 0.0)
                        {
                            return invalidField(field + ".capsule.length", "must be a finite number >= 0");
                        }
                        return grpc::Status::OK;
                    case v1::CollisionObject::kCone:
                        if (auto status = checkPositive(object.cone().radius(), field + ".cone.radius"); !status.ok())
                        {
                            return status;
                        }
                        return checkPositive(object.cone().length(), field + ".cone.length");
                    case v1::CollisionObject::kPlane:
                    {
                        const auto &plane = object.plane();
                        if (!finite(plane.nx()) || !finite(plane.ny()) || !finite(plane.nz()) || !finite(plane.d()))
                        {
                            return invalidField(field + ".plane", "not a finite number");
                        }
                        if (plane.nx() == 0.0 && plane.ny() == 0.0 && plane.nz() == 0.0)
                        {
                            return invalidField(field + ".plane", "normal must not be zero");
                        }
                        return grpc::Status::OK;
                    }
                    case v1::CollisionObject::kMesh:
                    {
                        const auto &mesh = object.mesh();
                        const std::string meshField = field + ".mesh";
                        if (!finite(mesh.scale()) || mesh.scale() < 0.0)
                        {
                            return invalidField(meshField + ".scale", "must be a finite number >= 0");
                        }
                        if (!mesh.file().empty())
                        {
                            if (mesh.vertices_size() != 0 || mesh.triangles_size() != 0)
                            {
                                return invalidField(meshField, "give either file or vertices and triangles, not both");
                            }
                            return invalidField(meshField + ".file",
                                                "mesh files are not read by this server; send vertices and triangles");
                        }
                        if (mesh.vertices_size() == 0 || mesh.vertices_size() % 3 != 0)
                        {
                            return invalidField(meshField + ".vertices", "must be a non-empty list of x,y,z triples");
                        }
                        if (mesh.triangles_size() == 0 || mesh.triangles_size() % 3 != 0)
                        {
                            return invalidField(meshField + ".triangles",
                                                "must be a non-empty list of vertex-index triples");
                        }
                        if (auto status = checkFinite(mesh.vertices(), meshField + ".vertices"); !status.ok())
                        {
                            return status;
                        }
                        const auto vertexCount = static_cast<std::uint32_t>(mesh.vertices_size() / 3);
                        for (int i = 0; i < mesh.triangles_size(); ++i)
                        {
                            if (mesh.triangles(i) >= vertexCount)
                            {
                                return invalidField(indexed(meshField + ".triangles", static_cast<std::size_t>(i)),
                                                    "vertex index out of range");
                            }
                        }
                        return grpc::Status::OK;
                    }
                    case v1::CollisionObject::kOctree:
                    {
                        const auto &octree = object.octree();
                        if (auto status = checkPositive(octree.resolution(), field + ".octree.resolution");
                            !status.ok())
                        {
                            return status;
                        }
                        if (!octree.octomap_binary().empty() && octree.occupied_centers_size() != 0)
                        {
                            return invalidField(field + ".octree",
                                                "give either octomap_binary or occupied_centers, not both");
                        }
                        if (octree.occupied_centers_size() % 3 != 0)
                        {
                            return invalidField(field + ".octree.occupied_centers", "must be a list of x,y,z triples");
                        }
                        if (octree.octomap_binary().empty() && octree.occupied_centers_size() == 0)
                        {
                            return invalidField(field + ".octree", "is empty");
                        }
                        return checkFinite(octree.occupied_centers(), field + ".octree.occupied_centers");
                    }
                    case v1::CollisionObject::SHAPE_NOT_SET:
                        break;
                }
                return invalidField(field, "no shape set");
            }

            grpc::Status checkJointState(const v1::JointState &state, const std::string &field,
                                         const RequestLimits &limits, long expectedDimension)
            {
                if (state.positions_size() == 0)
                {
                    return invalidField(field + ".positions", "is empty");
                }
                if (static_cast<unsigned int>(state.positions_size()) > limits.maxDimension)
                {
                    return invalidField(field + ".positions",
                                        "has more than " + std::to_string(limits.maxDimension) + " entries");
                }
                if (auto status = checkFinite(state.positions(), field + ".positions"); !status.ok())
                {
                    return status;
                }
                if (state.names_size() != 0)
                {
                    if (state.names_size() != state.positions_size())
                    {
                        return invalidField(field + ".names",
                                            "must pair up with positions (" + std::to_string(state.names_size()) +
                                                " names, " + std::to_string(state.positions_size()) + " positions)");
                    }
                    std::set<std::string> seen;
                    for (int i = 0; i < state.names_size(); ++i)
                    {
                        if (!seen.insert(state.names(i)).second)
                        {
                            return invalidField(indexed(field + ".names", static_cast<std::size_t>(i)),
                                                "joint " + quote(state.names(i)) + " named twice");
                        }
                    }
                }
                if (expectedDimension >= 0 && state.positions_size() != expectedDimension)
                {
                    return invalidField(field + ".positions", "has " + std::to_string(state.positions_size()) +
                                                                  " entries, the robot has " +
                                                                  std::to_string(expectedDimension) + " joints");
                }
                return grpc::Status::OK;
            }

            grpc::Status checkRobot(const v1::RobotSpec &robot, const RequestLimits &limits, long &dimension)
            {
                dimension = -1;
                switch (robot.kind_case())
                {
                    case v1::RobotSpec::kBuiltin:
                        if (robot.builtin().empty())
                        {
                            return invalidField("robot.builtin", "is empty");
                        }
                        return grpc::Status::OK;
                    case v1::RobotSpec::kUrdf:
                        if (robot.urdf().empty())
                        {
                            return invalidField("robot.urdf", "is empty");
                        }
                        if (robot.urdf().size() > limits.maxUrdfBytes)
                        {
                            return invalidField("robot.urdf",
                                                "is larger than " + std::to_string(limits.maxUrdfBytes) + " bytes");
                        }
                        return grpc::Status::OK;
                    case v1::RobotSpec::kPoint:
                    {
                        const auto &point = robot.point();
                        if (point.dimension() == 0 || point.dimension() > limits.maxDimension)
                        {
                            return invalidField("robot.point.dimension",
                                                "must be in [1, " + std::to_string(limits.maxDimension) + "]");
                        }
                        if (!finite(point.radius()) || point.radius() < 0.0)
                        {
                            return invalidField("robot.point.radius", "must be a finite number >= 0");
                        }
                        if (point.lower_size() != point.upper_size() ||
                            (point.lower_size() != 0 && point.lower_size() != static_cast<int>(point.dimension())))
                        {
                            return invalidField("robot.point.lower",
                                                "lower and upper must both be empty or have one entry per dimension");
                        }
                        if (auto status = checkFinite(point.lower(), "robot.point.lower"); !status.ok())
                        {
                            return status;
                        }
                        if (auto status = checkFinite(point.upper(), "robot.point.upper"); !status.ok())
                        {
                            return status;
                        }
                        for (int i = 0; i < point.lower_size(); ++i)
                        {
                            if (!(point.lower(i) < point.upper(i)))
                            {
                                return invalidField(indexed("robot.point.upper", static_cast<std::size_t>(i)),
                                                    "must be greater than lower");
                            }
                        }
                        dimension = static_cast<long>(point.dimension());
                        return grpc::Status::OK;
                    }
                    case v1::RobotSpec::KIND_NOT_SET:
                        break;
                }
                return invalidField("robot", "is required with scene_id or scene (builtin, urdf or point)");
            }

            bool isHex(const std::string &text)
            {
                for (char c : text)
                {
                    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
                    {
                        return false;
                    }
                }
                return true;
            }
        }  // namespace

        grpc::Status invalidField(const std::string &field, const std::string &what)
        {
            return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, field + ": " + what);
        }

        void splitPlannerId(const std::string &plannerId, std::string &name, std::string &heuristic)
        {
            const auto colon = plannerId.find(':');
            if (colon == std::string::npos)
            {
                name = plannerId;
                heuristic.clear();
                return;
            }
            name = plannerId.substr(0, colon);
            heuristic = plannerId.substr(colon + 1);
        }

        grpc::Status validateScene(const v1::Scene &scene, const std::string &prefix, const RequestLimits &limits)
        {
            if (static_cast<std::size_t>(scene.objects_size()) > limits.maxSceneObjects)
            {
                return invalidField(prefix + ".objects",
                                    "has more than " + std::to_string(limits.maxSceneObjects) + " objects");
            }
            if (scene.has_workspace())
            {
                const auto &w = scene.workspace();
                const double lows[] = {w.min_x(), w.min_y(), w.min_z()};
                const double highs[] = {w.max_x(), w.max_y(), w.max_z()};
                const char *axes[] = {"x", "y", "z"};
                for (int i = 0; i < 3; ++i)
                {
                    if (!finite(lows[i]) || !finite(highs[i]))
                    {
                        return invalidField(prefix + ".workspace", "not a finite number");
                    }
                    if (!(lows[i] < highs[i]))
                    {
                        return invalidField(prefix + ".workspace.max_" + std::string(axes[i]),
                                            "must be greater than min_" + std::string(axes[i]));
                    }
                }
            }
            std::set<std::string> ids;
            for (int i = 0; i < scene.objects_size(); ++i)
            {
                const std::string field = indexed(prefix + ".objects", static_cast<std::size_t>(i));
                const auto &object = scene.objects(i);
                if (!object.id().empty() && !ids.insert(object.id()).second)
                {
                    return invalidField(field + ".id", "object id " + quote(object.id()) + " used twice");
                }
                if (auto status = checkObject(object, field); !status.ok())
                {
                    return status;
                }
            }
            return grpc::Status::OK;
        }

        namespace
        {
            /** A goal approach or start retreat, as far as the request alone tells: whether the robot can have
                links at all, the link name's size, the direction and the distance. The link itself is looked up
                once the robot is known (PlanningService::resolve). */
            grpc::Status checkLinearMotion(const v1::LinearMotion &motion, const std::string &field,
                                           const v1::PlanRequest &request)
            {
                if (request.robot().has_point())
                {
                    return invalidField(field,
                                        "the point robot has no links; approach and retreat need a chain "
                                        "robot (robot.builtin or robot.urdf)");
                }
                if (motion.link().empty())
                {
                    return invalidField(field + ".link", "is empty; name a link of the robot");
                }
                if (motion.link().size() > 256)
                {
                    return invalidField(field + ".link", "is longer than 256 bytes");
                }
                bool allFinite = motion.direction_size() == 3;
                double squaredNorm = 0.0;
                for (int i = 0; allFinite && i < 3; ++i)
                {
                    allFinite = finite(motion.direction(i));
                    squaredNorm += motion.direction(i) * motion.direction(i);
                }
                if (!allFinite || !(squaredNorm > 0.0) || !finite(squaredNorm))
                {
                    return invalidField(field + ".direction", "must have 3 finite values, not all zero");
                }
                if (!finite(motion.distance()) || motion.distance() <= 0.0 || motion.distance() > 1.0)
                {
                    return invalidField(field + ".distance", "must be in (0, 1] metres");
                }
                return grpc::Status::OK;
            }
        }  // namespace

        grpc::Status validatePlanRequest(const v1::PlanRequest &request, const RequestLimits &limits)
        {
            if (request.request_id().size() > limits.maxRequestIdBytes)
            {
                return invalidField("request_id",
                                    "is longer than " + std::to_string(limits.maxRequestIdBytes) + " bytes");
            }

            long dimension = -1;
            const bool isProblem = request.scene_source_case() == v1::PlanRequest::kProblem;
            switch (request.scene_source_case())
            {
                case v1::PlanRequest::kSceneId:
                    if (request.scene_id().size() != 64 || !isHex(request.scene_id()))
                    {
                        return invalidField("scene_id", "must be 64 lower-case hex digits (a SHA-256)");
                    }
                    break;
                case v1::PlanRequest::kScene:
                    if (auto status = validateScene(request.scene(), "scene", limits); !status.ok())
                    {
                        return status;
                    }
                    break;
                case v1::PlanRequest::kProblem:
                    if (request.problem().name().empty())
                    {
                        return invalidField("problem.name", "is empty");
                    }
                    if (request.problem().dimension() > limits.maxDimension)
                    {
                        return invalidField("problem.dimension",
                                            "must be at most " + std::to_string(limits.maxDimension));
                    }
                    break;
                case v1::PlanRequest::SCENE_SOURCE_NOT_SET:
                    return invalidField("scene_source", "one of scene_id, scene or problem is required");
            }

            if (isProblem)
            {
                if (request.has_robot() && request.robot().kind_case() != v1::RobotSpec::KIND_NOT_SET)
                {
                    return invalidField("robot", "must be empty with problem (the problem brings its robot)");
                }
            }
            else if (auto status = checkRobot(request.robot(), limits, dimension); !status.ok())
            {
                return status;
            }

            const bool hasStart = request.has_start_state() &&
                                  (request.start_state().positions_size() != 0 || request.start_state().names_size());
            if (hasStart || !isProblem)
            {
                if (auto status = checkJointState(request.start_state(), "start_state", limits, dimension);
                    !status.ok())
                {
                    return status;
                }
            }

            if (request.goals_size() == 0 && !isProblem)
            {
                return invalidField("goals", "is empty; give at least one goal");
            }
            if (static_cast<std::size_t>(request.goals_size()) > limits.maxGoals)
            {
                return invalidField("goals", "has more than " + std::to_string(limits.maxGoals) + " goals");
            }
            for (int i = 0; i < request.goals_size(); ++i)
            {
                const std::string field = indexed("goals", static_cast<std::size_t>(i));
                const auto &goal = request.goals(i);
                switch (goal.kind_case())
                {
                    case v1::Goal::kJointConfiguration:
                        if (auto status = checkJointState(goal.joint_configuration(), field + ".joint_configuration",
                                                          limits, dimension);
                            !status.ok())
                        {
                            return status;
                        }
                        break;
                    case v1::Goal::kJointRegion:
                        if (auto status = checkJointState(goal.joint_region().center(), field + ".joint_region.center",
                                                          limits, dimension);
                            !status.ok())
                        {
                            return status;
                        }
                        if (!finite(goal.joint_region().tolerance()) || goal.joint_region().tolerance() < 0.0)
                        {
                            return invalidField(field + ".joint_region.tolerance", "must be a finite number >= 0");
                        }
                        break;
                    case v1::Goal::KIND_NOT_SET:
                        return invalidField(field, "no goal kind set (joint_configuration or joint_region)");
                }
                if (goal.has_approach())
                {
                    if (auto status = checkLinearMotion(goal.approach(), field + ".approach", request); !status.ok())
                    {
                        return status;
                    }
                }
            }

            if (request.has_start_retreat())
            {
                if (auto status = checkLinearMotion(request.start_retreat(), "start_retreat", request); !status.ok())
                {
                    return status;
                }
            }

            if (request.planner_id().size() > 128)
            {
                return invalidField("planner_id", "is longer than 128 bytes");
            }
            if (request.heuristic().size() > 4096)
            {
                return invalidField("heuristic", "is longer than 4096 bytes");
            }
            std::string plannerName, plannerHeuristic;
            splitPlannerId(request.planner_id(), plannerName, plannerHeuristic);
            if (!plannerHeuristic.empty() && !request.heuristic().empty() && plannerHeuristic != request.heuristic())
            {
                return invalidField("heuristic", "conflicts with the heuristic in planner_id");
            }

            const double budget = request.allowed_planning_time();
            if (!finite(budget) || budget <= 0.0)
            {
                return invalidField("allowed_planning_time", "must be a finite number of seconds > 0");
            }
            if (budget > limits.maxBudget)
            {
                std::ostringstream what;
                what << "exceeds the server maximum of " << limits.maxBudget << " s";
                return invalidField("allowed_planning_time", what.str());
            }
            if (!finite(request.cost_threshold()) || request.cost_threshold() < 0.0)
            {
                return invalidField("cost_threshold", "must be a finite number >= 0");
            }
            if (!finite(request.min_update_interval()) || request.min_update_interval() < 0.0)
            {
                return invalidField("min_update_interval", "must be a finite number of seconds >= 0");
            }
            for (auto [value, name] :
                 {std::pair<double, const char *>{request.trajectory().velocity_scaling(), "velocity_scaling"},
                  {request.trajectory().acceleration_scaling(), "acceleration_scaling"}})
            {
                // 0 is proto3's unset value and means full speed; anything else must be a fraction of the limit.
                if (!finite(value) || value < 0.0 || value > 1.0)
                {
                    return invalidField(std::string("trajectory.") + name, "must be in (0, 1], or 0 for 1.0");
                }
            }
            return grpc::Status::OK;
        }

        grpc::Status mapJointState(const v1::JointState &state, const std::vector<std::string> &jointNames,
                                   const std::string &field, std::vector<double> &positions)
        {
            const std::size_t dof = jointNames.size();
            if (static_cast<std::size_t>(state.positions_size()) != dof)
            {
                return invalidField(field + ".positions", "has " + std::to_string(state.positions_size()) +
                                                              " entries, the robot has " + std::to_string(dof) +
                                                              " joints");
            }
            positions.assign(dof, 0.0);
            if (state.names_size() == 0)
            {
                for (std::size_t i = 0; i < dof; ++i)
                {
                    positions[i] = state.positions(static_cast<int>(i));
                }
                return grpc::Status::OK;
            }
            if (static_cast<std::size_t>(state.names_size()) != dof)
            {
                return invalidField(field + ".names", "must name every joint once");
            }
            std::unordered_map<std::string, std::size_t> index;
            for (std::size_t i = 0; i < dof; ++i)
            {
                index.emplace(jointNames[i], i);
            }
            std::vector<bool> seen(dof, false);
            for (int i = 0; i < state.names_size(); ++i)
            {
                auto it = index.find(state.names(i));
                if (it == index.end())
                {
                    return invalidField(indexed(field + ".names", static_cast<std::size_t>(i)),
                                        "unknown joint " + quote(state.names(i)));
                }
                if (seen[it->second])
                {
                    return invalidField(indexed(field + ".names", static_cast<std::size_t>(i)),
                                        "joint " + quote(state.names(i)) + " named twice");
                }
                seen[it->second] = true;
                positions[it->second] = state.positions(i);
            }
            return grpc::Status::OK;
        }
    }  // namespace server
}  // namespace gitstar
