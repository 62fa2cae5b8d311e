#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <grpcpp/channel.h>
#include <grpcpp/support/status.h>

#include "gitstar/client/ConnectionOptions.h"
#include "gitstar/v1/service.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace gitstar
{
    /** A blocking C++ client of gitstar.v1.PlanningService and grpc.health.v1.Health. One Client may be used
        from several threads at once (gRPC stubs are thread-safe); each call has its own context. */
    class Client
    {
    public:
        /** Connects, lazily, to host:port without TLS (the service listens on loopback by default). */
        explicit Client(const std::string &address);
        /** Connects with TLS, mutual TLS and/or a bearer token; throws ConnectionError on a bad option. */
        Client(const std::string &address, const ConnectionOptions &options);
        explicit Client(std::shared_ptr<grpc::Channel> channel);

        /** Waits until the channel is connected; false on timeout. */
        bool waitForConnected(double timeoutSeconds);

        grpc::Status serverInfo(v1::ServerInfo &info, double timeoutSeconds = 10.0);

        /** Status of service ("" is the whole server) as the health service reports it. */
        grpc::Status health(grpc::health::v1::HealthCheckResponse::ServingStatus &status,
                            const std::string &service = "", double timeoutSeconds = 5.0);

        grpc::Status putScene(const v1::Scene &scene, v1::SceneRef &ref, double timeoutSeconds = 30.0);
        grpc::Status getScene(const std::string &id, v1::Scene &scene, double timeoutSeconds = 30.0);
        grpc::Status listScenes(v1::ListScenesResponse &scenes, double timeoutSeconds = 10.0);
        grpc::Status deleteScene(const std::string &id, double timeoutSeconds = 10.0);

        /** Called for each update as it arrives; return false to cancel the plan. */
        using UpdateHandler = std::function<bool(const v1::PlanUpdate &update)>;

        struct PlanOptions
        {
            /** Client deadline for the whole call, in seconds; unset means the request's budget plus slack. */
            std::optional<double> deadlineSeconds;
        };

        /** Plans and streams the updates to handler. Returns the call's final gRPC status: OK after a FINAL
            update; CANCELLED if the handler returned false; the server's refusal otherwise. */
        grpc::Status plan(const v1::PlanRequest &request, const UpdateHandler &handler,
                          const PlanOptions &options = PlanOptions());

        /** Plans and collects every update. */
        grpc::Status plan(const v1::PlanRequest &request, std::vector<v1::PlanUpdate> &updates,
                          const PlanOptions &options = PlanOptions());

        /** Runs one RGP evaluation job (docs/training.md). */
        grpc::Status evaluate(const v1::EvaluateRequest &request, v1::EvaluateResponse &response,
                              double timeoutSeconds);

        const std::shared_ptr<grpc::Channel> &channel() const { return channel_; }

    private:
        Client(std::shared_ptr<grpc::Channel> channel, std::optional<Connection> connection);
        void prepare(grpc::ClientContext &context) const;

        std::optional<Connection> connection_;
        std::shared_ptr<grpc::Channel> channel_;
        std::unique_ptr<v1::PlanningService::Stub> stub_;
        std::unique_ptr<grpc::health::v1::Health::Stub> health_;
    };

    /** The name of a gRPC status code, e.g. "INVALID_ARGUMENT". */
    std::string statusCodeName(grpc::StatusCode code);
}  // namespace gitstar
