#include "gitstar/dds/LoopbackConfig.h"

namespace gitstar
{
    namespace dds
    {
        std::string loopbackConfig(int maxParticipants)
        {
            return "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
                   "<AllowMulticast>false</AllowMulticast></General>"
                   "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" +
                   std::to_string(maxParticipants) +
                   "</MaxAutoParticipantIndex><Peers><Peer Address=\"127.0.0.1\"/></Peers></Discovery>";
        }
    }  // namespace dds
}  // namespace gitstar
