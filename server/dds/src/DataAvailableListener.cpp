#include "gitstar/dds/DataAvailableListener.h"

#include <utility>

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        DataAvailableListener::DataAvailableListener(Callback callback)
            : callback_(std::move(callback)), listener_(dds_create_listener(this))
        {
            if (listener_ == nullptr)
            {
                throwIfError(DDS_RETCODE_OUT_OF_RESOURCES, "create listener");
            }
            dds_lset_data_available(listener_, &DataAvailableListener::onDataAvailable);
        }

        DataAvailableListener::~DataAvailableListener()
        {
            dds_delete_listener(listener_);
        }

        void DataAvailableListener::onDataAvailable(dds_entity_t reader, void *self)
        {
            static_cast<DataAvailableListener *>(self)->callback_(reader);
        }
    }  // namespace dds
}  // namespace gitstar
