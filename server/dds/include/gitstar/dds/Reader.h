#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gitstar/dds/DataAvailableListener.h"
#include "gitstar/dds/Entity.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/Qos.h"
#include "gitstar/dds/Topic.h"

namespace gitstar
{
    namespace dds
    {
        /** Samples loaned by Cyclone from a take; the loan is returned on destruction. Entries whose info has
            valid_data == false are instance state changes (dispose, unregister) without data. */
        class LoanedSamples
        {
        public:
            LoanedSamples(dds_entity_t reader, std::size_t capacity);
            ~LoanedSamples();
            LoanedSamples(const LoanedSamples &) = delete;
            LoanedSamples &operator=(const LoanedSamples &) = delete;
            LoanedSamples(LoanedSamples &&other) noexcept;
            LoanedSamples &operator=(LoanedSamples &&) = delete;

            std::size_t size() const noexcept { return count_; }

            /** Sample i cast to the topic's C type. */
            template <typename T>
            const T &sample(std::size_t i) const
            {
                return *static_cast<const T *>(samples_[i]);
            }

            const dds_sample_info_t &info(std::size_t i) const { return infos_[i]; }

            /** Takes up to maxSamples samples from the reader with this handle without waiting; for listeners,
                which get a handle. Throws DdsError when Cyclone fails. */
            static LoanedSamples take(dds_entity_t reader, std::size_t maxSamples = 64);

        private:
            dds_entity_t reader_;
            std::vector<void *> samples_;
            std::vector<dds_sample_info_t> infos_;
            std::size_t count_{0};
        };

        /** A data reader. */
        class Reader : public Entity
        {
        public:
            /** Throws DdsError. */
            Reader(const Participant &participant, const Topic &topic, const Qos &qos);

            /** A reader whose new data calls listener on Cyclone's receive thread. listener must outlive it.
                Throws DdsError. */
            Reader(const Participant &participant, const Topic &topic, const Qos &qos,
                   const DataAvailableListener &listener);

            /** Takes up to maxSamples samples without waiting. Throws DdsError when Cyclone fails. */
            LoanedSamples take(std::size_t maxSamples = 64) const;

            /** Number of writers currently matched, or a negative Cyclone code. */
            std::int32_t matchedWriters() const noexcept;
        };
    }  // namespace dds
}  // namespace gitstar
