#pragma once

#include <CLI/CLI.hpp>

namespace gitstar
{
    namespace cli
    {
        /** Adds the CLI's `dds-echo` subcommand: a DDS subscriber that prints what the server mirrors (plan
            updates, status or ROS 2 trajectories, see docs/dds.md). The subcommand runs as soon as parsing
            chose it and ends parsing with CLI::RuntimeError(exit code), which CLI11_PARSE turns into main's
            return value (0 done, 1 DDS failed, 2 timed out) without printing anything. In a build without the
            DDS library the subcommand still exists and explains why it cannot run. */
        void addDdsEchoCommand(CLI::App &app);
    }  // namespace cli
}  // namespace gitstar
