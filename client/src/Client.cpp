#include "gitstar/client/Client.h"

#include <chrono>

#include <grpcpp/client_context.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>

namespace gitstar
{
    namespace
    {
        void setDeadline(grpc::ClientContext &context, double seconds)
        {
            context.set_deadline(std::chrono::system_clock::now() +
                                 std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                     std::chrono::duration<double>(seconds)));
        }
    }  // namespace

    Client::Client(const std::string &address) : Client(address, ConnectionOptions()) {}

    Client::Client(const std::string &address, const ConnectionOptions &options)
        : Client(nullptr, Connection(address, options))
    {
    }

    Client::Client(std::shared_ptr<grpc::Channel> channel) : Client(std::move(channel), std::nullopt) {}

    Client::Client(std::shared_ptr<grpc::Channel> channel, std::optional<Connection> connection)
        : connection_(std::move(connection)),
          channel_(connection_ ? connection_->channel() : std::move(channel)),
          stub_(v1::PlanningService::NewStub(channel_)),
          health_(grpc::health::v1::Health::NewStub(channel_))
    {
    }

    void Client::prepare(grpc::ClientContext &context) const
    {
        if (connection_)
        {
            connection_->prepare(context);
        }
    }

    bool Client::waitForConnected(double timeoutSeconds)
    {
        return channel_->WaitForConnected(std::chrono::system_clock::now() +
                                          std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                              std::chrono::duration<double>(timeoutSeconds)));
    }

    grpc::Status Client::serverInfo(v1::ServerInfo &info, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        return stub_->GetServerInfo(&context, v1::GetServerInfoRequest(), &info);
    }

    grpc::Status Client::evaluate(const v1::EvaluateRequest &request, v1::EvaluateResponse &response,
                                  double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        return stub_->Evaluate(&context, request, &response);
    }

    grpc::Status Client::health(grpc::health::v1::HealthCheckResponse::ServingStatus &status,
                                const std::string &service, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        grpc::health::v1::HealthCheckRequest request;
        request.set_service(service);
        grpc::health::v1::HealthCheckResponse response;
        auto result = health_->Check(&context, request, &response);
        status = response.status();
        return result;
    }

    grpc::Status Client::putScene(const v1::Scene &scene, v1::SceneRef &ref, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        return stub_->PutScene(&context, scene, &ref);
    }

    grpc::Status Client::getScene(const std::string &id, v1::Scene &scene, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        v1::GetSceneRequest request;
        request.set_id(id);
        return stub_->GetScene(&context, request, &scene);
    }

    grpc::Status Client::listScenes(v1::ListScenesResponse &scenes, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        return stub_->ListScenes(&context, v1::ListScenesRequest(), &scenes);
    }

    grpc::Status Client::deleteScene(const std::string &id, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        prepare(context);
        v1::DeleteSceneRequest request;
        request.set_id(id);
        v1::DeleteSceneResponse response;
        return stub_->DeleteScene(&context, request, &response);
    }

    grpc::Status Client::plan(const v1::PlanRequest &request, const UpdateHandler &handler, const PlanOptions &options)
    {
        grpc::ClientContext context;
        // Without an explicit deadline, allow the budget plus generous slack for queueing and the FINAL write.
        const double budget = request.allowed_planning_time() > 0.0 ? request.allowed_planning_time() : 1.0;
        setDeadline(context, options.deadlineSeconds ? *options.deadlineSeconds : budget + 30.0);
        prepare(context);
        auto reader = stub_->Plan(&context, request);
        v1::PlanUpdate update;
        bool cancelled = false;
        while (reader->Read(&update))
        {
            if (!handler(update))
            {
                cancelled = true;
                context.TryCancel();
                // Drain what is already in flight so Finish() does not wait on unread messages.
                while (reader->Read(&update))
                {
                }
                break;
            }
        }
        auto status = reader->Finish();
        if (cancelled && status.ok())
        {
            return grpc::Status(grpc::StatusCode::CANCELLED, "cancelled by the client");
        }
        return status;
    }

    grpc::Status Client::plan(const v1::PlanRequest &request, std::vector<v1::PlanUpdate> &updates,
                              const PlanOptions &options)
    {
        return plan(
            request,
            [&updates](const v1::PlanUpdate &update)
            {
                updates.push_back(update);
                return true;
            },
            options);
    }

    std::string statusCodeName(grpc::StatusCode code)
    {
        static const char *names[] = {
            "OK",        "CANCELLED",      "UNKNOWN",           "INVALID_ARGUMENT",   "DEADLINE_EXCEEDED",
            "NOT_FOUND", "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
            "ABORTED",   "OUT_OF_RANGE",   "UNIMPLEMENTED",     "INTERNAL",           "UNAVAILABLE",
            "DATA_LOSS", "UNAUTHENTICATED"};
        const int index = static_cast<int>(code);
        return index >= 0 && index < 17 ? names[index] : "UNKNOWN";
    }
}  // namespace gitstar
