#include "gitstar/dds/UpdateRecord.h"

namespace gitstar
{
    namespace dds
    {
        const char *toString(UpdateKind kind)
        {
            return kind == UpdateKind::Final ? "FINAL" : "IMPROVED";
        }

        const char *toString(PlanState state)
        {
            switch (state)
            {
                case PlanState::Queued:
                    return "QUEUED";
                case PlanState::Running:
                    return "RUNNING";
                case PlanState::Succeeded:
                    return "SUCCEEDED";
                case PlanState::Failed:
                    return "FAILED";
                case PlanState::Cancelled:
                    return "CANCELLED";
            }
            return "UNKNOWN";
        }
    }  // namespace dds
}  // namespace gitstar
