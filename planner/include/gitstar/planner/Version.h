#pragma once

namespace gitstar
{
    /** The library's version, e.g. "0.1.0". */
    const char *version();
}  // namespace gitstar
