#include "gitstar/dds/CommandLine.h"

#include <cstdlib>

#include "gitstar/dds/LoopbackConfig.h"

namespace gitstar
{
    namespace dds
    {
        void addMirrorFlags(CLI::App &app, MirrorFlags &flags)
        {
            MirrorOptions &o = flags.options;
            app.add_flag("--dds,!--no-dds", flags.enabled, "mirror plans onto DDS topics (Cyclone DDS)")
                ->capture_default_str();
            app.add_option("--dds-domain", o.domainId, "DDS domain id (ROS_DOMAIN_ID of the controllers), 0..230")
                ->check(CLI::Range(0u, 230u))
                ->capture_default_str();
            app.add_option("--dds-updates-topic", o.planUpdatesTopic, "topic of every IMPROVED and FINAL update")
                ->capture_default_str();
            app.add_option("--dds-status-topic", o.planStatusTopic, "TRANSIENT_LOCAL topic of each plan's status")
                ->capture_default_str();
            app.add_option("--dds-trajectory-topic", o.trajectoryTopic,
                           "DDS name of the ROS 2 JointTrajectory topic ('rt' + ROS topic name)")
                ->capture_default_str();
            app.add_flag("--dds-no-trajectory{false}", o.publishTrajectories, "do not publish timed trajectories");
            app.add_option("--dds-frame-id", o.frameId, "header.frame_id of published trajectories");
            app.add_option("--dds-config", flags.cycloneConfig,
                           "Cyclone configuration (file:// URI or XML), instead of $CYCLONEDDS_URI");
            app.add_flag("--dds-loopback", flags.loopback, "keep DDS traffic on 127.0.0.1 (no multicast)");
            app.add_option("--dds-joint-limits", flags.jointLimitsFile,
                           "MoveIt joint_limits.yaml overriding the robot's velocity/acceleration limits")
                ->check(CLI::ExistingFile);
        }

        std::unique_ptr<DdsMirror> startMirror(const MirrorFlags &flags)
        {
            if (!flags.enabled)
            {
                return nullptr;
            }
            // Cyclone reads the variable when the first participant of a domain is created.
            if (flags.loopback)
            {
                setenv("CYCLONEDDS_URI", loopbackConfig().c_str(), 1);
            }
            else if (!flags.cycloneConfig.empty())
            {
                setenv("CYCLONEDDS_URI", flags.cycloneConfig.c_str(), 1);
            }
            return std::make_unique<DdsMirror>(flags.options);
        }

        void addEchoOptions(CLI::App &command, EchoOptions &options)
        {
            command.add_option("--domain", options.domainId, "DDS domain id")->capture_default_str();
            command
                .add_option("--topic", options.topic,
                            "gitstar/plan_updates, gitstar/plan_status or rt/gitstar/joint_trajectory")
                ->capture_default_str();
            command.add_option("--type", options.type, "update, status or trajectory (default: from the topic)")
                ->check(CLI::IsMember({"update", "status", "trajectory"}));
            command.add_option("--count", options.count, "exit after N samples (0: until interrupted)")
                ->capture_default_str();
            command.add_option("--timeout", options.timeoutSeconds, "give up after S seconds (0: never); exit 2")
                ->capture_default_str();
            command
                .add_option_function<std::string>(
                    "--format", [&options](const std::string &format) { options.json = format == "json"; },
                    "text or json (one object per line)")
                ->check(CLI::IsMember({"text", "json"}));
            command.add_flag("--brief", options.brief, "text format: leave out waypoints and points");
            command.add_flag("--listener", options.listener,
                             "take samples on Cyclone's receive thread (DDS listener) instead of waking a thread "
                             "through a wait set: one wake-up less per sample");
        }
    }  // namespace dds
}  // namespace gitstar
