#include "gitstar/dds/WaitSet.h"

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        WaitSet::WaitSet(const Participant &participant)
            : Entity(throwIfError(dds_create_waitset(participant.handle()), "create waitset"))
        {
        }

        void WaitSet::attachDataAvailable(const Reader &reader)
        {
            condition_ =
                Entity(throwIfError(dds_create_readcondition(reader.handle(), DDS_ANY_STATE), "create read condition"));
            throwIfError(dds_waitset_attach(handle(), condition_.handle(), 0), "attach read condition");
        }

        int WaitSet::wait(std::chrono::nanoseconds timeout) const
        {
            return throwIfError(dds_waitset_wait(handle(), nullptr, 0, static_cast<dds_duration_t>(timeout.count())),
                                "wait for data");
        }

        void WaitSet::trigger() const noexcept
        {
            (void)dds_waitset_set_trigger(handle(), true);
        }
    }  // namespace dds
}  // namespace gitstar
