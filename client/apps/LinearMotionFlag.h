#pragma once
// The text form of a PlanRequest LinearMotion on the command line (--goal-approach, --start-retreat).

#include <string>

#include "gitstar/v1/planning.pb.h"

namespace gitstar::cli
{
    /** The syntax, for --help and error messages. */
    inline constexpr const char *linearMotionSyntax = "LINK:DX,DY,DZ:DIST[:link]";

    /** Parses "LINK:DX,DY,DZ:DIST[:link]" (world-frame direction, metres; a trailing ":link" puts the direction
        in the link's frame). Returns false with a reason in error; the server checks the values' ranges. */
    bool parseLinearMotion(const std::string &text, v1::LinearMotion &motion, std::string &error);
}  // namespace gitstar::cli
