#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/heuristic/Program.h"
#include "gitstar/planner/heuristic/Terminal.h"

namespace gitstar
{
    namespace heuristic
    {
        /** A G-heuristic psi: a tuple of 1 to kMaxComponents expression trees over the terminals of a reverse
            edge. Keys are compared lexicographically and the smaller key is expanded first, like EIT*'s reverse
            queue key. A value type: copies are independent and equality is structural.

            Text form (see parseHeuristic()): a single expression, or a parenthesised, comma-separated tuple, e.g.
            "(h_s + c_st + g_t, h_s + c_st, e_s + e_st + dbar_t)". */
        class Heuristic
        {
        public:
            /** Throws std::invalid_argument unless there are 1 to kMaxComponents components. */
            explicit Heuristic(std::vector<Expression> components);

            /** Parses heuristic text; throws HeuristicParseError (see Parser.h). */
            static Heuristic parse(std::string_view text);

            std::size_t componentCount() const { return components_.size(); }

            const Expression &component(std::size_t index) const { return components_.at(index); }

            const std::vector<Expression> &components() const { return components_; }

            /** A copy whose component `index` is `replacement`. */
            Heuristic withComponent(std::size_t index, const Expression &replacement) const;

            /** Total node count over all components: |psi| in the fitness' size penalty. */
            std::size_t nodeCount() const;

            /** Largest depth of any component. */
            std::size_t depth() const;

            /** The terminals any component reads, so the engine knows whether to maintain the potential field
                (needsPotential()) and dynamic importance (needsImportance()). */
            TerminalSet terminalsUsed() const;

            /** Canonical text; parse(toString()) == *this. See printHeuristic(). */
            std::string toString() const;

            /** 64-bit FNV-1a hash of toString(): equal heuristics hash equally, and the value is stable across
                runs, builds and platforms, so it can key a persistent result cache. */
            std::uint64_t hash() const;

            /** The flat program for the engine. */
            Program compile() const;

            /** Component-wise simplify(). */
            Heuristic simplified() const;

            /** Reference evaluation by walking the trees; writes componentCount() keys. */
            void evaluate(const double *terminals, double *keysOut) const;

            friend bool operator==(const Heuristic &a, const Heuristic &b) { return a.components_ == b.components_; }

            friend bool operator!=(const Heuristic &a, const Heuristic &b) { return !(a == b); }

        private:
            std::vector<Expression> components_;
        };

        /** FNV-1a 64-bit hash of a byte string (the hash behind Heuristic::hash()). */
        std::uint64_t fnv1a64(std::string_view bytes);
    }  // namespace heuristic
}  // namespace gitstar

namespace std
{
    /** Lets Heuristic key unordered containers (e.g. the RGP trainer's fitness cache). */
    template <>
    struct hash<gitstar::heuristic::Heuristic>
    {
        std::size_t operator()(const gitstar::heuristic::Heuristic &heuristic) const
        {
            return static_cast<std::size_t>(heuristic.hash());
        }
    };
}  // namespace std
