#include "DdsEchoCommand.h"

#include <iostream>
#include <memory>

#include "gitstar/dds/CommandLine.h"

namespace gitstar
{
    namespace cli
    {
        void addDdsEchoCommand(CLI::App &app)
        {
            // CLI11 binds options by reference: the callback owns them, and the app owns the callback.
            auto options = std::make_shared<dds::EchoOptions>();
            CLI::App *command = app.add_subcommand(
                "dds-echo",
                "Print what the server mirrors on a DDS topic (plan updates, status, ROS 2 trajectories); Cyclone is "
                "configured by CYCLONEDDS_URI as for the server");
            dds::addEchoOptions(*command, *options);
            command->callback([options]
                              { throw CLI::RuntimeError(dds::runDdsEchoUntilInterrupted(*options, std::cout)); });
        }
    }  // namespace cli
}  // namespace gitstar
