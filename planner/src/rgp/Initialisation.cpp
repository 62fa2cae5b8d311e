#include "gitstar/planner/rgp/Initialisation.h"

#include <stdexcept>
#include <unordered_set>

namespace gitstar
{
    namespace rgp
    {
        namespace h = heuristic;

        namespace
        {
            void appendRandomTree(const PrimitiveSet &primitives, TreeMethod method, std::size_t depth, Random &random,
                                  std::vector<h::Node> &preorder)
            {
                bool leaf = depth == 0u;
                if (!leaf && method == TreeMethod::Grow)
                {
                    // Choosing uniformly over the whole primitive set is Koza's grow method.
                    const std::size_t leaves = primitives.terminals().size();
                    const std::size_t all = leaves + primitives.operators().size();
                    leaf = random.below(all) < leaves;
                }
                if (leaf)
                {
                    preorder.push_back(primitives.randomLeaf(random));
                    return;
                }
                const h::Node op = primitives.randomOperator(random);
                preorder.push_back(op);
                for (std::size_t i = 0u; i < op.arity(); ++i)
                {
                    appendRandomTree(primitives, method, depth - 1u, random, preorder);
                }
            }
        }  // namespace

        h::Expression randomExpression(const PrimitiveSet &primitives, TreeMethod method, std::size_t depth,
                                       Random &random)
        {
            std::vector<h::Node> preorder;
            appendRandomTree(primitives, method, depth, random, preorder);
            return h::Expression::fromPreorder(std::move(preorder));
        }

        std::vector<h::Heuristic> rampedHalfAndHalf(std::size_t size, const PrimitiveSet &primitives,
                                                    const InitialisationOptions &options,
                                                    const std::vector<h::Heuristic> &seeds, Random &random)
        {
            if (options.minDepth > options.maxDepth || options.minComponents == 0u ||
                options.minComponents > options.maxComponents)
            {
                throw std::invalid_argument("rampedHalfAndHalf: inconsistent depth or component range");
            }
            std::vector<h::Heuristic> population;
            std::unordered_set<std::string> present;
            for (const h::Heuristic &seed : seeds)
            {
                if (population.size() == size)
                {
                    break;
                }
                population.push_back(seed);
                present.insert(seed.toString());
            }
            const std::size_t depthCount = options.maxDepth - options.minDepth + 1u;
            for (std::size_t slot = 0u; population.size() < size; ++slot)
            {
                const std::size_t depth = options.minDepth + (slot / 2u) % depthCount;
                const TreeMethod method = slot % 2u == 0u ? TreeMethod::Full : TreeMethod::Grow;
                for (std::size_t attempt = 0u;; ++attempt)
                {
                    const std::size_t components =
                        static_cast<std::size_t>(random.between(options.minComponents, options.maxComponents));
                    std::vector<h::Expression> trees;
                    for (std::size_t c = 0u; c < components; ++c)
                    {
                        trees.push_back(randomExpression(primitives, method, depth, random));
                    }
                    h::Heuristic candidate(std::move(trees));
                    if (present.insert(candidate.toString()).second || attempt + 1u >= options.uniquenessAttempts)
                    {
                        population.push_back(std::move(candidate));
                        break;
                    }
                }
            }
            return population;
        }
    }  // namespace rgp
}  // namespace gitstar
