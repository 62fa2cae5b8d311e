// What mirroring onto DDS costs the server per update, and how long a sample takes to reach a subscriber in
// another process on loopback. Run: build/bin/bench_dds_publish (Cyclone is pinned to 127.0.0.1 here).
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/DdsMirror.h")
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gitstar/dds/DdsMirror.h"
#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/planner/timing/StopAtWaypointsParameterization.h"

extern char **environ;

using namespace gitstar::dds;

namespace
{
    const std::vector<std::string> kJoints{"j1", "j2", "j3", "j4", "j5", "j6", "j7"};
    const TrajectoryTiming kTiming{
        {{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61}, {15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0}}, {0.5, 0.5}};

    /** Sets up loopback once, before the first participant of the process. */
    std::uint32_t benchDomain()
    {
        static const std::uint32_t domain = []
        {
            setenv("CYCLONEDDS_URI", loopbackConfig().c_str(), 1);
            return static_cast<std::uint32_t>(getpid() % 200) + 10;
        }();
        return domain;
    }

    UpdateRecord makeUpdate(std::size_t waypoints)
    {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> angle(-2.8, 2.8);
        UpdateRecord update;
        update.requestId = "bench";
        update.kind = UpdateKind::Improved;
        update.resultCode = "SUCCESS";
        update.cost = 1.0;
        update.jointNames = kJoints;
        update.waypoints.assign(waypoints, std::vector<double>(kJoints.size()));
        for (auto &waypoint : update.waypoints)
        {
            std::generate(waypoint.begin(), waypoint.end(), [&] { return angle(rng); });
        }
        update.timing = kTiming;
        return update;
    }

    MirrorOptions benchOptions(const std::string &suffix)
    {
        MirrorOptions options;
        options.domainId = benchDomain();
        options.planUpdatesTopic += suffix;
        options.planStatusTopic += suffix;
        options.trajectoryTopic += suffix;
        return options;
    }

    /** gitstar-dds-echo in another process, stdout to a file; killed when this goes away. */
    class Subscriber
    {
    public:
        Subscriber(const MirrorOptions &options, const std::string &topic, const std::string &out)
        {
            const std::string binary = std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-dds-echo";
            std::vector<std::string> args{binary,     "--domain", std::to_string(options.domainId), "--topic", topic,
                                          "--format", "json"};
            std::vector<char *> argv;
            for (std::string &arg : args)
            {
                argv.push_back(arg.data());
            }
            argv.push_back(nullptr);
            posix_spawn_file_actions_t actions;
            posix_spawn_file_actions_init(&actions);
            posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (posix_spawn(&pid_, binary.c_str(), &actions, nullptr, argv.data(), environ) != 0)
            {
                pid_ = -1;
            }
            posix_spawn_file_actions_destroy(&actions);
        }

        ~Subscriber()
        {
            if (pid_ > 0)
            {
                kill(pid_, SIGTERM);
                waitpid(pid_, nullptr, 0);
            }
        }

        bool started() const { return pid_ > 0; }

    private:
        pid_t pid_{-1};
    };
}  // namespace

/** Server-side cost of one plan_updates sample of N waypoints x 7 joints, no subscriber. */
static void BM_PublishUpdateNoSubscriber(benchmark::State &state)
{
    MirrorOptions options = benchOptions("_nosub");
    options.publishTrajectories = false;
    DdsMirror mirror(options);
    UpdateRecord update = makeUpdate(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state)
    {
        ++update.sequence;
        mirror.publish(update);
    }
    if (mirror.publishErrors() != 0)
    {
        state.SkipWithError(mirror.lastError().c_str());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PublishUpdateNoSubscriber)->Arg(100)->Unit(benchmark::kMicrosecond);

/** The same with a subscriber in another process, so that every write goes out on the loopback socket. */
static void BM_PublishUpdateRemoteSubscriber(benchmark::State &state)
{
    MirrorOptions options = benchOptions("_sub");
    options.publishTrajectories = false;
    DdsMirror mirror(options);
    const std::string out = "/tmp/gitstar_bench_dds_sub_" + std::to_string(getpid()) + ".jsonl";
    Subscriber subscriber(options, options.planUpdatesTopic, out);
    if (!subscriber.started() || !mirror.waitForSubscribers(MirrorTopic::PlanUpdates, 1, std::chrono::seconds(30)))
    {
        state.SkipWithError("subscriber did not match");
        return;
    }
    // Let the subscriber's side of the match complete too (it announces it on stderr).
    std::this_thread::sleep_for(std::chrono::seconds(1));
    UpdateRecord update = makeUpdate(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state)
    {
        ++update.sequence;
        mirror.publish(update);
    }
    state.counters["errors"] = static_cast<double>(mirror.publishErrors());
    state.SetItemsProcessed(state.iterations());
    std::remove(out.c_str());
}
BENCHMARK(BM_PublishUpdateRemoteSubscriber)->Arg(100)->Unit(benchmark::kMicrosecond);

/** A FINAL update: the plan_updates sample plus timing the path and writing the JointTrajectory. */
static void BM_PublishFinalWithTrajectory(benchmark::State &state)
{
    DdsMirror mirror(benchOptions("_final"));
    UpdateRecord update = makeUpdate(static_cast<std::size_t>(state.range(0)));
    update.kind = UpdateKind::Final;
    for (auto _ : state)
    {
        ++update.sequence;
        mirror.publish(update);
    }
    if (mirror.publishErrors() != 0)
    {
        state.SkipWithError(mirror.lastError().c_str());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PublishFinalWithTrajectory)->Arg(100)->Unit(benchmark::kMicrosecond);

/** Time parameterisation alone, for the share of the FINAL's cost. */
static void BM_TimeParameterization(benchmark::State &state)
{
    const UpdateRecord update = makeUpdate(static_cast<std::size_t>(state.range(0)));
    const gitstar::timing::StopAtWaypointsParameterization timing;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(timing.compute(update.waypoints, kTiming.limits, kTiming.scaling));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TimeParameterization)->Arg(100)->Unit(benchmark::kMicrosecond);

/** Loopback latency from DdsMirror::publish to the sample taken by gitstar-dds-echo in another process,
    from the publisher's stamp_ns to the subscriber's receive stamp (one host, one clock). Updates are paced
    5 ms apart like a planner's improvements, not a flood. Reports p50/p99/max in microseconds. */
static void BM_LoopbackLatency(benchmark::State &state)
{
    MirrorOptions options = benchOptions("_latency");
    options.publishTrajectories = false;
    DdsMirror mirror(options);
    const std::string out = "/tmp/gitstar_bench_dds_latency_" + std::to_string(getpid()) + ".jsonl";
    const int samples = static_cast<int>(state.range(0));
    std::vector<double> latencies;
    {
        Subscriber subscriber(options, options.planUpdatesTopic, out);
        if (!subscriber.started() || !mirror.waitForSubscribers(MirrorTopic::PlanUpdates, 1, std::chrono::seconds(30)))
        {
            state.SkipWithError("subscriber did not match");
            return;
        }
        std::this_thread::sleep_for(std::chrono::seconds(1));
        UpdateRecord update = makeUpdate(100);
        for (auto _ : state)
        {
            for (int i = 0; i < samples; ++i)
            {
                update.sequence = static_cast<std::uint32_t>(i + 1);
                update.requestId = "latency-" + std::to_string(i % 8);
                mirror.publish(update);
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        }
        // Let the last samples land before stopping the subscriber.
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    std::ifstream in(out);
    std::string line;
    while (std::getline(in, line))
    {
        const nlohmann::json sample = nlohmann::json::parse(line, nullptr, false);
        if (!sample.is_discarded() && sample.contains("received_ns"))
        {
            latencies.push_back((sample["received_ns"].get<double>() - sample["stamp_ns"].get<double>()) * 1e-3);
        }
    }
    std::remove(out.c_str());
    if (latencies.empty())
    {
        state.SkipWithError("no samples received");
        return;
    }
    std::sort(latencies.begin(), latencies.end());
    const auto at = [&](double q)
    { return latencies[std::min(latencies.size() - 1, static_cast<std::size_t>(q * latencies.size()))]; };
    state.counters["received"] = static_cast<double>(latencies.size());
    state.counters["p50_us"] = at(0.50);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = latencies.back();
}
BENCHMARK(BM_LoopbackLatency)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

#endif  // __has_include("gitstar/dds/DdsMirror.h")
