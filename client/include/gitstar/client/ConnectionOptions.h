#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>

namespace gitstar
{
    /** How a Client reaches the server: plaintext (the default, for loopback), TLS, mutual TLS, and an optional
        bearer token. File names are read when the channel is made. */
    struct ConnectionOptions
    {
        /** PEM CA bundle the server's certificate must chain to; setting it (or tlsCert) turns TLS on. */
        std::string tlsCa;
        /** PEM client certificate and key for mutual TLS. */
        std::string tlsCert;
        std::string tlsKey;
        /** Bearer token, or a file holding it (trailing whitespace removed); token wins if both are set. */
        std::string token;
        std::string tokenFile;
        /** Name to check the server's certificate against instead of the address's host, e.g. when connecting
            to 127.0.0.1 inside a pod whose certificate names the Service. */
        std::string serverNameOverride;
        /** gRPC load-balancing policy; "round_robin" spreads calls over every address a DNS name resolves to
            (a headless Service's pods). Empty: gRPC's default, pick_first. */
        std::string loadBalancingPolicy;

        bool tls() const { return !tlsCa.empty() || !tlsCert.empty() || !tlsKey.empty(); }
    };

    /** A bad ConnectionOptions (unreadable file, certificate without key, empty token file). */
    class ConnectionError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** A channel to address with the options' credentials, plus what each call must add to its context. */
    class Connection
    {
    public:
        /** Throws ConnectionError. */
        Connection(const std::string &address, const ConnectionOptions &options);

        const std::shared_ptr<grpc::Channel> &channel() const { return channel_; }

        /** Adds the token to a call when the channel cannot carry it: gRPC refuses call credentials on
            plaintext channels, so there it travels as per-call metadata (loopback only, see docs/deploy.md). */
        void prepare(grpc::ClientContext &context) const;

    private:
        std::shared_ptr<grpc::Channel> channel_;
        std::string perCallAuthorization_;
    };
}  // namespace gitstar
