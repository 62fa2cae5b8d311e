// gitstar: command-line client of the planning service. See docs/service.md.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ConnectionFlags.h"
#include "DdsEchoCommand.h"
#include "LinearMotionFlag.h"
#include "gitstar/client/Client.h"

namespace
{
    using gitstar::Client;
    namespace v1 = gitstar::v1;

    int reportError(const grpc::Status &status)
    {
        std::cerr << "error: " << gitstar::statusCodeName(status.error_code()) << ": " << status.error_message()
                  << "\n";
        return 1;
    }

    /** Reads a scene from JSON (proto3 JSON mapping, *.json) or protobuf text format (anything else). */
    bool readSceneFile(const std::string &path, v1::Scene &scene, std::string &error)
    {
        std::ifstream in(path);
        if (!in)
        {
            error = "cannot read " + path;
            return false;
        }
        std::stringstream text;
        text << in.rdbuf();
        const bool json = path.size() > 5 && path.substr(path.size() - 5) == ".json";
        if (json)
        {
            auto status = google::protobuf::util::JsonStringToMessage(text.str(), &scene);
            if (!status.ok())
            {
                error = path + ": " + status.ToString();
                return false;
            }
            return true;
        }
        if (!google::protobuf::TextFormat::ParseFromString(text.str(), &scene))
        {
            error = path + ": not a gitstar.v1.Scene in protobuf text format";
            return false;
        }
        return true;
    }

    /** "0.1,0.2,0.3" into positions. */
    bool parseNumbers(const std::string &text, v1::JointState &state)
    {
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
        {
            try
            {
                std::size_t used = 0;
                state.add_positions(std::stod(item, &used));
                if (used != item.size())
                {
                    return false;
                }
            }
            catch (...)
            {
                return false;
            }
        }
        return state.positions_size() > 0;
    }

    /** "point:N[:radius]" or a built-in robot name. */
    bool parseRobot(const std::string &text, v1::RobotSpec &robot)
    {
        if (text.rfind("urdf:", 0) == 0)
        {
            // The client reads the file; the server never reads files.
            std::ifstream in(text.substr(5));
            if (!in)
            {
                return false;
            }
            std::stringstream urdf;
            urdf << in.rdbuf();
            robot.set_urdf(urdf.str());
            return true;
        }
        if (text.rfind("point:", 0) != 0)
        {
            robot.set_builtin(text);
            return true;
        }
        std::stringstream in(text.substr(6));
        std::string dimension, radius;
        std::getline(in, dimension, ':');
        std::getline(in, radius, ':');
        try
        {
            robot.mutable_point()->set_dimension(static_cast<std::uint32_t>(std::stoul(dimension)));
            if (!radius.empty())
            {
                robot.mutable_point()->set_radius(std::stod(radius));
            }
        }
        catch (...)
        {
            return false;
        }
        return true;
    }

    std::string pathToText(const v1::Path &path)
    {
        std::ostringstream out;
        out << std::setprecision(6);
        for (int i = 0; i < path.waypoints_size(); ++i)
        {
            out << "  [" << i << "]";
            for (double q : path.waypoints(i).positions())
            {
                out << " " << q;
            }
            out << "\n";
        }
        return out.str();
    }

    nlohmann::json updateToJson(const v1::PlanUpdate &update, bool withPath)
    {
        nlohmann::json line;
        line["request_id"] = update.request_id();
        line["seq"] = update.sequence();
        line["kind"] = v1::UpdateKind_Name(update.kind());
        line["code"] = update.kind() == v1::FINAL ? v1::ResultCode_Name(update.code()) : "";
        line["cost"] = update.cost();
        line["elapsed"] = update.elapsed();
        line["planner"] = update.planner_id();
        line["waypoints"] = update.path().waypoints_size();
        line["samples"] = update.statistics().samples();
        line["collision_checks"] = update.statistics().collision_checks();
        line["iterations"] = update.statistics().iterations();
        line["planner_time"] = update.statistics().planner_time();
        if (withPath)
        {
            line["joint_names"] =
                std::vector<std::string>(update.path().joint_names().begin(), update.path().joint_names().end());
            nlohmann::json waypoints = nlohmann::json::array();
            for (const auto &waypoint : update.path().waypoints())
            {
                waypoints.push_back(std::vector<double>(waypoint.positions().begin(), waypoint.positions().end()));
            }
            line["path"] = waypoints;
            line["reached_goal_index"] = update.reached_goal_index();
            if (!update.message().empty())
            {
                line["message"] = update.message();
            }
        }
        return line;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"gitstar: client of the gitstar planning service"};
    app.require_subcommand(1);
    std::string server = "127.0.0.1:50051";
    app.add_option("--server", server, "Server address host:port")->envname("GITSTAR_SERVER")->capture_default_str();
    gitstar::ConnectionOptions connection;
    gitstar::cli::addConnectionFlags(app, connection);

    auto *info = app.add_subcommand("info", "Show the server's version, planners, heuristics, robots and problems");
    auto *health = app.add_subcommand("health", "Print SERVING or NOT_SERVING; exit 0 only when serving");
    double healthTimeout = 5.0;
    health->add_option("--timeout", healthTimeout, "Seconds to wait for an answer")->capture_default_str();

    auto *scene = app.add_subcommand("scene", "Store, show, list and delete scenes");
    scene->require_subcommand(1);
    std::string sceneFile, sceneId;
    auto *scenePut = scene->add_subcommand("put", "Store a scene file (protobuf text format, or JSON if *.json)");
    scenePut->add_option("FILE", sceneFile, "Scene file")->required();
    auto *sceneList = scene->add_subcommand("list", "List stored scenes");
    auto *sceneGet = scene->add_subcommand("get", "Print a stored scene as JSON");
    sceneGet->add_option("ID", sceneId, "Scene id")->required();
    auto *sceneDelete = scene->add_subcommand("delete", "Delete a stored scene");
    sceneDelete->add_option("ID", sceneId, "Scene id")->required();

    gitstar::cli::addDdsEchoCommand(app);

    auto *plan = app.add_subcommand("plan", "Plan, showing each improvement live, then the final path");
    std::string problem, planSceneFile, planSceneId, robot, start, planner, heuristic, format = "text", requestId;
    std::vector<std::string> goals;
    unsigned int dimension = 0, instance = 0;
    double time = 1.0, costThreshold = 0.0, minInterval = 0.0, deadline = 0.0;
    std::uint64_t seed = 0;
    bool simplify = false;
    auto *problemOption =
        plan->add_option("--problem", problem, "Built-in problem (the names gitstar-bench takes, see 'info')");
    plan->add_option("--dim", dimension, "Dimension of a hypercube problem")->needs(problemOption);
    plan->add_option("--instance", instance, "Instance of a random problem, from 1")->needs(problemOption);
    auto *fileOption = plan->add_option("--scene-file", planSceneFile, "Scene file to send inline");
    auto *idOption = plan->add_option("--scene", planSceneId, "Id of a stored scene");
    problemOption->excludes(fileOption)->excludes(idOption);
    fileOption->excludes(idOption);
    plan->add_option("--robot", robot, "Robot: a built-in name, point:N[:radius] or urdf:FILE");
    plan->add_option("--start", start, "Start configuration, comma-separated");
    plan->add_option("--goal", goals,
                     "Goal configuration, comma-separated, optionally ~TOL for a ball (repeat for any-of goals)");
    std::vector<std::string> goalApproaches;
    std::string startRetreat;
    plan->add_option("--goal-approach", goalApproaches,
                     std::string("How the link arrives at a goal along a straight line, ") +
                         gitstar::cli::linearMotionSyntax +
                         " (direction in the world frame, or the link's with :link; metres in (0, 1]); the i-th "
                         "applies to the i-th --goal, e.g. panda_tcp:1,0,0:0.08");
    plan->add_option("--start-retreat", startRetreat,
                     std::string("How the link leaves the start along a straight line, ") +
                         gitstar::cli::linearMotionSyntax + ", e.g. panda_tcp:-1,0,0:0.2");
    plan->add_option("--planner", planner, "Planner id, e.g. gitstar, eitstar, rrtconnect, gitstar:paper");
    plan->add_option("--heuristic", heuristic, "Heuristic name or text for planners that take one");
    plan->add_option("--time", time, "Time budget in seconds")->capture_default_str();
    plan->add_option("--cost-threshold", costThreshold, "Stop once a path at most this cost is found");
    plan->add_option("--min-interval", minInterval, "Minimum seconds between streamed improvements");
    plan->add_option("--seed", seed, "Random seed (0: server's choice)");
    plan->add_flag("--simplify", simplify, "Shortcut and smooth the final path");
    plan->add_option("--request-id", requestId, "Client-chosen id echoed in updates and logs");
    plan->add_option("--deadline", deadline, "Client deadline in seconds (default: budget + 30 s)");
    plan->add_option("--format", format, "text or json (one JSON object per update per line)")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    // PlanRequest.trajectory: only a server with --dds uses them, to time the trajectories it publishes.
    double velocityScaling = 0.0, accelerationScaling = 0.0;
    bool publishImprovements = false;
    plan->add_option("--velocity-scaling", velocityScaling,
                     "DDS trajectories: fraction of every joint's velocity limit, in (0, 1] (default 1)")
        ->group("Trajectory (servers with --dds)");
    plan->add_option("--acceleration-scaling", accelerationScaling,
                     "DDS trajectories: fraction of every joint's acceleration limit, in (0, 1] (default 1)")
        ->group("Trajectory (servers with --dds)");
    plan->add_flag("--publish-improvements", publishImprovements,
                   "DDS trajectories: publish a timed trajectory for every improvement, not only the final path")
        ->group("Trajectory (servers with --dds)");

    CLI11_PARSE(app, argc, argv);
    std::unique_ptr<Client> connected;
    try
    {
        connected = std::make_unique<Client>(server, connection);
    }
    catch (const gitstar::ConnectionError &error)
    {
        std::cerr << "error: " << error.what() << "\n";
        return 2;
    }
    Client &client = *connected;

    if (*info)
    {
        v1::ServerInfo serverInfo;
        auto status = client.serverInfo(serverInfo);
        if (!status.ok())
        {
            return reportError(status);
        }
        auto list = [](const auto &items)
        {
            std::string out;
            for (const auto &item : items)
            {
                out += (out.empty() ? "" : ", ") + item;
            }
            return out;
        };
        std::cout << "version:         " << serverInfo.version() << "\n"
                  << "default planner: " << serverInfo.default_planner() << "\n"
                  << "planners:        " << list(serverInfo.planners()) << "\n"
                  << "heuristics:      " << list(serverInfo.heuristics()) << "\n"
                  << "robots:          " << list(serverInfo.robots()) << "\n"
                  << "scenes:          " << list(serverInfo.scenes()) << "\n"
                  << "problems:        " << list(serverInfo.problems()) << "\n"
                  << "workers:         " << serverInfo.workers() << "\n"
                  << "queue depth:     " << serverInfo.queue_depth() << "\n"
                  << "max budget:      " << serverInfo.max_budget() << " s\n"
                  << "max message:     " << serverInfo.max_message_bytes() << " bytes\n"
                  << "scene cache:     " << serverInfo.scene_cache_bytes() << " bytes\n";
        return 0;
    }

    if (*health)
    {
        grpc::health::v1::HealthCheckResponse::ServingStatus serving{};
        auto status = client.health(serving, "", healthTimeout);
        if (!status.ok())
        {
            return reportError(status);
        }
        std::cout << grpc::health::v1::HealthCheckResponse::ServingStatus_Name(serving) << "\n";
        return serving == grpc::health::v1::HealthCheckResponse::SERVING ? 0 : 1;
    }

    if (*scenePut)
    {
        v1::Scene message;
        std::string error;
        if (!readSceneFile(sceneFile, message, error))
        {
            std::cerr << "error: " << error << "\n";
            return 2;
        }
        v1::SceneRef ref;
        auto status = client.putScene(message, ref);
        if (!status.ok())
        {
            return reportError(status);
        }
        std::cout << ref.id() << "\n";
        return 0;
    }
    if (*sceneList)
    {
        v1::ListScenesResponse scenes;
        auto status = client.listScenes(scenes);
        if (!status.ok())
        {
            return reportError(status);
        }
        for (const auto &ref : scenes.scenes())
        {
            std::cout << ref.id() << "  " << std::setw(6) << ref.object_count() << " objects  " << std::setw(10)
                      << ref.size_bytes() << " bytes  " << ref.name() << "\n";
        }
        return 0;
    }
    if (*sceneGet)
    {
        v1::Scene message;
        auto status = client.getScene(sceneId, message);
        if (!status.ok())
        {
            return reportError(status);
        }
        std::string json;
        google::protobuf::util::JsonPrintOptions printOptions;
        printOptions.add_whitespace = true;
        (void)google::protobuf::util::MessageToJsonString(message, &json, printOptions);
        std::cout << json;
        return 0;
    }
    if (*sceneDelete)
    {
        auto status = client.deleteScene(sceneId);
        if (!status.ok())
        {
            return reportError(status);
        }
        std::cout << "deleted " << sceneId << "\n";
        return 0;
    }

    // plan
    v1::PlanRequest request;
    request.set_request_id(requestId);
    if (!problem.empty())
    {
        request.mutable_problem()->set_name(problem);
        request.mutable_problem()->set_dimension(dimension);
        request.mutable_problem()->set_instance(instance);
    }
    else if (!planSceneFile.empty())
    {
        std::string error;
        if (!readSceneFile(planSceneFile, *request.mutable_scene(), error))
        {
            std::cerr << "error: " << error << "\n";
            return 2;
        }
    }
    else if (!planSceneId.empty())
    {
        request.set_scene_id(planSceneId);
    }
    else
    {
        std::cerr << "error: give --problem, --scene-file or --scene\n";
        return 2;
    }
    if (!robot.empty() && !parseRobot(robot, *request.mutable_robot()))
    {
        std::cerr << "error: --robot: expected a built-in name, point:N[:radius] or urdf:FILE (readable)\n";
        return 2;
    }
    if (!start.empty() && !parseNumbers(start, *request.mutable_start_state()))
    {
        std::cerr << "error: --start: expected comma-separated numbers\n";
        return 2;
    }
    for (const auto &goalText : goals)
    {
        auto *goal = request.add_goals();
        const auto tilde = goalText.find('~');
        const bool region = tilde != std::string::npos;
        v1::JointState *state =
            region ? goal->mutable_joint_region()->mutable_center() : goal->mutable_joint_configuration();
        if (!parseNumbers(goalText.substr(0, tilde), *state))
        {
            std::cerr << "error: --goal: expected comma-separated numbers, optionally ~TOLERANCE\n";
            return 2;
        }
        if (region)
        {
            try
            {
                goal->mutable_joint_region()->set_tolerance(std::stod(goalText.substr(tilde + 1)));
            }
            catch (...)
            {
                std::cerr << "error: --goal: bad tolerance after '~'\n";
                return 2;
            }
        }
    }
    if (goalApproaches.size() > goals.size())
    {
        std::cerr << "error: --goal-approach: " << goalApproaches.size() << " approaches for " << goals.size()
                  << " --goal; give one --goal per approach\n";
        return 2;
    }
    for (std::size_t i = 0; i < goalApproaches.size(); ++i)
    {
        std::string error;
        if (!gitstar::cli::parseLinearMotion(goalApproaches[i],
                                             *request.mutable_goals(static_cast<int>(i))->mutable_approach(), error))
        {
            std::cerr << "error: --goal-approach: " << error << "\n";
            return 2;
        }
    }
    if (!startRetreat.empty())
    {
        std::string error;
        if (!gitstar::cli::parseLinearMotion(startRetreat, *request.mutable_start_retreat(), error))
        {
            std::cerr << "error: --start-retreat: " << error << "\n";
            return 2;
        }
    }
    request.set_planner_id(planner);
    request.set_heuristic(heuristic);
    request.set_allowed_planning_time(time);
    request.set_cost_threshold(costThreshold);
    request.set_min_update_interval(minInterval);
    request.set_seed(seed);
    request.set_simplify(simplify);
    // The server validates these too and stays the authority; checking here names the flag, not the field.
    for (const auto &[flag, factor] : {std::pair<const char *, double>{"--velocity-scaling", velocityScaling},
                                       std::pair<const char *, double>{"--acceleration-scaling", accelerationScaling}})
    {
        if (plan->count(flag) != 0 && !(factor > 0.0 && factor <= 1.0))
        {
            std::cerr << "error: " << flag << ": " << factor
                      << " is not in (0, 1]; give the fraction of the robot's limits to move at, e.g. 0.5\n";
            return 2;
        }
    }
    if (plan->count("--velocity-scaling") != 0 || plan->count("--acceleration-scaling") != 0 || publishImprovements)
    {
        request.mutable_trajectory()->set_velocity_scaling(velocityScaling);
        request.mutable_trajectory()->set_acceleration_scaling(accelerationScaling);
        request.mutable_trajectory()->set_publish_improvements(publishImprovements);
    }

    const bool json = format == "json";
    double previousCost = std::nan("");
    v1::PlanUpdate finalUpdate;
    bool gotFinal = false;
    Client::PlanOptions options;
    if (deadline > 0.0)
    {
        options.deadlineSeconds = deadline;
    }
    auto status = client.plan(
        request,
        [&](const v1::PlanUpdate &update)
        {
            const bool isFinal = update.kind() == v1::FINAL;
            if (json)
            {
                std::cout << updateToJson(update, isFinal).dump() << std::endl;
            }
            else if (!isFinal)
            {
                std::cout << std::fixed << std::setprecision(4) << "improved  t=" << update.elapsed()
                          << "s  cost=" << update.cost();
                if (!std::isnan(previousCost) && previousCost > 0.0)
                {
                    std::cout << std::setprecision(2)
                              << "  delta=" << 100.0 * (update.cost() - previousCost) / previousCost << "%";
                }
                std::cout << "  (#" << update.sequence() << ", " << update.path().waypoints_size() << " waypoints)"
                          << std::endl;
                previousCost = update.cost();
            }
            if (isFinal)
            {
                finalUpdate = update;
                gotFinal = true;
            }
            return true;
        },
        options);
    if (!status.ok())
    {
        return reportError(status);
    }
    if (!gotFinal)
    {
        std::cerr << "error: stream ended without a FINAL update\n";
        return 1;
    }
    if (!json)
    {
        std::cout << std::defaultfloat << "final     " << v1::ResultCode_Name(finalUpdate.code())
                  << "  planner=" << finalUpdate.planner_id() << "  cost=" << finalUpdate.cost()
                  << "  t=" << finalUpdate.elapsed() << "s  samples=" << finalUpdate.statistics().samples()
                  << "  collision_checks=" << finalUpdate.statistics().collision_checks()
                  << "  iterations=" << finalUpdate.statistics().iterations() << "\n";
        if (!finalUpdate.message().empty())
        {
            std::cout << "message   " << finalUpdate.message() << "\n";
        }
        if (finalUpdate.path().waypoints_size() > 0)
        {
            std::cout << "path (";
            for (int i = 0; i < finalUpdate.path().joint_names_size(); ++i)
            {
                std::cout << (i ? ", " : "") << finalUpdate.path().joint_names(i);
            }
            std::cout << "):\n" << pathToText(finalUpdate.path());
        }
    }
    return finalUpdate.code() == v1::SUCCESS ? 0 : 3;
}
