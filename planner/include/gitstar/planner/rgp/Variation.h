#pragma once

#include <cstddef>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/rgp/PrimitiveSet.h"
#include "gitstar/planner/rgp/Random.h"

namespace gitstar
{
    namespace rgp
    {
        /** Settings of the variation operators. */
        struct VariationOptions
        {
            /** Offspring never exceed this depth, or the depth of the parent they are made from if that is
                deeper (the seeded paper heuristic has depth 6: its descendants must stay legal without being
                forced into the limit in one step). */
            std::size_t maxDepth{4u};
            /** Koza's bias: a crossover point is an operator node with this probability, when there is one. */
            double internalNodeBias{0.9};
            /** Crossover attempts that produce too deep a tree before the first parent is returned unchanged. */
            std::size_t attempts{10u};
            /** Point mutation draws replacements until one differs from the node it replaces, at most this often. */
            std::size_t mutationAttempts{10u};
        };

        /** Depth an offspring of `parent` may have under `options`. */
        std::size_t depthLimitFor(const heuristic::Heuristic &parent, const VariationOptions &options);

        /** Subtree crossover: a copy of `receiver` in which a random subtree of one random component is replaced
            by a random subtree of a random component of `donor`. The result respects depthLimitFor(receiver);
            if no attempt does, it is `receiver` itself. */
        heuristic::Heuristic subtreeCrossover(const heuristic::Heuristic &receiver, const heuristic::Heuristic &donor,
                                              const VariationOptions &options, Random &random);

        /** Point mutation: one random node of one random component is replaced by a random primitive of the same
            arity (a leaf by a leaf, a unary operator by a unary one, a binary by a binary), so shape and depth
            are kept. */
        heuristic::Heuristic pointMutation(const heuristic::Heuristic &parent, const PrimitiveSet &primitives,
                                           const VariationOptions &options, Random &random);
    }  // namespace rgp
}  // namespace gitstar
