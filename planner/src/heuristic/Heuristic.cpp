#include "gitstar/planner/heuristic/Heuristic.h"

#include <algorithm>
#include <stdexcept>

#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/Printer.h"

namespace gitstar
{
    namespace heuristic
    {
        Heuristic::Heuristic(std::vector<Expression> components) : components_(std::move(components))
        {
            if (components_.empty() || components_.size() > kMaxComponents)
            {
                throw std::invalid_argument("Heuristic: a heuristic has 1 to " + std::to_string(kMaxComponents) +
                                            " components, not " + std::to_string(components_.size()));
            }
        }

        Heuristic Heuristic::parse(std::string_view text)
        {
            return parseHeuristic(text);
        }

        Heuristic Heuristic::withComponent(std::size_t index, const Expression &replacement) const
        {
            std::vector<Expression> components = components_;
            components.at(index) = replacement;
            return Heuristic(std::move(components));
        }

        std::size_t Heuristic::nodeCount() const
        {
            std::size_t count = 0;
            for (const Expression &component : components_)
            {
                count += component.size();
            }
            return count;
        }

        std::size_t Heuristic::depth() const
        {
            std::size_t deepest = 0;
            for (const Expression &component : components_)
            {
                deepest = std::max(deepest, component.depth());
            }
            return deepest;
        }

        TerminalSet Heuristic::terminalsUsed() const
        {
            TerminalSet used;
            for (const Expression &component : components_)
            {
                used |= component.terminalsUsed();
            }
            return used;
        }

        std::string Heuristic::toString() const
        {
            return printHeuristic(*this);
        }

        std::uint64_t Heuristic::hash() const
        {
            return fnv1a64(toString());
        }

        Program Heuristic::compile() const
        {
            return Program::compile(components_);
        }

        Heuristic Heuristic::simplified() const
        {
            std::vector<Expression> components;
            components.reserve(components_.size());
            for (const Expression &component : components_)
            {
                components.push_back(component.simplified());
            }
            return Heuristic(std::move(components));
        }

        void Heuristic::evaluate(const double *terminals, double *keysOut) const
        {
            for (std::size_t k = 0; k < components_.size(); ++k)
            {
                keysOut[k] = components_[k].evaluate(terminals);
            }
        }

        std::uint64_t fnv1a64(std::string_view bytes)
        {
            std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a 64-bit offset basis.
            for (const char c : bytes)
            {
                hash ^= static_cast<unsigned char>(c);
                hash *= 0x100000001b3ull;  // FNV 64-bit prime.
            }
            return hash;
        }
    }  // namespace heuristic
}  // namespace gitstar
