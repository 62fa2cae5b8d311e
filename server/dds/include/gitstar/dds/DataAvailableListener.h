#pragma once

#include <functional>

#include <dds/dds.h>

namespace gitstar
{
    namespace dds
    {
        /** Runs a function on Cyclone's own receive thread as soon as a reader has new data, instead of waking a
            thread of ours through a wait set: one thread wake-up less per sample. (A writer in the same process
            delivers on its own thread, so there the function runs on the writer's thread.) The function gets the
           reader's handle (LoanedSamples::take works on it) and must be quick and must not throw; it may run before the
            Reader constructor has returned, which is why it gets the handle rather than the Reader.
            Give it to a Reader at construction; it must outlive that reader (declare it first). Neither copyable
            nor movable: Cyclone holds its address. */
        class DataAvailableListener
        {
        public:
            using Callback = std::function<void(dds_entity_t reader)>;

            /** Throws DdsError when Cyclone cannot create the listener. */
            explicit DataAvailableListener(Callback callback);
            ~DataAvailableListener();
            DataAvailableListener(const DataAvailableListener &) = delete;
            DataAvailableListener &operator=(const DataAvailableListener &) = delete;

            /** For dds_create_reader, which copies it. */
            const dds_listener_t *get() const noexcept { return listener_; }

        private:
            static void onDataAvailable(dds_entity_t reader, void *self);

            Callback callback_;
            dds_listener_t *listener_;
        };
    }  // namespace dds
}  // namespace gitstar
