#include "gitstar/dds/Reader.h"

#include <utility>

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        LoanedSamples::LoanedSamples(dds_entity_t reader, std::size_t capacity)
            : reader_(reader), samples_(capacity, nullptr), infos_(capacity)
        {
        }

        LoanedSamples::~LoanedSamples()
        {
            if (count_ > 0)
            {
                (void)dds_return_loan(reader_, samples_.data(), static_cast<int32_t>(count_));
            }
        }

        LoanedSamples::LoanedSamples(LoanedSamples &&other) noexcept
            : reader_(other.reader_),
              samples_(std::move(other.samples_)),
              infos_(std::move(other.infos_)),
              count_(std::exchange(other.count_, 0))
        {
        }

        Reader::Reader(const Participant &participant, const Topic &topic, const Qos &qos)
            : Entity(throwIfError(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                                  "create reader on '" + topic.name() + "'"))
        {
        }

        Reader::Reader(const Participant &participant, const Topic &topic, const Qos &qos,
                       const DataAvailableListener &listener)
            : Entity(throwIfError(dds_create_reader(participant.handle(), topic.handle(), qos.get(), listener.get()),
                                  "create reader on '" + topic.name() + "'"))
        {
        }

        LoanedSamples LoanedSamples::take(dds_entity_t reader, std::size_t maxSamples)
        {
            LoanedSamples loaned(reader, maxSamples);
            // Null pointers ask Cyclone to loan its own buffers.
            const dds_return_t n = dds_take(reader, loaned.samples_.data(), loaned.infos_.data(), maxSamples,
                                            static_cast<uint32_t>(maxSamples));
            throwIfError(n, "take");
            loaned.count_ = static_cast<std::size_t>(n);
            return loaned;
        }

        LoanedSamples Reader::take(std::size_t maxSamples) const
        {
            return LoanedSamples::take(handle(), maxSamples);
        }

        std::int32_t Reader::matchedWriters() const noexcept
        {
            dds_subscription_matched_status_t status;
            const dds_return_t rc = dds_get_subscription_matched_status(handle(), &status);
            return rc < 0 ? rc : static_cast<std::int32_t>(status.current_count);
        }
    }  // namespace dds
}  // namespace gitstar
