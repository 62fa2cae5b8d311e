#include "gitstar/planner/heuristic/Simplifier.h"

#include <utility>

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            bool isConstantLeaf(const Expression &x)
            {
                return x.size() == 1 && x.root().isConstant();
            }

            /** True if x is the numeric constant `value` (pi and e never equal the small integers tested). */
            bool isConstant(const Expression &x, double value)
            {
                return x.size() == 1 && x.root().kind() == NodeKind::Constant && x.root().value() == value;
            }

            bool rootIs(const Expression &x, Operator op)
            {
                return x.root().kind() == NodeKind::Operator && x.root().op() == op;
            }

            /** The operand of a unary root. */
            Expression operand(const Expression &x)
            {
                return x.subtree(1);
            }

            Expression rewriteUnary(Operator op, const Expression &a)
            {
                if (isConstantLeaf(a))
                {
                    return Expression::constant(applyUnary(op, a.root().value()));
                }
                switch (op)
                {
                    case Operator::Negate:
                        if (rootIs(a, Operator::Negate))
                        {
                            return operand(a);
                        }
                        break;
                    case Operator::Abs:
                        if (rootIs(a, Operator::Abs) || rootIs(a, Operator::Sqrt))
                        {
                            return a;  // Already non-negative.
                        }
                        if (rootIs(a, Operator::Negate))
                        {
                            return rewriteUnary(Operator::Abs, operand(a));
                        }
                        break;
                    case Operator::Sqrt:
                        if (rootIs(a, Operator::Abs) || rootIs(a, Operator::Negate))
                        {
                            return rewriteUnary(Operator::Sqrt, operand(a));  // psqrt takes |x| itself.
                        }
                        break;
                    default:
                        break;
                }
                return Expression::unary(op, a);
            }

            Expression rewriteBinary(Operator op, const Expression &a, const Expression &b)
            {
                if (isConstantLeaf(a) && isConstantLeaf(b))
                {
                    return Expression::constant(applyBinary(op, a.root().value(), b.root().value()));
                }
                switch (op)
                {
                    case Operator::Add:
                        if (isConstant(b, 0.0))
                        {
                            return a;
                        }
                        if (isConstant(a, 0.0))
                        {
                            return b;
                        }
                        if (rootIs(b, Operator::Negate))
                        {
                            return rewriteBinary(Operator::Subtract, a, operand(b));
                        }
                        if (rootIs(a, Operator::Negate))
                        {
                            // -x + y and y - x both round y + (-x).
                            return rewriteBinary(Operator::Subtract, b, operand(a));
                        }
                        break;
                    case Operator::Subtract:
                        if (isConstant(b, 0.0))
                        {
                            return a;
                        }
                        if (a == b)
                        {
                            return Expression::constant(0.0);  // Values are finite, so x - x is exactly 0.
                        }
                        if (isConstant(a, 0.0))
                        {
                            return rewriteUnary(Operator::Negate, b);
                        }
                        if (rootIs(b, Operator::Negate))
                        {
                            return rewriteBinary(Operator::Add, a, operand(b));
                        }
                        break;
                    case Operator::Multiply:
                        if (isConstant(b, 1.0))
                        {
                            return a;
                        }
                        if (isConstant(a, 1.0))
                        {
                            return b;
                        }
                        if (isConstant(a, 0.0) || isConstant(b, 0.0))
                        {
                            return Expression::constant(0.0);  // Values are finite, so x * 0 is a zero.
                        }
                        if (isConstant(b, -1.0))
                        {
                            return rewriteUnary(Operator::Negate, a);
                        }
                        if (isConstant(a, -1.0))
                        {
                            return rewriteUnary(Operator::Negate, b);
                        }
                        break;
                    case Operator::Divide:
                        if (isConstant(b, 1.0))
                        {
                            return a;
                        }
                        if (isConstant(b, -1.0))
                        {
                            return rewriteUnary(Operator::Negate, a);
                        }
                        if (a == b)
                        {
                            return Expression::constant(1.0);  // Exactly 1, or 1 by protection near zero.
                        }
                        break;
                    case Operator::Min:
                    case Operator::Max:
                        if (a == b)
                        {
                            return a;
                        }
                        break;
                    default:
                        break;
                }
                return Expression::binary(op, a, b);
            }

            Expression simplifyAt(const Expression &expression, std::size_t index)
            {
                const Node &node = expression.node(index);
                if (node.isLeaf())
                {
                    return expression.subtree(index);
                }
                const Expression first = simplifyAt(expression, index + 1);
                if (node.arity() == 1)
                {
                    return rewriteUnary(node.op(), first);
                }
                const Expression second = simplifyAt(expression, expression.child(index, 1));
                return rewriteBinary(node.op(), first, second);
            }
        }  // namespace

        Expression simplify(const Expression &expression)
        {
            // One bottom-up pass already re-simplifies every node it rewrites; repeating until nothing changes
            // is a cheap guarantee that simplify() is idempotent.
            Expression current = simplifyAt(expression, 0);
            while (true)
            {
                Expression again = simplifyAt(current, 0);
                if (again == current)
                {
                    return current;
                }
                current = std::move(again);
            }
        }
    }  // namespace heuristic
}  // namespace gitstar
