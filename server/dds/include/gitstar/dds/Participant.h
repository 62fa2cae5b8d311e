#pragma once

#include <cstdint>

#include "gitstar/dds/Entity.h"

namespace gitstar
{
    namespace dds
    {
        /** A domain participant: the root of every other entity. Cyclone reads CYCLONEDDS_URI when the first
            participant of a domain is created in the process, so set the environment before constructing one. */
        class Participant : public Entity
        {
        public:
            /** Throws DdsError (e.g. for a domain id Cyclone cannot map to ports, or a bad configuration). */
            explicit Participant(std::uint32_t domainId);

            std::uint32_t domainId() const noexcept { return domainId_; }

        private:
            std::uint32_t domainId_;
        };
    }  // namespace dds
}  // namespace gitstar
