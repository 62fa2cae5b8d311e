// gitstar-dds-echo: prints what arrives on a gitstar DDS topic. The same subscriber backs `gitstar dds-echo`;
// this stand-alone binary lets tests run it as a separate process.
#include <atomic>
#include <csignal>
#include <iostream>

#include "gitstar/dds/CommandLine.h"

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
    CLI::App app{
        "Print the samples published on a gitstar DDS topic (plan updates, plan status or the ROS 2 "
        "joint trajectory). Configure Cyclone with CYCLONEDDS_URI as for the server."};
    gitstar::dds::addEchoOptions(app, options);
    CLI11_PARSE(app, argc, argv);

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    options.stop = &stopRequested;
    return gitstar::dds::runDdsEcho(options, std::cout);
}
