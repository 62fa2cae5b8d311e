#include "gitstar/planner/rgp/Evaluation.h"

#include <stdexcept>

namespace gitstar
{
    namespace rgp
    {
        const char *statusName(EvaluationStatus status)
        {
            switch (status)
            {
                case EvaluationStatus::Complete:
                    return "complete";
                case EvaluationStatus::StoppedEarly:
                    return "stopped_early";
                case EvaluationStatus::Failed:
                    return "failed";
            }
            return "unknown";
        }

        EvaluationStatus statusFromName(const std::string &name)
        {
            for (const EvaluationStatus status :
                 {EvaluationStatus::Complete, EvaluationStatus::StoppedEarly, EvaluationStatus::Failed})
            {
                if (name == statusName(status))
                {
                    return status;
                }
            }
            throw std::invalid_argument("unknown evaluation status '" + name + "'");
        }
    }  // namespace rgp
}  // namespace gitstar
