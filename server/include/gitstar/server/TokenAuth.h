#pragma once

#include <string>

#include <grpcpp/security/auth_metadata_processor.h>

namespace gitstar::server
{
    /** Requires "authorization: Bearer <token>" on every call except those to grpc.health.v1.Health, which
        Kubernetes and container probes call without credentials. gRPC runs it on the call's thread for each call;
        it only compares strings, so it is non-blocking. */
    class BearerTokenAuthProcessor : public grpc::AuthMetadataProcessor
    {
    public:
        explicit BearerTokenAuthProcessor(std::string token);

        bool IsBlocking() const override { return false; }

        grpc::Status Process(const InputMetadata &authMetadata, grpc::AuthContext *context,
                             OutputMetadata *consumedAuthMetadata, OutputMetadata *responseMetadata) override;

    private:
        std::string token_;
    };

    /** Compares in time that depends only on the lengths, so the answer time does not reveal a matching prefix. */
    bool constantTimeEquals(const std::string &a, const std::string &b);
}  // namespace gitstar::server
