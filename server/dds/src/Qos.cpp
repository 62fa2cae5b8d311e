#include "gitstar/dds/Qos.h"

#include <new>
#include <utility>

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            dds_qos_t *createQos()
            {
                dds_qos_t *qos = dds_create_qos();
                if (qos == nullptr)
                {
                    throw std::bad_alloc();
                }
                return qos;
            }
        }  // namespace

        Qos::Qos() : qos_(createQos()) {}

        Qos::~Qos()
        {
            if (qos_ != nullptr)
            {
                dds_delete_qos(qos_);
            }
        }

        Qos::Qos(const Qos &other) : qos_(createQos())
        {
            dds_copy_qos(qos_, other.qos_);
        }

        Qos &Qos::operator=(const Qos &other)
        {
            if (this != &other)
            {
                Qos copy(other);
                std::swap(qos_, copy.qos_);
            }
            return *this;
        }

        Qos::Qos(Qos &&other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

        Qos &Qos::operator=(Qos &&other) noexcept
        {
            std::swap(qos_, other.qos_);
            return *this;
        }

        Qos &Qos::reliable(std::chrono::nanoseconds maxBlocking)
        {
            dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, static_cast<dds_duration_t>(maxBlocking.count()));
            return *this;
        }

        Qos &Qos::bestEffort()
        {
            dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
            return *this;
        }

        Qos &Qos::volatileDurability()
        {
            dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
            return *this;
        }

        Qos &Qos::transientLocal(std::int32_t depth)
        {
            dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
            dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                        DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
            return *this;
        }

        Qos &Qos::keepLast(std::int32_t depth)
        {
            dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
            return *this;
        }

        Qos &Qos::keepAll()
        {
            dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
            return *this;
        }

        Qos &Qos::autodispose(bool enabled)
        {
            dds_qset_writer_data_lifecycle(qos_, enabled);
            return *this;
        }

        Qos &Qos::xcdr1()
        {
            const dds_data_representation_id_t representation = DDS_DATA_REPRESENTATION_XCDR1;
            dds_qset_data_representation(qos_, 1, &representation);
            return *this;
        }
    }  // namespace dds
}  // namespace gitstar
