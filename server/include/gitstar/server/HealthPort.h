#pragma once

#include <memory>
#include <string>

#include <grpcpp/server.h>

namespace gitstar::server
{
    /** A second, plaintext gRPC listener that serves only grpc.health.v1.Health (plus reflection of it), for
        Kubernetes grpc probes, which can present neither a certificate nor a token. It exposes nothing but the
        serving status, so it may bind a pod address without --insecure. */
    class HealthPort
    {
    public:
        /** Listens on address; throws std::runtime_error if it cannot. */
        explicit HealthPort(const std::string &address);
        ~HealthPort();

        HealthPort(const HealthPort &) = delete;
        HealthPort &operator=(const HealthPort &) = delete;

        /** The bound port (the real one when address asked for port 0). */
        int port() const { return port_; }

        /** Mirrors the main server's status; NOT_SERVING during the drain. */
        void setServing(bool serving);

        void shutdown();

    private:
        std::unique_ptr<grpc::Server> server_;
        int port_{0};
    };
}  // namespace gitstar::server
