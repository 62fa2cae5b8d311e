#include "gitstar/planner/heuristic/Terminal.h"

#include <array>

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            // Indexed by Terminal; the spelling in heuristic text.
            constexpr std::array<const char *, kTerminalCount> kTerminalNames{
                "g_s", "g_t", "h_s", "h_t", "c_st", "e_s", "e_st", "dbar_t", "U_s", "U_t", "w_t", "D", "N"};
        }  // namespace

        const char *terminalName(Terminal terminal)
        {
            const std::size_t i = index(terminal);
            return i < kTerminalCount ? kTerminalNames[i] : "?";
        }

        std::optional<Terminal> terminalFromName(std::string_view name)
        {
            for (std::size_t i = 0; i < kTerminalCount; ++i)
            {
                if (name == kTerminalNames[i])
                {
                    return static_cast<Terminal>(i);
                }
            }
            return std::nullopt;
        }

        std::size_t TerminalSet::size() const
        {
            std::size_t count = 0;
            for (std::size_t i = 0; i < kTerminalCount; ++i)
            {
                count += contains(static_cast<Terminal>(i)) ? 1 : 0;
            }
            return count;
        }

        std::string TerminalSet::toString() const
        {
            std::string text;
            for (std::size_t i = 0; i < kTerminalCount; ++i)
            {
                if (contains(static_cast<Terminal>(i)))
                {
                    if (!text.empty())
                    {
                        text += ", ";
                    }
                    text += kTerminalNames[i];
                }
            }
            return text;
        }
    }  // namespace heuristic
}  // namespace gitstar
