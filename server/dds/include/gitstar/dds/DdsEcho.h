#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

namespace gitstar
{
    namespace dds
    {
        /** What `gitstar dds-echo` subscribes to and how it prints. */
        struct EchoOptions
        {
            std::uint32_t domainId{0};
            std::string topic{"gitstar/plan_updates"};
            /** "update", "status" or "trajectory"; empty infers it from the topic: names starting with "rt/"
                carry trajectories, names ending in "status" carry status, anything else updates. */
            std::string type;
            /** Stop after this many samples; 0 means run until stopped. */
            std::uint64_t count{0};
            /** Give up after this many seconds without reaching count; 0 means no limit. */
            double timeoutSeconds{0.0};
            /** One JSON object per line instead of text. */
            bool json{false};
            /** Print only the numbers and names, not the waypoints or trajectory points (text format only). */
            bool brief{false};
            /** Take and print each sample on Cyclone's receive thread from a DDS listener (on_data_available)
                instead of waking the echo's own thread through a wait set: one thread wake-up less per sample,
                so received_ns is stamped sooner. */
            bool listener{false};
            /** When set, checked about every 100 ms; true stops the echo (e.g. set from a SIGINT handler). */
            const std::atomic<bool> *stop{nullptr};
        };

        /** Subscribes as options say and prints every sample that arrives to out, one per line. Uses the QoS a
            controller would: plan updates RELIABLE VOLATILE (deep history), status RELIABLE TRANSIENT_LOCAL
            KEEP_LAST 1 (so the latest state of each plan arrives even when the echo starts late), trajectories
            RELIABLE VOLATILE KEEP_LAST 1 with the ROS 2 type name. Returns 0 when count samples arrived or it
            was stopped, 2 on timeout, 1 when DDS fails (the reason goes to std::cerr). Once a writer has
            matched, it says so on std::cerr ("dds-echo: matched 1 writer(s) on <topic>"): a VOLATILE reader
            receives only what is written after that. */
        int runDdsEcho(const EchoOptions &options, std::ostream &out);

        /** runDdsEcho for a command-line tool: SIGINT and SIGTERM stop it cleanly (exit 0), replacing any
            options.stop. Used by gitstar-dds-echo and `gitstar dds-echo` alike. */
        int runDdsEchoUntilInterrupted(EchoOptions options, std::ostream &out);
    }  // namespace dds
}  // namespace gitstar
