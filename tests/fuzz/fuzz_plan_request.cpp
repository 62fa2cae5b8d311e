// libFuzzer target: arbitrary bytes as a serialised PlanRequest through the server's validation entry point
// (validatePlanRequest, then the joint-name mapping a resolved request goes through). Built by
// run_plan_request_fuzz.sh; validation must never crash, hang or throw on any input.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <google/protobuf/stubs/logging.h>

#include "gitstar/server/Validation.h"

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    // Invalid UTF-8 in string fields is logged by protobuf at every parse; that is noise, not a finding.
    google::protobuf::SetLogHandler(nullptr);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    gitstar::v1::PlanRequest request;
    if (!request.ParseFromArray(data, static_cast<int>(size)))
    {
        return 0;
    }
    gitstar::server::RequestLimits limits;
    limits.maxBudget = 30.0;
    const grpc::Status status = gitstar::server::validatePlanRequest(request, limits);
    if (!status.ok())
    {
        // A refusal must name a field: "field: what".
        if (status.error_message().find(": ") == std::string::npos)
        {
            __builtin_trap();
        }
        return 0;
    }
    // A valid request is mapped onto a robot's joints, as the service does after looking the robot up.
    const std::vector<std::string> joints{"x", "y", "z"};
    std::vector<double> positions;
    (void)gitstar::server::mapJointState(request.start_state(), joints, "start_state", positions);
    for (int i = 0; i < request.goals_size(); ++i)
    {
        const auto &goal = request.goals(i);
        (void)gitstar::server::mapJointState(
            goal.has_joint_region() ? goal.joint_region().center() : goal.joint_configuration(), joints, "goal",
            positions);
    }
    return 0;
}
