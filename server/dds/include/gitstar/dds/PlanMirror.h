#pragma once

#include <cstdint>
#include <string>

#include "gitstar/dds/UpdateRecord.h"

namespace gitstar
{
    namespace dds
    {
        /** Where the server sends each plan's updates and status to be mirrored. DdsMirror is the real one; the
            interface exists so that the server's handling of run-time failures (log, count, carry on) can be
            tested with a mirror that fails on demand. */
        class PlanMirror
        {
        public:
            virtual ~PlanMirror() = default;

            /** Publishes one update, and its trajectory when one is due. Never throws; returns how many samples
                could not be written (0 when all went out). */
            virtual std::uint32_t publish(const UpdateRecord &update) noexcept = 0;

            /** Publishes the latest state of a plan. Never throws; returns the number of failed samples. */
            virtual std::uint32_t publishStatus(const StatusRecord &status) noexcept = 0;

            /** Text of the most recent failure, empty if none. */
            virtual std::string lastError() const = 0;
        };
    }  // namespace dds
}  // namespace gitstar
