#include "gitstar/server/TokenAuth.h"

#include <array>

#include <openssl/crypto.h>
#include <openssl/sha.h>

namespace gitstar::server
{
    namespace
    {
        constexpr char healthServicePrefix[] = "/grpc.health.v1.Health/";
        constexpr char bearerPrefix[] = "Bearer ";

        std::array<unsigned char, SHA256_DIGEST_LENGTH> digestOf(const std::string &text)
        {
            std::array<unsigned char, SHA256_DIGEST_LENGTH> digest{};
            SHA256(reinterpret_cast<const unsigned char *>(text.data()), text.size(), digest.data());
            return digest;
        }
    }  // namespace

    bool constantTimeEquals(const std::string &a, const std::string &b)
    {
        // Hashing first gives both sides one fixed length, so not even the token's length leaks through timing.
        const auto left = digestOf(a);
        const auto right = digestOf(b);
        return CRYPTO_memcmp(left.data(), right.data(), left.size()) == 0 && a.size() == b.size();
    }

    BearerTokenAuthProcessor::BearerTokenAuthProcessor(std::string token) : token_(std::move(token)) {}

    grpc::Status BearerTokenAuthProcessor::Process(const InputMetadata &authMetadata, grpc::AuthContext *,
                                                   OutputMetadata *consumedAuthMetadata, OutputMetadata *)
    {
        const auto path = authMetadata.find(":path");
        if (path != authMetadata.end() &&
            std::string(path->second.data(), path->second.size()).rfind(healthServicePrefix, 0) == 0)
        {
            return grpc::Status::OK;
        }
        const auto authorization = authMetadata.find("authorization");
        if (authorization == authMetadata.end())
        {
            return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                                "missing authorization metadata: send 'authorization: Bearer <token>'");
        }
        const std::string value(authorization->second.data(), authorization->second.size());
        const std::string prefix(bearerPrefix);
        if (value.compare(0, prefix.size(), prefix) != 0 || !constantTimeEquals(value.substr(prefix.size()), token_))
        {
            return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token in authorization metadata");
        }
        // The handlers have no use for the secret; keep it out of anything that might log call metadata.
        consumedAuthMetadata->insert({"authorization", value});
        return grpc::Status::OK;
    }
}  // namespace gitstar::server
