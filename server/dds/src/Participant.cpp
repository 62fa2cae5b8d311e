#include "gitstar/dds/Participant.h"

#include <string>

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        Participant::Participant(std::uint32_t domainId)
            : Entity(throwIfError(dds_create_participant(domainId, nullptr, nullptr),
                                  "create participant on domain " + std::to_string(domainId))),
              domainId_(domainId)
        {
        }
    }  // namespace dds
}  // namespace gitstar
