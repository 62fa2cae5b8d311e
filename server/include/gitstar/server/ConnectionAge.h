#pragma once

#include <grpcpp/server_builder.h>

namespace gitstar::server
{
    /** Closes each client connection after ageSeconds (0: never), so clients re-resolve and spread onto pods
        added by a scale-up. Streams in flight get a grace period of a whole plan budget plus slack to finish.
        Throws std::invalid_argument naming --max-connection-age if ageSeconds is negative or not finite. */
    void applyMaxConnectionAge(grpc::ServerBuilder &builder, double ageSeconds, double maxBudgetSeconds);
}  // namespace gitstar::server
