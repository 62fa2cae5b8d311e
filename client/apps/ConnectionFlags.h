#pragma once
// The CLI's transport-security flags, shared by every subcommand.

#include <CLI/CLI.hpp>

#include "gitstar/client/ConnectionOptions.h"

namespace gitstar::cli
{
    /** Adds --tls-ca, --tls-cert, --tls-key, --token-file and --tls-server-name (with GITSTAR_* environment
        equivalents) to app; they are accepted before or after the subcommand. */
    void addConnectionFlags(CLI::App &app, ConnectionOptions &options);
}  // namespace gitstar::cli
