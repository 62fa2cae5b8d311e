#include "gitstar/server/HealthPort.h"

#include <chrono>
#include <stdexcept>

#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>

namespace gitstar::server
{
    HealthPort::HealthPort(const std::string &address)
    {
        // gRPC's default health service is switched on process-wide by the caller; it is the only service here.
        if (!grpc::DefaultHealthCheckServiceEnabled())
        {
            throw std::logic_error("HealthPort needs grpc::EnableDefaultHealthCheckService(true) first");
        }
        grpc::ServerBuilder builder;
        builder.AddListeningPort(address, grpc::InsecureServerCredentials(), &port_);
        server_ = builder.BuildAndStart();
        if (!server_ || port_ == 0)
        {
            throw std::runtime_error("--health-listen: cannot listen on " + address);
        }
        // Not serving until the main server says so, so no probe passes before the planner is ready.
        setServing(false);
    }

    HealthPort::~HealthPort()
    {
        shutdown();
    }

    void HealthPort::setServing(bool serving)
    {
        if (server_)
        {
            server_->GetHealthCheckService()->SetServingStatus(serving);
        }
    }

    void HealthPort::shutdown()
    {
        if (server_)
        {
            server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
            server_.reset();
        }
    }
}  // namespace gitstar::server
