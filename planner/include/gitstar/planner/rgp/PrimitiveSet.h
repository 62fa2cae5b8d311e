#pragma once

#include <vector>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/rgp/Random.h"

namespace gitstar
{
    namespace rgp
    {
        /** The building blocks GP assembles G-heuristics from (the paper's Table "params"): the terminals of a
            reverse edge, the named constants pi and e, ephemeral random constants and the ten operators. Which
            of them are used and how leaves are drawn is configurable, so that experiments can restrict the
            language without touching the operators. */
        class PrimitiveSet
        {
        public:
            /** Every terminal, pi and e, ephemeral constants and every operator. */
            PrimitiveSet();

            PrimitiveSet(std::vector<heuristic::Terminal> terminals, std::vector<heuristic::Operator> operators);

            const std::vector<heuristic::Terminal> &terminals() const { return terminals_; }

            const std::vector<heuristic::Operator> &operators() const { return operators_; }

            /** Probability that a random leaf is a named constant (pi or e) rather than a terminal. */
            double namedConstantProbability{0.1};

            /** Probability that a random leaf is an ephemeral constant. */
            double ephemeralConstantProbability{0.1};

            /** Ephemeral constants are multiples of ephemeralStep in [-ephemeralRange, ephemeralRange]: the
                coarse grid keeps printed heuristics short and lets equal constants meet in the cache. */
            double ephemeralRange{5.0};
            double ephemeralStep{0.25};

            /** A random leaf: a terminal, a named constant or an ephemeral constant. */
            heuristic::Node randomLeaf(Random &random) const;

            /** A random operator node of any arity. */
            heuristic::Node randomOperator(Random &random) const;

            /** A random operator node of the given arity (1 or 2); throws std::invalid_argument if the set has
                none of that arity. */
            heuristic::Node randomOperatorOfArity(Random &random, std::size_t arity) const;

            /** A random ephemeral constant on the grid. */
            double randomConstant(Random &random) const;

        private:
            std::vector<heuristic::Terminal> terminals_;
            std::vector<heuristic::Operator> operators_;
        };
    }  // namespace rgp
}  // namespace gitstar
