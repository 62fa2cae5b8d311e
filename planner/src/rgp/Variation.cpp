#include "gitstar/planner/rgp/Variation.h"

#include <algorithm>
#include <vector>

namespace gitstar
{
    namespace rgp
    {
        namespace h = heuristic;

        namespace
        {
            /** A crossover point of `tree`, with Koza's bias towards operator nodes. */
            std::size_t crossoverPoint(const h::Expression &tree, double internalNodeBias, Random &random)
            {
                std::vector<std::size_t> internal;
                std::vector<std::size_t> leaves;
                for (std::size_t i = 0u; i < tree.size(); ++i)
                {
                    (tree.node(i).isLeaf() ? leaves : internal).push_back(i);
                }
                if (!internal.empty() && random.chance(internalNodeBias))
                {
                    return internal[random.below(internal.size())];
                }
                return leaves[random.below(leaves.size())];
            }

            h::Node replacementFor(const h::Node &node, const PrimitiveSet &primitives, Random &random)
            {
                if (node.isLeaf())
                {
                    return primitives.randomLeaf(random);
                }
                return primitives.randomOperatorOfArity(random, node.arity());
            }
        }  // namespace

        std::size_t depthLimitFor(const h::Heuristic &parent, const VariationOptions &options)
        {
            return std::max(options.maxDepth, parent.depth());
        }

        h::Heuristic subtreeCrossover(const h::Heuristic &receiver, const h::Heuristic &donor,
                                      const VariationOptions &options, Random &random)
        {
            const std::size_t limit = depthLimitFor(receiver, options);
            for (std::size_t attempt = 0u; attempt < options.attempts; ++attempt)
            {
                const std::size_t target = random.below(receiver.componentCount());
                const h::Expression &into = receiver.component(target);
                const h::Expression &from = donor.component(random.below(donor.componentCount()));
                const std::size_t at = crossoverPoint(into, options.internalNodeBias, random);
                const std::size_t take = crossoverPoint(from, options.internalNodeBias, random);
                h::Expression child = into.withSubtree(at, from.subtree(take));
                if (child.depth() <= limit)
                {
                    return receiver.withComponent(target, child);
                }
            }
            return receiver;
        }

        h::Heuristic pointMutation(const h::Heuristic &parent, const PrimitiveSet &primitives,
                                   const VariationOptions &options, Random &random)
        {
            const std::size_t target = random.below(parent.componentCount());
            const h::Expression &tree = parent.component(target);
            const std::size_t at = random.below(tree.size());
            const h::Node &old = tree.node(at);
            h::Node replacement = replacementFor(old, primitives, random);
            for (std::size_t attempt = 1u; attempt < options.mutationAttempts && replacement == old; ++attempt)
            {
                replacement = replacementFor(old, primitives, random);
            }
            return parent.withComponent(target, tree.withNode(at, replacement));
        }
    }  // namespace rgp
}  // namespace gitstar
