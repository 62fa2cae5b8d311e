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

        std::shared_ptr<grpc::Channel> makeChannel(const std::string &address)
        {
            grpc::ChannelArguments arguments;
            // Plans stream large paths back; the server bounds what it accepts, the client accepts what it asked.
            arguments.SetMaxReceiveMessageSize(-1);
            return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), arguments);
        }
    }  // namespace

    Client::Client(const std::string &address) : Client(makeChannel(address)) {}

    Client::Client(std::shared_ptr<grpc::Channel> channel)
        : channel_(std::move(channel)),
          stub_(v1::PlanningService::NewStub(channel_)),
          health_(grpc::health::v1::Health::NewStub(channel_))
    {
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
        return stub_->GetServerInfo(&context, v1::GetServerInfoRequest(), &info);
    }

    grpc::Status Client::health(grpc::health::v1::HealthCheckResponse::ServingStatus &status,
                                const std::string &service, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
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
        return stub_->PutScene(&context, scene, &ref);
    }

    grpc::Status Client::getScene(const std::string &id, v1::Scene &scene, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        v1::GetSceneRequest request;
        request.set_id(id);
        return stub_->GetScene(&context, request, &scene);
    }

    grpc::Status Client::listScenes(v1::ListScenesResponse &scenes, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
        return stub_->ListScenes(&context, v1::ListScenesRequest(), &scenes);
    }

    grpc::Status Client::deleteScene(const std::string &id, double timeoutSeconds)
    {
        grpc::ClientContext context;
        setDeadline(context, timeoutSeconds);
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
