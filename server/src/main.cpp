// gitstar-server: the planning service. See docs/service.md.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <ompl/util/Console.h>
#include <prometheus/exposer.h>
#include <pthread.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "gitstar/planner/Version.h"
#include "gitstar/server/ConnectionAge.h"
#include "gitstar/server/CpuQuota.h"
#include "gitstar/server/HealthPort.h"
#include "gitstar/server/PlanRunner.h"
#include "gitstar/server/PlanningService.h"
#include "gitstar/server/TransportSecurity.h"

#ifdef GITSTAR_HAVE_DDS
#include "gitstar/dds/CommandLine.h"
#include "gitstar/dds/DdsMirror.h"
#include "gitstar/server/PlanMirrorBridge.h"
#endif

namespace
{
    using gitstar::server::TransportSecurityOptions;

    struct Options
    {
        std::string listen{"127.0.0.1:50051"};
        std::string metricsListen{"127.0.0.1:9464"};
        unsigned int workers{0};
        std::size_t queueDepth{16};
        std::size_t sceneCacheBytes{256u << 20};
        double maxBudget{60.0};
        std::size_t maxEvaluationRuns{100};
        std::size_t maxMessageBytes{4u << 20};
        double gracePeriod{5.0};
        std::string logLevel{"info"};
        std::string defaultPlanner;
        TransportSecurityOptions security;
        std::string healthListen;
        double maxConnectionAge{0.0};
    };

    /** Splits "host:port" and replaces the port. */
    std::string withPort(const std::string &address, int port)
    {
        const auto colon = address.rfind(':');
        return (colon == std::string::npos ? address : address.substr(0, colon)) + ":" + std::to_string(port);
    }

    template <typename Predicate>
    bool waitFor(Predicate done, std::chrono::duration<double> limit)
    {
        const auto until = std::chrono::steady_clock::now() + limit;
        while (!done())
        {
            if (std::chrono::steady_clock::now() >= until)
            {
                return false;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    using namespace gitstar::server;

    Options options;
    CLI::App app{"gitstar-server: GIT*/EIT* motion planning over gRPC, with anytime streaming of improvements."};
    app.set_config("--config", "", "Read options from this TOML/INI file (keys are the long option names)");
    app.add_option("--listen", options.listen, "gRPC listen address; port 0 picks a free port")
        ->envname("GITSTAR_LISTEN")
        ->capture_default_str();
    app.add_option("--metrics-listen", options.metricsListen,
                   "Prometheus /metrics address (plain HTTP, never TLS: keep it on loopback or a pod network); port 0 "
                   "picks a free port, 'off' disables")
        ->envname("GITSTAR_METRICS_LISTEN")
        ->capture_default_str();
    app.add_option("--workers", options.workers, "Planning worker threads; 0 means the cgroup CPU quota")
        ->envname("GITSTAR_WORKERS")
        ->capture_default_str();
    app.add_option("--queue-depth", options.queueDepth,
                   "Plans that may wait while all workers are busy; beyond that RESOURCE_EXHAUSTED")
        ->envname("GITSTAR_QUEUE_DEPTH")
        ->capture_default_str();
    app.add_option("--scene-cache-bytes", options.sceneCacheBytes, "Byte budget of the LRU scene cache")
        ->envname("GITSTAR_SCENE_CACHE_BYTES")
        ->capture_default_str();
    app.add_option("--max-budget", options.maxBudget, "Largest allowed_planning_time a request may ask for, in s")
        ->envname("GITSTAR_MAX_BUDGET")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--max-evaluation-runs", options.maxEvaluationRuns,
                   "Most runs (seeds) one Evaluate call of the RGP trainer may ask for")
        ->envname("GITSTAR_MAX_EVALUATION_RUNS")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--max-message-bytes", options.maxMessageBytes,
                   "Largest request message accepted; larger ones get RESOURCE_EXHAUSTED")
        ->envname("GITSTAR_MAX_MESSAGE_BYTES")
        ->capture_default_str();
    app.add_option("--grace-period", options.gracePeriod,
                   "On SIGTERM/SIGINT, seconds running plans may keep planning before they are cancelled")
        ->envname("GITSTAR_GRACE_PERIOD")
        ->capture_default_str();
    app.add_option("--default-planner", options.defaultPlanner,
                   "Planner for requests that name none (default: gitstar, else eitstar, else rrtconnect)")
        ->envname("GITSTAR_DEFAULT_PLANNER");
    app.add_option("--log-level", options.logLevel, "trace, debug, info, warn, error or off")
        ->envname("GITSTAR_LOG_LEVEL")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
        ->capture_default_str();
    app.add_option("--tls-cert", options.security.tlsCert,
                   "PEM certificate chain: serve gRPC over TLS (with --tls-key)")
        ->envname("GITSTAR_TLS_CERT");
    app.add_option("--tls-key", options.security.tlsKey, "PEM private key of --tls-cert")->envname("GITSTAR_TLS_KEY");
    app.add_option("--tls-client-ca", options.security.tlsClientCa,
                   "PEM CA bundle: require client certificates signed by it (mutual TLS)")
        ->envname("GITSTAR_TLS_CLIENT_CA");
    app.add_option("--token-file", options.security.tokenFile,
                   "File holding a bearer token every call must send as 'authorization: Bearer <token>' "
                   "(grpc.health.v1.Health is exempt, for probes)")
        ->envname("GITSTAR_TOKEN_FILE");
    app.add_flag("--insecure", options.security.insecure,
                 "Allow plaintext gRPC on a non-loopback --listen address (logs a warning)")
        ->envname("GITSTAR_INSECURE");
    app.add_option("--health-listen", options.healthListen,
                   "Extra plaintext port serving only grpc.health.v1.Health, for Kubernetes grpc probes; may bind "
                   "any address (default: none)")
        ->envname("GITSTAR_HEALTH_LISTEN");
    app.add_option("--max-connection-age", options.maxConnectionAge,
                   "Seconds after which the server closes a client connection so clients rebalance onto new pods; "
                   "streams in flight get max-budget + 30 s to finish (0: never)")
        ->envname("GITSTAR_MAX_CONNECTION_AGE")
        ->capture_default_str();
#ifdef GITSTAR_HAVE_DDS
    gitstar::dds::MirrorFlags ddsFlags;
    gitstar::dds::addMirrorFlags(app, ddsFlags);
#endif
    app.add_flag_callback(
        "--version",
        []
        {
            std::cout << "gitstar-server " << gitstar::version() << "\n";
            throw CLI::Success();
        },
        "Print the version and exit");
    CLI11_PARSE(app, argc, argv);

    // Logs go to stderr; stdout carries only the "listening" line that scripts parse.
    spdlog::set_default_logger(spdlog::stderr_logger_mt("gitstar-server"));
    spdlog::set_level(spdlog::level::from_str(options.logLevel));
    spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %l %v");
    // OMPL's output handler is process-wide and its messages are unstructured; the server logs for it.
    ompl::msg::noOutputHandler();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    // Every transport mistake is reported before anything starts, with the flag to fix.
    ServerTransport transport;
    try
    {
        transport = makeServerTransport(options.security, options.listen);
    }
    catch (const std::exception &error)
    {
        spdlog::critical("{}", error.what());
        return 2;
    }
    for (const auto &warning : transport.warnings)
    {
        spdlog::warn("{}", warning);
    }

    // Signals are taken by sigwait() below; block them before any thread exists so none of them gets one.
    sigset_t stopSignals;
    sigemptyset(&stopSignals);
    sigaddset(&stopSignals, SIGTERM);
    sigaddset(&stopSignals, SIGINT);
    pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

    const unsigned int workers = options.workers != 0 ? options.workers : availableCpus();
    SceneCache cache(options.sceneCacheBytes);
    Metrics metrics([&cache] { return cache.statistics(); });
    metrics.setWorkers(workers);

    PlanRunner::UpdateObserver mirrorUpdates;
    PlanRunner::StartObserver mirrorStarts;
#ifdef GITSTAR_HAVE_DDS
    // Before anything else in the process creates a DDS participant (startMirror sets CYCLONEDDS_URI).
    std::unique_ptr<gitstar::dds::DdsMirror> mirror;
    std::unique_ptr<PlanMirrorBridge> mirrorBridge;
    try
    {
        mirror = gitstar::dds::startMirror(ddsFlags);
        if (mirror)
        {
            const gitstar::timing::JointLimitTable overrides = ddsFlags.jointLimitsFile.empty()
                                                                   ? gitstar::timing::JointLimitTable{}
                                                                   : readJointLimitOverrides(ddsFlags.jointLimitsFile);
            mirrorBridge = std::make_unique<PlanMirrorBridge>(
                *mirror, metrics, withOverrides(builtinRobotLimits(), overrides), overrides);
        }
    }
    catch (const std::exception &error)
    {
        spdlog::critical("cannot start the DDS mirror: {}", error.what());
        return 2;
    }
    if (mirrorBridge)
    {
        mirrorUpdates = [bridge = mirrorBridge.get()](const PlanJob &job, const gitstar::v1::PlanUpdate &update)
        { bridge->onUpdate(job, update); };
        mirrorStarts = [bridge = mirrorBridge.get()](const PlanJob &job) { bridge->onStart(job); };
        spdlog::info("dds mirror on domain {}", ddsFlags.options.domainId);
    }
#endif

    WorkerPool pool(
        workers, options.queueDepth,
        [&metrics, &mirrorUpdates, &mirrorStarts](unsigned int index)
        { return std::make_unique<PlanRunner>(index, metrics, mirrorUpdates, mirrorStarts); },
        [&metrics](std::size_t queued, std::size_t running)
        {
            metrics.setQueueDepth(static_cast<double>(queued));
            metrics.setInflight(static_cast<double>(running));
        });

    ServiceSettings settings;
    settings.limits.maxBudget = options.maxBudget;
    settings.defaultPlanner = options.defaultPlanner;
    settings.maxMessageBytes = options.maxMessageBytes;
    settings.maxEvaluationRuns = options.maxEvaluationRuns;
    PlanQueueObserver *queueObserver = nullptr;
#ifdef GITSTAR_HAVE_DDS
    queueObserver = mirrorBridge.get();
#endif
    PlanningService service(settings, pool, cache, metrics, queueObserver);

    std::unique_ptr<prometheus::Exposer> exposer;
    std::string metricsAddress = "off";
    if (options.metricsListen != "off")
    {
        try
        {
            exposer = std::make_unique<prometheus::Exposer>(options.metricsListen, 2);
        }
        catch (const std::exception &error)
        {
            spdlog::critical("cannot serve metrics on {}: {}", options.metricsListen, error.what());
            return 2;
        }
        for (const auto &collectable : metrics.collectables())
        {
            exposer->RegisterCollectable(collectable);
        }
        metricsAddress = withPort(options.metricsListen, exposer->GetListeningPorts().front());
    }

    grpc::EnableDefaultHealthCheckService(true);
    std::unique_ptr<grpc::Server> server;
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();
    grpc::ServerBuilder builder;
    try
    {
        applyMaxConnectionAge(builder, options.maxConnectionAge, options.maxBudget);
    }
    catch (const std::exception &error)
    {
        spdlog::critical("{}", error.what());
        return 2;
    }
    std::unique_ptr<HealthPort> healthPort;
    if (!options.healthListen.empty())
    {
        try
        {
            healthPort = std::make_unique<HealthPort>(options.healthListen);
        }
        catch (const std::exception &error)
        {
            spdlog::critical("{}", error.what());
            return 2;
        }
    }
    // The health port mirrors the main server, so probes on either see the same status.
    const auto setServing = [&](bool serving)
    {
        server->GetHealthCheckService()->SetServingStatus(serving);
        if (healthPort)
        {
            healthPort->setServing(serving);
        }
    };
    int port = 0;
    builder.AddListeningPort(options.listen, transport.credentials, &port);
    builder.SetMaxReceiveMessageSize(static_cast<int>(std::min<std::size_t>(options.maxMessageBytes, INT32_MAX)));
    builder.RegisterService(&service);
    server = builder.BuildAndStart();
    if (!server || port == 0)
    {
        spdlog::critical("cannot listen on {}", options.listen);
        return 2;
    }
    setServing(true);
    const std::string grpcAddress = withPort(options.listen, port);
    const std::string healthAddress = healthPort ? withPort(options.healthListen, healthPort->port()) : "off";

    // One parseable line for scripts and tests that start the server on port 0.
    std::printf("gitstar-server listening grpc=%s metrics=%s workers=%u health=%s\n", grpcAddress.c_str(),
                metricsAddress.c_str(), workers, healthAddress.c_str());
    std::fflush(stdout);
    spdlog::info(
        "start version={} grpc={} metrics={} workers={} queue_depth={} scene_cache_bytes={} max_budget={} "
        "default_planner={} transport={} token={} health={} max_connection_age={}",
        gitstar::version(), grpcAddress, metricsAddress, workers, options.queueDepth, options.sceneCacheBytes,
        options.maxBudget, defaultPlannerName(), transport.mode, transport.tokenRequired ? "required" : "off",
        healthAddress, options.maxConnectionAge);

    int signal = 0;
    sigwait(&stopSignals, &signal);
    spdlog::info("drain signal={} active_plans={} grace_period={}", signal, service.activeStreams(),
                 options.gracePeriod);

    // Drain: report NOT_SERVING and refuse new plans, let running plans use the grace period, then cancel
    // what is left (each still gets its FINAL update) and stop.
    setServing(false);
    service.beginDrain();
    if (!waitFor([&] { return service.activeStreams() == 0; }, std::chrono::duration<double>(options.gracePeriod)))
    {
        spdlog::info("drain cancelling active_plans={}", service.activeStreams());
        service.cancelAll(CancelReason::Shutdown);
        waitFor([&] { return service.activeStreams() == 0; }, std::chrono::seconds(5));
    }
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
    if (healthPort)
    {
        healthPort->shutdown();
    }
    pool.stop();
    spdlog::info("stopped");
    return 0;
}
