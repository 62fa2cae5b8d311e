#include "gitstar/server/ConnectionAge.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <grpc/grpc.h>

namespace gitstar::server
{
    namespace
    {
        // Beyond the budget a plan may wait in the queue and then write its FINAL update.
        constexpr double graceSlackSeconds = 30.0;

        int milliseconds(double seconds)
        {
            return static_cast<int>(std::min(seconds * 1000.0, static_cast<double>(std::numeric_limits<int>::max())));
        }
    }  // namespace

    void applyMaxConnectionAge(grpc::ServerBuilder &builder, double ageSeconds, double maxBudgetSeconds)
    {
        if (!std::isfinite(ageSeconds) || ageSeconds < 0.0)
        {
            throw std::invalid_argument("--max-connection-age must be 0 (off) or a positive number of seconds, got " +
                                        std::to_string(ageSeconds));
        }
        if (ageSeconds == 0.0)
        {
            return;
        }
        builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS, std::max(1, milliseconds(ageSeconds)));
        builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS,
                                   milliseconds(maxBudgetSeconds + graceSlackSeconds));
    }
}  // namespace gitstar::server
