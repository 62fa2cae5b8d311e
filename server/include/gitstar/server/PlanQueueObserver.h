#pragma once

#include "gitstar/server/PlanSession.h"

namespace gitstar
{
    namespace server
    {
        /** Sees a plan enter the worker queue and, when it never reaches a worker, leave it again; for mirrors
            that report plan state (the DDS plan_status topic). The PlanRunner's start observer sees the rest.
            Called on gRPC threads with the session's state reports locked (PlanSession::lockStateReports), so a
            worker cannot report the plan's start in between; must not block for long and must not throw. */
        class PlanQueueObserver
        {
        public:
            virtual ~PlanQueueObserver() = default;

            /** The plan is in the queue; no worker has reported its start yet. */
            virtual void onQueued(const PlanJob &job) noexcept = 0;

            /** The plan was taken back out of the queue (the client cancelled or its deadline passed) and will
                never run, so it gets no FINAL update. */
            virtual void onWithdrawn(const PlanJob &job) noexcept = 0;
        };
    }  // namespace server
}  // namespace gitstar
