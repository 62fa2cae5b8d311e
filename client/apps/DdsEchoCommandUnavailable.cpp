// `gitstar dds-echo` in a build without the DDS library (no Cyclone DDS): the command exists, takes any
// arguments, and explains why it cannot run, rather than being an unknown subcommand.
#include <iostream>

#include "DdsEchoCommand.h"

namespace gitstar
{
    namespace cli
    {
        void addDdsEchoCommand(CLI::App &app)
        {
            CLI::App *command =
                app.add_subcommand("dds-echo", "Print what the server mirrors on DDS (not available in this build)");
            command->allow_extras();
            command->callback(
                []
                {
                    std::cerr << "error: this gitstar was built without DDS; use gitstar-dds-echo, or rebuild with "
                                 "cyclonedds-dev installed\n";
                    throw CLI::RuntimeError(1);
                });
        }
    }  // namespace cli
}  // namespace gitstar
