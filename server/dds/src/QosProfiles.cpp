#include "gitstar/dds/QosProfiles.h"

namespace gitstar
{
    namespace dds
    {
        namespace qos
        {
            Qos planUpdatesWriter(std::int32_t depth, std::chrono::nanoseconds maxBlocking)
            {
                Qos q;
                q.reliable(maxBlocking).volatileDurability().keepLast(depth).autodispose(false);
                return q;
            }

            Qos planUpdatesReader(std::int32_t depth)
            {
                Qos q;
                q.reliable(std::chrono::milliseconds(100)).volatileDurability().keepLast(depth);
                return q;
            }

            Qos planStatusWriter(std::chrono::nanoseconds maxBlocking)
            {
                Qos q;
                q.reliable(maxBlocking).transientLocal(1).keepLast(1).autodispose(false);
                return q;
            }

            Qos planStatusReader()
            {
                Qos q;
                q.reliable(std::chrono::milliseconds(100)).transientLocal(1).keepLast(1);
                return q;
            }

            Qos rosTrajectoryWriter(std::chrono::nanoseconds maxBlocking)
            {
                Qos q;
                q.reliable(maxBlocking).volatileDurability().keepLast(1).autodispose(false).xcdr1();
                return q;
            }

            Qos rosTrajectoryReader()
            {
                Qos q;
                q.reliable(std::chrono::milliseconds(100)).volatileDurability().keepLast(1).xcdr1();
                return q;
            }
        }  // namespace qos
    }      // namespace dds
}  // namespace gitstar
