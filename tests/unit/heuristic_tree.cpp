// The GP-facing tree API: preorder access, subtrees, replacement, depth, equality, hashing and node counts.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <unordered_set>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"

using namespace gitstar::heuristic;

TEST(HeuristicTree, PreorderNodesAndChildren)
{
    // Preorder: 0 '*', 1 '+', 2 g_t, 3 1, 4 plog, 5 h_s
    const Expression e = parseExpression("(g_t + 1) * plog(h_s)");
    ASSERT_EQ(e.size(), 6u);
    EXPECT_EQ(e.root().op(), Operator::Multiply);
    EXPECT_EQ(e.child(0, 0), 1u);
    EXPECT_EQ(e.child(0, 1), 4u);
    EXPECT_EQ(e.child(4, 0), 5u);
    EXPECT_EQ(e.subtreeEnd(1), 4u);
    EXPECT_EQ(e.subtreeEnd(0), 6u);
    EXPECT_EQ(e.parent(5), 4u);
    EXPECT_EQ(e.parent(3), 1u);
    EXPECT_EQ(e.parent(4), 0u);
    EXPECT_THROW(e.parent(0), std::out_of_range);
    EXPECT_THROW(e.child(2, 0), std::out_of_range);
    EXPECT_THROW(e.child(4, 1), std::out_of_range);
    EXPECT_THROW(e.node(6), std::out_of_range);
    EXPECT_EQ(e.subtree(1), parseExpression("g_t + 1"));
    EXPECT_EQ(e.subtree(4).toString(), "plog(h_s)");
}

TEST(HeuristicTree, DepthCountsEdges)
{
    EXPECT_EQ(parseExpression("g_t").depth(), 0u);
    EXPECT_EQ(parseExpression("g_t + 1").depth(), 1u);
    const Expression e = parseExpression("(g_t + 1) * plog(abs(h_s))");
    EXPECT_EQ(e.depth(), 3u);
    EXPECT_EQ(e.depthOf(0), 0u);
    EXPECT_EQ(e.depthOf(2), 2u);
    EXPECT_EQ(e.depthOf(6), 3u);
    EXPECT_EQ(builtinHeuristic("paper").depth(), 6u);
}

TEST(HeuristicTree, SubtreeReplacementIsCrossover)
{
    const Expression a = parseExpression("(g_t + 1) * plog(h_s)");
    const Expression b = parseExpression("min(U_s, w_t)");
    const Expression child = a.withSubtree(1, b.subtree(0));
    EXPECT_EQ(child.toString(), "min(U_s, w_t) * plog(h_s)");
    EXPECT_EQ(a.withSubtree(5, b).toString(), "(g_t + 1) * plog(min(U_s, w_t))");
    EXPECT_EQ(a.withSubtree(0, b), b);
    // The originals are untouched (value semantics).
    EXPECT_EQ(a.toString(), "(g_t + 1) * plog(h_s)");
}

TEST(HeuristicTree, NodeReplacementIsPointMutation)
{
    const Expression a = parseExpression("(g_t + 1) * plog(h_s)");
    EXPECT_EQ(a.withNode(1, Node::op(Operator::Max)).toString(), "max(g_t, 1) * plog(h_s)");
    EXPECT_EQ(a.withNode(4, Node::op(Operator::Negate)).toString(), "(g_t + 1) * neg(h_s)");
    EXPECT_EQ(a.withNode(3, Node::namedConstant(NamedConstant::Euler)).toString(), "(g_t + e) * plog(h_s)");
    EXPECT_THROW(a.withNode(1, Node::op(Operator::Abs)), std::invalid_argument);
    EXPECT_THROW(a.withNode(2, Node::op(Operator::Abs)), std::invalid_argument);
}

TEST(HeuristicTree, BuildersCheckArity)
{
    const Expression x = Expression::terminal(Terminal::CostToComeTarget);
    EXPECT_THROW(Expression::unary(Operator::Add, x), std::invalid_argument);
    EXPECT_THROW(Expression::binary(Operator::Log, x, x), std::invalid_argument);
    EXPECT_EQ(Expression::unary(Operator::Log, x).toString(), "plog(g_t)");
}

TEST(HeuristicTree, FromPreorderValidates)
{
    const Node plus = Node::op(Operator::Add);
    const Node gt = Node::terminal(Terminal::CostToComeTarget);
    EXPECT_EQ(Expression::fromPreorder({plus, gt, Node::constant(1)}).toString(), "g_t + 1");
    EXPECT_THROW(Expression::fromPreorder({}), std::invalid_argument);
    EXPECT_THROW(Expression::fromPreorder({plus, gt}), std::invalid_argument);
    EXPECT_THROW(Expression::fromPreorder({gt, gt}), std::invalid_argument);
}

TEST(HeuristicTree, ConstantsAreCanonical)
{
    EXPECT_EQ(Expression::constant(-0.0), Expression::constant(0.0));
    EXPECT_EQ(Expression::constant(std::numeric_limits<double>::infinity()).root().value(), kSaturationBound);
    EXPECT_EQ(Expression::constant(std::numeric_limits<double>::quiet_NaN()).root().value(), kSaturationBound);
    EXPECT_EQ(Expression().toString(), "0");
    // pi the named constant is not the number that equals it.
    EXPECT_NE(parseExpression("pi"), Expression::constant(3.141592653589793));
}

TEST(HeuristicTree, EqualityIsStructural)
{
    EXPECT_EQ(parseHeuristic("(g_t + 1, h_s)"), parseHeuristic("((g_t) + 1.0, (h_s))"));
    EXPECT_NE(parseHeuristic("g_t + 1"), parseHeuristic("1 + g_t"));
    EXPECT_NE(parseHeuristic("(g_t, h_s)"), parseHeuristic("(h_s, g_t)"));
    EXPECT_NE(parseHeuristic("(g_t, h_s)"), parseHeuristic("(g_t, h_s, 0)"));
}

TEST(HeuristicTree, HashIsStableAndDistinguishes)
{
    const Heuristic paper = builtinHeuristic("paper");
    EXPECT_EQ(paper.hash(), parseHeuristic(paper.toString()).hash());
    EXPECT_EQ(paper.hash(), fnv1a64(paper.toString()));
    // Stable across runs and platforms: pinned values.
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(parseHeuristic("g_t").hash(), fnv1a64("g_t"));
    EXPECT_NE(paper.hash(), builtinHeuristic("eit").hash());
    EXPECT_NE(parseHeuristic("g_t + 1").hash(), parseHeuristic("1 + g_t").hash());
    EXPECT_NE(parseHeuristic("(g_t, h_s)").hash(), parseHeuristic("(h_s, g_t)").hash());

    std::unordered_set<Heuristic> cache;
    cache.insert(paper);
    cache.insert(parseHeuristic(paper.toString()));
    cache.insert(builtinHeuristic("eit"));
    EXPECT_EQ(cache.size(), 2u);
}

TEST(HeuristicTree, NodeCountsAreTheSizePenalty)
{
    EXPECT_EQ(parseHeuristic("g_t").nodeCount(), 1u);
    EXPECT_EQ(parseHeuristic("-2").nodeCount(), 1u);
    EXPECT_EQ(parseHeuristic("neg(2)").nodeCount(), 2u);
    EXPECT_EQ(parseHeuristic("(g_t, h_s + 1, min(e_s, pi))").nodeCount(), 1u + 3u + 3u);
    EXPECT_EQ(builtinHeuristic("eit").nodeCount(), 13u);
    EXPECT_EQ(builtinHeuristic("paper").nodeCount(), 22u);
}

TEST(HeuristicTree, HeuristicComponentsAndReplacement)
{
    const Heuristic eit = builtinHeuristic("eit");
    const Heuristic changed = eit.withComponent(1, parseExpression("w_t"));
    EXPECT_EQ(changed.toString(), "(h_s + c_st + g_t, w_t, e_s + e_st + dbar_t)");
    EXPECT_TRUE(changed.terminalsUsed().needsImportance());
    EXPECT_THROW(eit.withComponent(3, parseExpression("w_t")), std::out_of_range);
    EXPECT_THROW(Heuristic(std::vector<Expression>{}), std::invalid_argument);
    EXPECT_THROW(Heuristic(std::vector<Expression>(4)), std::invalid_argument);
}
