#pragma once

#include <string>

namespace gitstar
{
    namespace dds
    {
        /** A CYCLONEDDS_URI value that keeps Cyclone on 127.0.0.1: no multicast, a unicast peer on loopback,
            and automatic participant indices up to maxParticipants per host (Cyclone's default of 9 makes the
            tenth process fail with "Failed to find a free participant index"). */
        std::string loopbackConfig(int maxParticipants = 100);
    }  // namespace dds
}  // namespace gitstar
