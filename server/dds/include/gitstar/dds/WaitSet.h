#pragma once

#include <chrono>

#include "gitstar/dds/Entity.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/Reader.h"

namespace gitstar
{
    namespace dds
    {
        /** Blocks a thread until a reader has data (or the wait is triggered from another thread). */
        class WaitSet : public Entity
        {
        public:
            /** Throws DdsError. */
            explicit WaitSet(const Participant &participant);

            /** Wakes when reader holds any sample; the condition is owned by this wait set. */
            void attachDataAvailable(const Reader &reader);

            /** Waits up to timeout; returns the number of triggered conditions (0 on timeout). Throws DdsError. */
            int wait(std::chrono::nanoseconds timeout) const;

            /** Makes a concurrent or the next wait() return at once, e.g. from a signal-watching thread. */
            void trigger() const noexcept;

        private:
            Entity condition_;
        };
    }  // namespace dds
}  // namespace gitstar
