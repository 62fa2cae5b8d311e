// gitstar-dds-echo: prints what arrives on a gitstar DDS topic. The same subscriber backs `gitstar dds-echo`;
// this stand-alone binary lets tests run it as a separate process.
#include <csignal>
#include <iostream>

#include <CLI/CLI.hpp>

#include "gitstar/dds/DdsEcho.h"

namespace
{
    // A signal handler may only touch lock-free atomics; the echo loop polls this one.
    std::atomic<bool> stopRequested{false};

    void requestStop(int)
    {
        stopRequested.store(true);
    }
}  // namespace

int main(int argc, char **argv)
{
    gitstar::dds::EchoOptions options;
    std::string format = "text";
    CLI::App app{
        "Print the samples published on a gitstar DDS topic (plan updates, plan status or the ROS 2 "
        "joint trajectory). Configure Cyclone with CYCLONEDDS_URI as for the server."};
    app.add_option("--domain", options.domainId, "DDS domain id")->capture_default_str();
    app.add_option("--topic", options.topic,
                   "topic name: gitstar/plan_updates, gitstar/plan_status or rt/gitstar/joint_trajectory")
        ->capture_default_str();
    app.add_option("--type", options.type, "update, status or trajectory (default: inferred from the topic)")
        ->check(CLI::IsMember({"update", "status", "trajectory"}));
    app.add_option("--count", options.count, "exit after N samples (0: run until interrupted)")->capture_default_str();
    app.add_option("--timeout", options.timeoutSeconds, "give up after S seconds (0: never); exit code 2")
        ->capture_default_str();
    app.add_option("--format", format, "text or json (one object per line)")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    app.add_flag("--brief", options.brief, "text format: leave out waypoints and points");
    CLI11_PARSE(app, argc, argv);
    options.json = format == "json";

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    options.stop = &stopRequested;
    return gitstar::dds::runDdsEcho(options, std::cout);
}
