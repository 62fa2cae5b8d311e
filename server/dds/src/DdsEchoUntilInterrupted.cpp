#include <csignal>

#include "gitstar/dds/DdsEcho.h"

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            // A signal handler may only touch lock-free atomics, and it cannot be handed any state: this flag is
            // the one process-wide variable the echo needs. The echo loop polls it.
            std::atomic<bool> interruptRequested{false};

            void requestInterrupt(int)
            {
                interruptRequested.store(true);
            }
        }  // namespace

        int runDdsEchoUntilInterrupted(EchoOptions options, std::ostream &out)
        {
            std::signal(SIGINT, requestInterrupt);
            std::signal(SIGTERM, requestInterrupt);
            options.stop = &interruptRequested;
            return runDdsEcho(options, out);
        }
    }  // namespace dds
}  // namespace gitstar
