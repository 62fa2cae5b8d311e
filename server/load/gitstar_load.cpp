// gitstar-load: load and latency measurements of a running gitstar-server. See docs/benchmarks-service.md.
//
//   gitstar-load ttfb       request → first byte for a cached scene, against in-process planning of the same query
//   gitstar-load latency    improvement found in the planner → received by the client
//   gitstar-load throughput short plans per second from concurrent clients
//   gitstar-load soak       many plans; resident memory after warm-up and at the end (from /metrics)
//   gitstar-load release    client cancel / client deadline of a running plan → the next queued plan starts
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <mutex>
#include <numeric>
#include <thread>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>
#include <CLI/CLI.hpp>

#include "LoadReport.h"
#include "gitstar/client/Client.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/server/PlanningWorld.h"

namespace
{
    namespace v1 = gitstar::v1;
    using gitstar::load::percentile;
    using gitstar::load::summarise;
    using gitstar::load::unixNanos;
    using Clock = std::chrono::steady_clock;

    double seconds(Clock::duration d)
    {
        return std::chrono::duration<double>(d).count();
    }

    /** A free unit cube with one sphere off the straight line: RRT-Connect's first solution is immediate, so
        the time to first byte is almost all service overhead. */
    v1::Scene openScene()
    {
        v1::Scene scene;
        scene.set_name("load-open");
        auto *workspace = scene.mutable_workspace();
        workspace->set_max_x(1.0);
        workspace->set_max_y(1.0);
        workspace->set_max_z(1.0);
        auto *sphere = scene.add_objects();
        sphere->set_id("ball");
        sphere->mutable_pose()->set_x(0.5);
        sphere->mutable_pose()->set_y(0.8);
        sphere->mutable_pose()->set_z(0.5);
        sphere->mutable_sphere()->set_radius(0.1);
        return scene;
    }

    v1::PlanRequest openRequest(const std::string &sceneId, const std::string &planner, double budget)
    {
        v1::PlanRequest request;
        request.set_scene_id(sceneId);
        request.mutable_robot()->mutable_point()->set_dimension(3);
        for (double q : {0.1, 0.1, 0.1})
        {
            request.mutable_start_state()->add_positions(q);
        }
        auto *goal = request.add_goals()->mutable_joint_configuration();
        for (double q : {0.9, 0.1, 0.1})
        {
            goal->add_positions(q);
        }
        request.set_planner_id(planner);
        request.set_allowed_planning_time(budget);
        return request;
    }

    v1::PlanRequest problemRequest(const std::string &name, unsigned int dimension, const std::string &planner,
                                   double budget)
    {
        v1::PlanRequest request;
        request.mutable_problem()->set_name(name);
        request.mutable_problem()->set_dimension(dimension);
        request.set_planner_id(planner);
        request.set_allowed_planning_time(budget);
        return request;
    }

    /** In-process: the same world code and planner as the server, timed from solve() to its return. */
    std::vector<double> inProcessFirstSolution(const v1::Scene &scene, const std::string &planner, int runs)
    {
        auto geometry = std::make_shared<const gitstar::server::SceneGeometry>(scene);
        v1::PointRobot robot;
        robot.set_dimension(3);
        auto world = gitstar::server::makePointRobotWorld(geometry, robot);
        auto setup = world->makeSetup();
        const auto &si = setup->getSpaceInformation();
        auto instance = gitstar::PlannerFactory::create(planner, si);
        std::vector<double> times;
        for (int i = 0; i < runs; ++i)
        {
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
            si->getStateSpace()->copyFromReals(start.get(), {0.1, 0.1, 0.1});
            si->getStateSpace()->copyFromReals(goal.get(), {0.9, 0.1, 0.1});
            pdef->setStartAndGoalStates(start, goal);
            instance->clear();
            instance->setProblemDefinition(pdef);
            const auto before = Clock::now();
            instance->solve(ompl::base::timedPlannerTerminationCondition(1.0));
            times.push_back(seconds(Clock::now() - before));
        }
        return times;
    }

    double residentBytes(const std::string &metricsAddress)
    {
        const std::string command = "curl -s --max-time 5 http://" + metricsAddress + "/metrics";
        FILE *pipe = popen(command.c_str(), "r");
        if (pipe == nullptr)
        {
            return std::nan("");
        }
        char line[4096];
        double value = std::nan("");
        while (fgets(line, sizeof line, pipe) != nullptr)
        {
            if (std::strncmp(line, "process_resident_memory_bytes ", 30) == 0)
            {
                value = std::atof(line + 30);
            }
        }
        pclose(pipe);
        return value;
    }
    /** One release measurement: a long plan runs on the only worker with a short plan queued behind it; the
        long plan's client cancels it (or its client deadline passes); the result is the time from then to the
        queued plan's planning start (server stamp, same system clock on loopback). Returns NaN if the queued
        plan did not reach the server before the release or did not run. */
    double measureRelease(const std::string &server, const std::string &planner, bool byDeadline, double deadline)
    {
        gitstar::Client holder(server);
        gitstar::Client next(server);
        // Deadline mode does not wait for the long plan's first solution.
        std::atomic<bool> running{byDeadline};
        std::atomic<std::int64_t> releasedAt{0};
        std::thread holding(
            [&]
            {
                gitstar::Client::PlanOptions options;
                auto request = problemRequest("dividing_walls", 4, planner, 30.0);
                if (byDeadline)
                {
                    options.deadlineSeconds = deadline;
                    // The deadline is set from the system clock when the call starts.
                    releasedAt = unixNanos() + static_cast<std::int64_t>(deadline * 1e9);
                }
                holder.plan(
                    request,
                    [&](const v1::PlanUpdate &)
                    {
                        if (byDeadline)
                        {
                            return true;
                        }
                        running = true;
                        // Cancel once the queued plan has had time to arrive; stamp just before cancelling.
                        std::this_thread::sleep_for(std::chrono::milliseconds(30));
                        releasedAt = unixNanos();
                        return false;
                    },
                    options);
            });
        if (byDeadline)
        {
            // The long plan need not have found a solution yet; give its request time to reach the worker.
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        while (!running)
        {
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        std::int64_t received = 0;
        std::int64_t started = 0;
        std::vector<v1::PlanUpdate> updates;
        const bool ok = next.plan(problemRequest("dividing_walls", 4, "rrtconnect", 0.05), updates).ok();
        holding.join();
        if (!ok || updates.empty())
        {
            return std::nan("");
        }
        received = updates.back().timing().received_unix_nanos();
        started = updates.back().timing().planning_started_unix_nanos();
        if (received >= releasedAt || started == 0)
        {
            return std::nan("");
        }
        return 1e-9 * static_cast<double>(started - releasedAt);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::noOutputHandler();
    CLI::App app{"gitstar-load: load and latency measurements of a gitstar-server on loopback"};
    app.require_subcommand(1);
    std::string server = "127.0.0.1:50051";
    std::string metrics = "127.0.0.1:9464";
    app.add_option("--server", server, "gRPC address")->capture_default_str();
    app.add_option("--metrics", metrics, "metrics address (soak)")->capture_default_str();

    int requests = 1000;
    std::string planner = "rrtconnect";
    auto *ttfb = app.add_subcommand("ttfb", "Request to first byte, cached scene, vs in-process planning");
    ttfb->add_option("--requests", requests, "Sequential requests")->capture_default_str();
    ttfb->add_option("--planner", planner)->capture_default_str();

    double budget = 1.0;
    std::string latencyPlanner = "rrtstar";
    auto *latency = app.add_subcommand("latency", "Improvement found → client received (loopback, same clock)");
    latency->add_option("--requests", requests, "Sequential plans")->capture_default_str();
    latency->add_option("--time", budget, "Budget of each plan")->capture_default_str();
    latency->add_option("--planner", latencyPlanner)->capture_default_str();

    int clients = 2;
    double duration = 10.0;
    double shortBudget = 0.02;
    auto *throughput = app.add_subcommand("throughput", "Short plans per second from concurrent clients");
    throughput->add_option("--clients", clients)->capture_default_str();
    throughput->add_option("--duration", duration, "Seconds")->capture_default_str();
    throughput->add_option("--time", shortBudget, "Budget of each plan (rrtstar plans for all of it)")
        ->capture_default_str();

    int warmup = 1000;
    auto *soak = app.add_subcommand("soak", "Many plans; resident memory after warm-up and at the end");
    soak->add_option("--requests", requests, "Plans in total")->capture_default_str();
    soak->add_option("--warmup", warmup, "Plans before the reference memory sample")->capture_default_str();
    soak->add_option("--clients", clients)->capture_default_str();
    int releases = 50;
    std::string releasePlanner = "gitstar";
    double releaseDeadline = 0.3;
    auto *release = app.add_subcommand(
        "release", "Client cancel and client deadline of a running plan -> the next queued plan starts (1 worker)");
    release->add_option("--requests", releases, "Cancellations, and as many deadlines")->capture_default_str();
    release->add_option("--planner", releasePlanner, "Planner of the plan that is cancelled")->capture_default_str();
    release->add_option("--deadline", releaseDeadline, "Client deadline of the plan that expires, s")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    gitstar::Client client(server);
    if (!client.waitForConnected(10.0))
    {
        std::cerr << "cannot connect to " << server << "\n";
        return 1;
    }

    if (*ttfb)
    {
        v1::SceneRef ref;
        auto status = client.putScene(openScene(), ref);
        if (!status.ok())
        {
            std::cerr << status.error_message() << "\n";
            return 1;
        }
        std::vector<double> firstByte, serverPlanning, overhead;
        for (int i = 0; i < requests + 20; ++i)
        {
            const auto request = openRequest(ref.id(), planner, 1.0);
            const auto sent = Clock::now();
            bool first = true;
            double t = 0.0;
            double planning = 0.0;
            client.plan(request,
                        [&](const v1::PlanUpdate &update)
                        {
                            if (first)
                            {
                                first = false;
                                t = seconds(Clock::now() - sent);
                                planning = 1e-9 * static_cast<double>(update.timing().found_unix_nanos() -
                                                                      update.timing().planning_started_unix_nanos());
                            }
                            return true;
                        });
            if (i >= 20)  // warm-up: connection, caches, first planner construction
            {
                firstByte.push_back(t);
                serverPlanning.push_back(planning);
                overhead.push_back(t - planning);
            }
        }
        const auto local = inProcessFirstSolution(openScene(), planner, requests);
        summarise("client request -> first byte", firstByte);
        summarise("server planning start -> first solution", serverPlanning);
        summarise("service overhead (first byte - planning)", overhead);
        summarise("in-process solve() to first solution", local);
        std::printf("overhead vs in-process medians: %.3f ms\n",
                    1e3 * (percentile(firstByte, 50) - percentile(local, 50)));
        return 0;
    }

    if (*latency)
    {
        std::vector<double> delays;
        std::size_t improvements = 0;
        for (int i = 0; i < requests; ++i)
        {
            client.plan(
                problemRequest("dividing_walls", 4, latencyPlanner, budget),
                [&](const v1::PlanUpdate &update)
                {
                    const auto received = unixNanos();
                    if (update.kind() == v1::IMPROVED)
                    {
                        ++improvements;
                        delays.push_back(1e-9 * static_cast<double>(received - update.timing().found_unix_nanos()));
                    }
                    return true;
                });
        }
        summarise("improvement found -> client received", delays);
        return 0;
    }

    if (*throughput)
    {
        std::atomic<bool> stop{false};
        std::atomic<long> completed{0}, refused{0}, failed{0};
        std::vector<std::thread> threads;
        const auto started = Clock::now();
        for (int c = 0; c < clients; ++c)
        {
            threads.emplace_back(
                [&]
                {
                    gitstar::Client own(server);
                    while (!stop)
                    {
                        std::vector<v1::PlanUpdate> updates;
                        auto status = own.plan(problemRequest("dividing_walls", 4, "rrtstar", shortBudget), updates);
                        if (status.ok())
                        {
                            ++completed;
                        }
                        else if (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED)
                        {
                            ++refused;
                        }
                        else
                        {
                            ++failed;
                        }
                    }
                });
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(duration));
        stop = true;
        for (auto &thread : threads)
        {
            thread.join();
        }
        const double elapsed = seconds(Clock::now() - started);
        std::printf(
            "clients=%d budget=%.3fs elapsed=%.2fs completed=%ld refused=%ld failed=%ld rate=%.2f plans/s "
            "(ideal per worker %.2f plans/s)\n",
            clients, shortBudget, elapsed, completed.load(), refused.load(), failed.load(),
            static_cast<double>(completed.load()) / elapsed, 1.0 / shortBudget);
        return failed == 0 ? 0 : 1;
    }

    if (*release)
    {
        for (const bool byDeadline : {false, true})
        {
            std::vector<double> delays;
            int skipped = 0;
            for (int i = 0; i < releases; ++i)
            {
                const double delay = measureRelease(server, releasePlanner, byDeadline, releaseDeadline);
                if (std::isnan(delay))
                {
                    ++skipped;
                }
                else
                {
                    delays.push_back(delay);
                }
            }
            summarise(byDeadline ? "client deadline -> next plan starts" : "client cancel -> next plan starts", delays);
            std::printf("  (%s, %d samples without a queued plan skipped)\n", releasePlanner.c_str(), skipped);
        }
        return 0;
    }
    if (*soak)
    {
        std::atomic<int> next{0};
        std::atomic<long> failed{0};
        double reference = std::nan("");
        std::mutex referenceMutex;
        std::vector<std::thread> threads;
        const auto started = Clock::now();
        for (int c = 0; c < clients; ++c)
        {
            threads.emplace_back(
                [&]
                {
                    gitstar::Client own(server);
                    for (int i = next++; i < requests; i = next++)
                    {
                        std::vector<v1::PlanUpdate> updates;
                        auto request = problemRequest("dividing_walls", 4, "rrtconnect", 0.05);
                        request.set_request_id("soak-" + std::to_string(i));
                        if (!own.plan(request, updates).ok())
                        {
                            ++failed;
                        }
                        if (i == warmup)
                        {
                            std::lock_guard<std::mutex> lock(referenceMutex);
                            reference = residentBytes(metrics);
                            std::printf("after %d plans (warm-up): rss=%.1f MiB\n", warmup, reference / 1048576.0);
                            std::fflush(stdout);
                        }
                    }
                });
        }
        for (auto &thread : threads)
        {
            thread.join();
        }
        const double end = residentBytes(metrics);
        std::printf("after %d plans: rss=%.1f MiB, growth after warm-up %.2f %%, failed=%ld, %.1f s\n", requests,
                    end / 1048576.0, 100.0 * (end - reference) / reference, failed.load(),
                    seconds(Clock::now() - started));
        return failed == 0 ? 0 : 1;
    }
    return 0;
}
