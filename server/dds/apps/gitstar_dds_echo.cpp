// gitstar-dds-echo: prints what arrives on a gitstar DDS topic. It is the same subscriber as `gitstar dds-echo`
// (both are thin front ends of runDdsEcho), kept as a binary of its own for hosts that have no gRPC client.
#include <iostream>

#include "gitstar/dds/CommandLine.h"

int main(int argc, char **argv)
{
    gitstar::dds::EchoOptions options;
    CLI::App app{
        "Print the samples published on a gitstar DDS topic (plan updates, plan status or the ROS 2 "
        "joint trajectory). Configure Cyclone with CYCLONEDDS_URI as for the server."};
    gitstar::dds::addEchoOptions(app, options);
    CLI11_PARSE(app, argc, argv);
    return gitstar::dds::runDdsEchoUntilInterrupted(options, std::cout);
}
