#include "gitstar/planner/Version.h"

namespace gitstar
{
    const char *version() { return GITSTAR_VERSION; }
}  // namespace gitstar
