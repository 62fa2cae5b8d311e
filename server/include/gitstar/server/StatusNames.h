#pragma once

#include <grpcpp/support/status.h>

namespace gitstar
{
    namespace server
    {
        /** The status code's name as our metrics and logs label it; codes the service never answers with are
            INTERNAL. */
        inline const char *statusCodeName(grpc::StatusCode code)
        {
            switch (code)
            {
                case grpc::StatusCode::OK:
                    return "OK";
                case grpc::StatusCode::CANCELLED:
                    return "CANCELLED";
                case grpc::StatusCode::INVALID_ARGUMENT:
                    return "INVALID_ARGUMENT";
                case grpc::StatusCode::DEADLINE_EXCEEDED:
                    return "DEADLINE_EXCEEDED";
                case grpc::StatusCode::NOT_FOUND:
                    return "NOT_FOUND";
                case grpc::StatusCode::FAILED_PRECONDITION:
                    return "FAILED_PRECONDITION";
                case grpc::StatusCode::RESOURCE_EXHAUSTED:
                    return "RESOURCE_EXHAUSTED";
                case grpc::StatusCode::UNAVAILABLE:
                    return "UNAVAILABLE";
                case grpc::StatusCode::UNIMPLEMENTED:
                    return "UNIMPLEMENTED";
                case grpc::StatusCode::UNAUTHENTICATED:
                    return "UNAUTHENTICATED";
                default:
                    return "INTERNAL";
            }
        }
    }  // namespace server
}  // namespace gitstar
