#pragma once

#include <chrono>
#include <cstdint>

#include <dds/dds.h>

namespace gitstar
{
    namespace dds
    {
        /** Owns a dds_qos_t. Setters return *this so that a profile reads as one expression. Entities copy the
            QoS when they are created, so a Qos may be destroyed right after use. */
        class Qos
        {
        public:
            Qos();
            ~Qos();
            Qos(const Qos &other);
            Qos &operator=(const Qos &other);
            Qos(Qos &&other) noexcept;
            Qos &operator=(Qos &&other) noexcept;

            /** Reliable delivery; a writer blocks at most maxBlocking when its history is full of unacknowledged
                samples, then dds_write fails with a timeout. */
            Qos &reliable(std::chrono::nanoseconds maxBlocking);
            Qos &bestEffort();
            Qos &volatileDurability();
            /** Late-joining TRANSIENT_LOCAL readers receive the writer's retained history. The durability-service
                history is set to KEEP_LAST depth too, because Cyclone retains samples for late joiners according
                to it. */
            Qos &transientLocal(std::int32_t depth);
            Qos &keepLast(std::int32_t depth);
            Qos &keepAll();
            /** Whether unregistering an instance also disposes it. ROS 2 writers use false. */
            Qos &autodispose(bool enabled);
            /** Plain CDR (XCDR1), the only encoding ROS 2's rmw_cyclonedds_cpp speaks. */
            Qos &xcdr1();

            const dds_qos_t *get() const noexcept { return qos_; }

        private:
            dds_qos_t *qos_;
        };
    }  // namespace dds
}  // namespace gitstar
