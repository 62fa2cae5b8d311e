#include "gitstar/planner/rgp/PrimitiveSet.h"

#include <cmath>
#include <stdexcept>

namespace gitstar
{
    namespace rgp
    {
        namespace h = heuristic;

        namespace
        {
            std::vector<h::Terminal> allTerminals()
            {
                std::vector<h::Terminal> terminals;
                for (std::size_t i = 0u; i < h::kTerminalCount; ++i)
                {
                    terminals.push_back(static_cast<h::Terminal>(i));
                }
                return terminals;
            }

            std::vector<h::Operator> allOperators()
            {
                std::vector<h::Operator> operators;
                for (std::size_t i = 0u; i < h::kOperatorCount; ++i)
                {
                    operators.push_back(static_cast<h::Operator>(i));
                }
                return operators;
            }
        }  // namespace

        PrimitiveSet::PrimitiveSet() : PrimitiveSet(allTerminals(), allOperators()) {}

        PrimitiveSet::PrimitiveSet(std::vector<h::Terminal> terminals, std::vector<h::Operator> operators)
            : terminals_(std::move(terminals)), operators_(std::move(operators))
        {
            if (terminals_.empty() || operators_.empty())
            {
                throw std::invalid_argument("PrimitiveSet needs at least one terminal and one operator");
            }
        }

        h::Node PrimitiveSet::randomLeaf(Random &random) const
        {
            const double draw = random.uniform01();
            if (draw < namedConstantProbability)
            {
                return h::Node::namedConstant(random.chance(0.5) ? h::NamedConstant::Pi : h::NamedConstant::Euler);
            }
            if (draw < namedConstantProbability + ephemeralConstantProbability)
            {
                return h::Node::constant(randomConstant(random));
            }
            return h::Node::terminal(terminals_[random.below(terminals_.size())]);
        }

        h::Node PrimitiveSet::randomOperator(Random &random) const
        {
            return h::Node::op(operators_[random.below(operators_.size())]);
        }

        h::Node PrimitiveSet::randomOperatorOfArity(Random &random, std::size_t arity) const
        {
            std::vector<h::Operator> candidates;
            for (const h::Operator op : operators_)
            {
                if (h::arity(op) == arity)
                {
                    candidates.push_back(op);
                }
            }
            if (candidates.empty())
            {
                throw std::invalid_argument("PrimitiveSet has no operator of arity " + std::to_string(arity));
            }
            return h::Node::op(candidates[random.below(candidates.size())]);
        }

        double PrimitiveSet::randomConstant(Random &random) const
        {
            const auto steps = static_cast<std::uint64_t>(std::floor(ephemeralRange / ephemeralStep));
            const auto index = static_cast<double>(random.below(2u * steps + 1u));
            return (index - static_cast<double>(steps)) * ephemeralStep;
        }
    }  // namespace rgp
}  // namespace gitstar
