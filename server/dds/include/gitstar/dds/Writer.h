#pragma once

#include <chrono>
#include <cstdint>

#include "gitstar/dds/Entity.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/Qos.h"
#include "gitstar/dds/Topic.h"

namespace gitstar
{
    namespace dds
    {
        /** A data writer. Cyclone serialises each sample during write(), so the sample's buffers only need to
            live for the duration of the call. */
        class Writer : public Entity
        {
        public:
            /** Throws DdsError. */
            Writer(const Participant &participant, const Topic &topic, const Qos &qos);

            /** Publishes one sample of the topic's type; returns Cyclone's code (0 on success) rather than
                throwing, because run-time failures are counted by callers, not propagated. */
            dds_return_t write(const void *sample) const noexcept;

            /** Ends this writer's registration of the instance whose key fields sample carries. */
            dds_return_t unregisterInstance(const void *keySample) const noexcept;

            /** Number of readers currently matched, or a negative Cyclone code. */
            std::int32_t matchedReaders() const noexcept;

            /** Polls until at least count readers are matched or the timeout passes; true if they are. */
            bool waitForReaders(std::uint32_t count, std::chrono::milliseconds timeout) const;
        };
    }  // namespace dds
}  // namespace gitstar
