#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "gitstar/dds/DdsEcho.h"
#include "gitstar/dds/DdsMirror.h"
#include "gitstar/dds/MirrorOptions.h"

namespace gitstar
{
    namespace dds
    {
        /** The server's DDS settings as its command line gives them. */
        struct MirrorFlags
        {
            /** --dds: mirror plans onto DDS at all. */
            bool enabled{false};
            /** --dds-config: a CYCLONEDDS_URI value (file:// URI or inline XML) to use instead of the
                environment's. */
            std::string cycloneConfig;
            /** --dds-loopback: keep DDS on 127.0.0.1 (loopbackConfig()); overrides --dds-config. */
            bool loopback{false};
            /** --dds-joint-limits: a MoveIt joint_limits.yaml whose entries override the robot model's limits
                (read by the server, which owns the robot models). */
            std::string jointLimitsFile;
            MirrorOptions options;
        };

        /** Adds --dds, --dds-domain, --dds-updates-topic, --dds-status-topic, --dds-trajectory-topic,
            --dds-no-trajectory, --dds-frame-id, --dds-config, --dds-loopback and --dds-joint-limits to app, writing
           into flags. */
        void addMirrorFlags(CLI::App &app, MirrorFlags &flags);

        /** nullptr when --dds is off; otherwise applies the Cyclone configuration (setting CYCLONEDDS_URI, so
            call it before anything else in the process creates a DDS participant) and starts the mirror.
            Throws DdsError or std::invalid_argument, with a message fit for the operator, when DDS cannot
            start. */
        std::unique_ptr<DdsMirror> startMirror(const MirrorFlags &flags);

        /** Adds dds-echo's options (--domain, --topic, --type, --count, --timeout, --format, --brief) to a
            command, e.g. the CLI's `dds-echo` subcommand; after parsing, run runDdsEcho(options, std::cout). */
        void addEchoOptions(CLI::App &command, EchoOptions &options);
    }  // namespace dds
}  // namespace gitstar
