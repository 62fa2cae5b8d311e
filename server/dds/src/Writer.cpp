#include "gitstar/dds/Writer.h"

#include <thread>

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        Writer::Writer(const Participant &participant, const Topic &topic, const Qos &qos)
            : Entity(throwIfError(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr),
                                  "create writer on '" + topic.name() + "'"))
        {
        }

        dds_return_t Writer::write(const void *sample) const noexcept
        {
            return dds_write(handle(), sample);
        }

        dds_return_t Writer::unregisterInstance(const void *keySample) const noexcept
        {
            return dds_unregister_instance(handle(), keySample);
        }

        std::int32_t Writer::matchedReaders() const noexcept
        {
            dds_publication_matched_status_t status;
            const dds_return_t rc = dds_get_publication_matched_status(handle(), &status);
            return rc < 0 ? rc : static_cast<std::int32_t>(status.current_count);
        }

        bool Writer::waitForReaders(std::uint32_t count, std::chrono::milliseconds timeout) const
        {
            const auto deadline = std::chrono::steady_clock::now() + timeout;
            while (true)
            {
                const std::int32_t matched = matchedReaders();
                if (matched >= 0 && static_cast<std::uint32_t>(matched) >= count)
                {
                    return true;
                }
                if (std::chrono::steady_clock::now() >= deadline)
                {
                    return false;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        }
    }  // namespace dds
}  // namespace gitstar
