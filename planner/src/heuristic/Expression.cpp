#include "gitstar/planner/heuristic/Expression.h"

#include <algorithm>
#include <stdexcept>

#include "gitstar/planner/heuristic/Printer.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"
#include "gitstar/planner/heuristic/Simplifier.h"

namespace gitstar
{
    namespace heuristic
    {
        Node Node::terminal(Terminal terminal)
        {
            return Node(NodeKind::Terminal, static_cast<std::uint8_t>(terminal), 0.0);
        }

        Node Node::namedConstant(NamedConstant constant)
        {
            return Node(NodeKind::NamedConstant, static_cast<std::uint8_t>(constant), namedConstantValue(constant));
        }

        Node Node::constant(double value)
        {
            // Adding +0.0 turns -0 into +0 and leaves every other value alone.
            return Node(NodeKind::Constant, 0, saturate(value) + 0.0);
        }

        Node Node::op(Operator op)
        {
            return Node(NodeKind::Operator, static_cast<std::uint8_t>(op), 0.0);
        }

        std::string Node::toString() const
        {
            switch (kind_)
            {
                case NodeKind::Terminal:
                    return terminalName(terminal());
                case NodeKind::NamedConstant:
                    return namedConstantName(namedConstant());
                case NodeKind::Constant:
                    return formatConstant(value_);
                case NodeKind::Operator:
                    return operatorName(op());
            }
            return "?";
        }

        Expression::Expression() : nodes_{Node::constant(0.0)} {}

        Expression Expression::terminal(Terminal terminal)
        {
            return Expression(std::vector<Node>{Node::terminal(terminal)});
        }

        Expression Expression::namedConstant(NamedConstant constant)
        {
            return Expression(std::vector<Node>{Node::namedConstant(constant)});
        }

        Expression Expression::constant(double value)
        {
            return Expression(std::vector<Node>{Node::constant(value)});
        }

        Expression Expression::unary(Operator op, const Expression &operand)
        {
            if (arity(op) != 1)
            {
                throw std::invalid_argument(std::string("Expression::unary: '") + operatorName(op) +
                                            "' takes two operands");
            }
            std::vector<Node> nodes;
            nodes.reserve(1 + operand.size());
            nodes.push_back(Node::op(op));
            nodes.insert(nodes.end(), operand.nodes_.begin(), operand.nodes_.end());
            return Expression(std::move(nodes));
        }

        Expression Expression::binary(Operator op, const Expression &left, const Expression &right)
        {
            if (arity(op) != 2)
            {
                throw std::invalid_argument(std::string("Expression::binary: '") + operatorName(op) +
                                            "' takes one operand");
            }
            std::vector<Node> nodes;
            nodes.reserve(1 + left.size() + right.size());
            nodes.push_back(Node::op(op));
            nodes.insert(nodes.end(), left.nodes_.begin(), left.nodes_.end());
            nodes.insert(nodes.end(), right.nodes_.begin(), right.nodes_.end());
            return Expression(std::move(nodes));
        }

        Expression Expression::fromPreorder(std::vector<Node> nodes)
        {
            // `open` counts the subtrees still to be read; a well-formed preorder closes the last one exactly at
            // the final node.
            std::size_t open = 1;
            for (std::size_t i = 0; i < nodes.size(); ++i)
            {
                if (open == 0)
                {
                    throw std::invalid_argument("Expression::fromPreorder: nodes after the end of the tree");
                }
                open = open - 1 + nodes[i].arity();
            }
            if (open != 0)
            {
                throw std::invalid_argument("Expression::fromPreorder: missing operands");
            }
            return Expression(std::move(nodes));
        }

        std::size_t Expression::subtreeEnd(std::size_t index) const
        {
            if (index >= nodes_.size())
            {
                throw std::out_of_range("Expression::subtreeEnd: index out of range");
            }
            std::size_t open = 1;
            std::size_t end = index;
            while (open > 0)
            {
                open = open - 1 + nodes_[end].arity();
                ++end;
            }
            return end;
        }

        Expression Expression::subtree(std::size_t index) const
        {
            const std::size_t end = subtreeEnd(index);
            return Expression(std::vector<Node>(nodes_.begin() + static_cast<std::ptrdiff_t>(index),
                                                nodes_.begin() + static_cast<std::ptrdiff_t>(end)));
        }

        std::size_t Expression::child(std::size_t index, std::size_t which) const
        {
            if (which >= node(index).arity())
            {
                throw std::out_of_range("Expression::child: node has no such child");
            }
            return which == 0 ? index + 1 : subtreeEnd(index + 1);
        }

        std::size_t Expression::parent(std::size_t index) const
        {
            if (index == 0 || index >= nodes_.size())
            {
                throw std::out_of_range("Expression::parent: the root (or an invalid index) has no parent");
            }
            // The parent is the nearest operator before `index` whose subtree still contains it.
            for (std::size_t candidate = index; candidate-- > 0;)
            {
                if (!nodes_[candidate].isLeaf() && subtreeEnd(candidate) > index)
                {
                    return candidate;
                }
            }
            throw std::out_of_range("Expression::parent: malformed tree");  // Unreachable for valid trees.
        }

        namespace
        {
            /** Walks the preorder with a stack of how many children each open operator still awaits; calls
                visit(index, depth) for each node. Iterative, so arbitrarily deep trees cannot overflow the call
                stack. */
            template <typename Visit>
            void forEachWithDepth(const std::vector<Node> &nodes, Visit &&visit)
            {
                std::vector<std::size_t> awaiting;
                for (std::size_t i = 0; i < nodes.size(); ++i)
                {
                    if (!visit(i, awaiting.size()))
                    {
                        return;
                    }
                    if (nodes[i].arity() > 0)
                    {
                        awaiting.push_back(nodes[i].arity());
                    }
                    else
                    {
                        while (!awaiting.empty() && --awaiting.back() == 0)
                        {
                            awaiting.pop_back();
                        }
                    }
                }
            }
        }  // namespace

        std::size_t Expression::depth() const
        {
            std::size_t deepest = 0;
            forEachWithDepth(nodes_,
                             [&](std::size_t, std::size_t depth)
                             {
                                 deepest = std::max(deepest, depth);
                                 return true;
                             });
            return deepest;
        }

        std::size_t Expression::depthOf(std::size_t index) const
        {
            if (index >= nodes_.size())
            {
                throw std::out_of_range("Expression::depthOf: index out of range");
            }
            std::size_t result = 0;
            forEachWithDepth(nodes_,
                             [&](std::size_t i, std::size_t depth)
                             {
                                 result = depth;
                                 return i != index;
                             });
            return result;
        }

        Expression Expression::withSubtree(std::size_t index, const Expression &replacement) const
        {
            const std::size_t end = subtreeEnd(index);
            std::vector<Node> nodes;
            nodes.reserve(nodes_.size() - (end - index) + replacement.size());
            nodes.insert(nodes.end(), nodes_.begin(), nodes_.begin() + static_cast<std::ptrdiff_t>(index));
            nodes.insert(nodes.end(), replacement.nodes_.begin(), replacement.nodes_.end());
            nodes.insert(nodes.end(), nodes_.begin() + static_cast<std::ptrdiff_t>(end), nodes_.end());
            return Expression(std::move(nodes));
        }

        Expression Expression::withNode(std::size_t index, const Node &replacement) const
        {
            if (node(index).arity() != replacement.arity())
            {
                throw std::invalid_argument("Expression::withNode: replacement '" + replacement.toString() +
                                            "' has a different arity than '" + node(index).toString() + "'");
            }
            std::vector<Node> nodes = nodes_;
            nodes[index] = replacement;
            return Expression(std::move(nodes));
        }

        TerminalSet Expression::terminalsUsed() const
        {
            TerminalSet used;
            for (const Node &node : nodes_)
            {
                if (node.kind() == NodeKind::Terminal)
                {
                    used.insert(node.terminal());
                }
            }
            return used;
        }

        double Expression::evaluate(const double *terminals) const
        {
            // Reverse preorder is a postfix order in which an operator's first operand ends up on top of the
            // stack, so no recursion is needed.
            std::vector<double> stack;
            stack.reserve(nodes_.size());
            for (std::size_t i = nodes_.size(); i-- > 0;)
            {
                const Node &node = nodes_[i];
                switch (node.kind())
                {
                    case NodeKind::Terminal:
                        stack.push_back(saturate(terminals[index(node.terminal())]));
                        break;
                    case NodeKind::NamedConstant:
                    case NodeKind::Constant:
                        stack.push_back(node.value());
                        break;
                    case NodeKind::Operator:
                        if (node.arity() == 1)
                        {
                            stack.back() = applyUnary(node.op(), stack.back());
                        }
                        else
                        {
                            const double first = stack.back();
                            stack.pop_back();
                            stack.back() = applyBinary(node.op(), first, stack.back());
                        }
                        break;
                }
            }
            return stack.back();
        }

        Expression Expression::simplified() const
        {
            return simplify(*this);
        }

        std::string Expression::toString() const
        {
            return printExpression(*this);
        }
    }  // namespace heuristic
}  // namespace gitstar
