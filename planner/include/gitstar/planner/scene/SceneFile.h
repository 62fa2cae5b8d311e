#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gitstar/planner/scene/Scene.h"

namespace gitstar
{
    namespace scene
    {
        /** Which robot a scene file asks for, and its parameters. */
        struct RobotSpec
        {
            /** "chain" (URDF kinematic chain), "rigid_body" or "point". */
            std::string type{"chain"};

            // chain
            /** The URDF text (a file is read when the scene is loaded; "builtin:panda7" gives the built-in arm). */
            std::string urdfXml;
            /** Where the URDF came from, for messages. */
            std::string urdfSource;
            /** Pose of the URDF root link in the world. */
            Pose base;
            /** Metres added around every link shape (scene::padded). */
            double padding{0.0};
            /** The robot's package_path: directories searched first for package:// meshes, already resolved
                against the scene file's directory. */
            std::vector<std::string> packagePath;
            bool selfCollision{true};
            /** Link pairs whose collisions are ignored, on top of adjacent links. */
            std::vector<std::pair<std::string, std::string>> allowedCollisions;

            // rigid_body
            /** "se2" or "se3". */
            std::string space{"se3"};
            /** The body's shapes in its own frame. */
            std::vector<Shape> shapes;
            /** Position bounds (x, y, z; z unused by se2). */
            Eigen::Vector3d lower{Eigen::Vector3d::Constant(-1.0)};
            Eigen::Vector3d upper{Eigen::Vector3d::Constant(1.0)};
            /** Height of the plane an se2 body moves in. */
            double height{0.0};

            // point
            /** Bounds of the R^n hypercube world, one entry per dimension. */
            std::vector<double> pointLower, pointUpper;
            /** Axis-aligned obstacle boxes in R^n as (lower, upper) corners. */
            std::vector<std::pair<std::vector<double>, std::vector<double>>> boxes;
        };

        /** A straight-line move of one link of a chain robot right next to the start or the goal, like
            MoveIt's grasp approach and retreat: the link's origin travels `distance` metres along `direction`
            with its orientation fixed. SceneProblem turns it into joint-space waypoints that the planners draw
            as their first samples, which is how a 5 mm slot becomes reachable from the first batch. */
        struct LinearMotionSpec
        {
            std::string link;
            /** Unit vector. For a goal approach the direction the link moves in while arriving at the goal, for a
                start retreat the direction it moves in while leaving the start. */
            Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
            /** Whether direction is in the world frame or in the link's own frame at the root configuration. */
            bool inLinkFrame{false};
            double distance{0.0};
        };

        /** Everything a scene file describes: obstacles, robot, start, goal and planning settings. */
        struct SceneFile
        {
            std::string name;
            ScenePtr scene;
            RobotSpec robot;
            /** Start and goal in the robot's state coordinates (joint values; x y yaw; x y z qw qx qy qz; R^n). */
            std::vector<double> start;
            std::vector<double> goal;
            /** Optional guides for the planners' samplers (goal_approach, start_retreat). */
            std::optional<LinearMotionSpec> goalApproach;
            std::optional<LinearMotionSpec> startRetreat;
            /** Planning time the task is meant for, in seconds. */
            double budget{5.0};
            /** Motion checking resolution in metres: no point of the robot moves further between two checked
                states of a motion (for the point robot: the Euclidean step). */
            double resolution{0.002};
        };
    }  // namespace scene
}  // namespace gitstar
