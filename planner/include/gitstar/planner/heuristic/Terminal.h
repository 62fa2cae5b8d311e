#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gitstar
{
    namespace heuristic
    {
        /** The variables a G-heuristic may read. For a reverse edge (x_s, x_t) the engine fills one double per
            terminal, indexed by this enum, before it evaluates a compiled Program. The text name of each is given
            in the comment; "source" is the expanded vertex x_s, "target" the neighbour x_t. */
        enum class Terminal : std::uint8_t
        {
            CostToComeSource,    ///< g_s: admissible cost-to-come estimate ĝ(x_s) from the start.
            CostToComeTarget,    ///< g_t: admissible cost-to-come estimate ĝ(x_t) from the start.
            CostToGoSource,      ///< h_s: reverse-search cost-to-go ĥ(x_s).
            CostToGoTarget,      ///< h_t: reverse-search cost-to-go ĥ(x_t).
            EdgeCost,            ///< c_st: admissible edge cost estimate ĉ(x_s, x_t).
            EffortToGoSource,    ///< e_s: effort-to-go ē(x_s).
            EdgeEffort,          ///< e_st: remaining collision-check effort ē(x_s, x_t) of the edge.
            EffortToComeTarget,  ///< dbar_t: lower bound d̄(x_t) on the effort-to-come from the start.
            PotentialSource,     ///< U_s: artificial potential field value U[x_s].
            PotentialTarget,     ///< U_t: artificial potential field value U[x_t].
            ImportanceTarget,    ///< w_t: dynamic importance w_dyn[x_t].
            Dimension,           ///< D: dimension of the state space.
            SampleCount,         ///< N: current number of samples.
        };

        /** Number of terminals; the length of the terminal vector a Program reads. */
        constexpr std::size_t kTerminalCount = 13;

        /** The terminal's index in the terminal vector. */
        constexpr std::size_t index(Terminal terminal)
        {
            return static_cast<std::size_t>(terminal);
        }

        /** The terminal's name in heuristic text, e.g. "g_t" or "dbar_t". */
        const char *terminalName(Terminal terminal);

        /** The terminal named `name` (case-sensitive), if any. */
        std::optional<Terminal> terminalFromName(std::string_view name);

        /** A set of terminals, so that a key can tell the engine which features it must compute (the potential
            field and the dynamic importance are only maintained when a heuristic reads them). */
        class TerminalSet
        {
        public:
            constexpr TerminalSet() = default;

            /** True if `terminal` is in the set. */
            constexpr bool contains(Terminal terminal) const { return (bits_ >> index(terminal)) & 1u; }

            /** Adds `terminal`. */
            constexpr void insert(Terminal terminal) { bits_ |= std::uint32_t{1} << index(terminal); }

            /** True if the heuristic reads U_s or U_t, so the engine must maintain the potential field. */
            constexpr bool needsPotential() const
            {
                return contains(Terminal::PotentialSource) || contains(Terminal::PotentialTarget);
            }

            /** True if the heuristic reads w_t, so the engine must count dynamic importance. */
            constexpr bool needsImportance() const { return contains(Terminal::ImportanceTarget); }

            constexpr bool empty() const { return bits_ == 0u; }

            /** Number of terminals in the set. */
            std::size_t size() const;

            /** Names of the members in enum order, separated by ", ", e.g. "g_t, U_s". */
            std::string toString() const;

            constexpr TerminalSet &operator|=(TerminalSet other)
            {
                bits_ |= other.bits_;
                return *this;
            }

            friend constexpr TerminalSet operator|(TerminalSet a, TerminalSet b) { return a |= b; }

            friend constexpr bool operator==(TerminalSet a, TerminalSet b) { return a.bits_ == b.bits_; }

            friend constexpr bool operator!=(TerminalSet a, TerminalSet b) { return a.bits_ != b.bits_; }

        private:
            std::uint32_t bits_{0u};
        };
    }  // namespace heuristic
}  // namespace gitstar
