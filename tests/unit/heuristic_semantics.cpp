// Randomised checks over many generated trees: compiled programs equal the tree-walking reference bit for
// bit, simplify() never changes a value, and print/parse round trips are exact.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <unordered_map>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/Simplifier.h"

using namespace gitstar::heuristic;

namespace
{
    /** Random trees over the whole primitive set, biased towards the patterns simplify() rewrites (repeated
        operands, the constants 0, 1 and -1) and towards values at the protection edges. */
    class RandomTrees
    {
    public:
        explicit RandomTrees(std::uint64_t seed) : rng_(seed) {}

        Expression tree(int depth)
        {
            if (depth == 0 || chance(0.25))
            {
                return leaf();
            }
            const auto op = static_cast<Operator>(uniform(kOperatorCount));
            if (arity(op) == 1)
            {
                return Expression::unary(op, tree(depth - 1));
            }
            Expression left = tree(depth - 1);
            Expression right = chance(0.2) ? left : tree(depth - 1);
            return Expression::binary(op, left, right);
        }

        Heuristic heuristic(int depth)
        {
            std::vector<Expression> components(1 + uniform(kMaxComponents));
            for (Expression &component : components)
            {
                component = tree(depth);
            }
            return Heuristic(std::move(components));
        }

        /** A terminal vector mixing ordinary values with zeros, tiny, huge, infinite and NaN entries. */
        std::vector<double> terminals()
        {
            static const double kSpecial[] = {0.0,
                                              -0.0,
                                              1e-13,
                                              -1e-13,
                                              1e-12,
                                              1.0,
                                              -1.0,
                                              1e300,
                                              1e308,
                                              -1e308,
                                              std::numeric_limits<double>::infinity(),
                                              -std::numeric_limits<double>::infinity(),
                                              std::numeric_limits<double>::quiet_NaN()};
            std::vector<double> values(kTerminalCount);
            for (double &value : values)
            {
                if (chance(0.2))
                {
                    value = kSpecial[uniform(sizeof(kSpecial) / sizeof(kSpecial[0]))];
                }
                else
                {
                    value = std::uniform_real_distribution<double>(-20.0, 20.0)(rng_);
                }
            }
            return values;
        }

    private:
        Expression leaf()
        {
            const double r = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
            if (r < 0.55)
            {
                return Expression::terminal(static_cast<Terminal>(uniform(kTerminalCount)));
            }
            if (r < 0.65)
            {
                return Expression::namedConstant(chance(0.5) ? NamedConstant::Pi : NamedConstant::Euler);
            }
            static const double kConstants[] = {0.0, 1.0, -1.0, 2.0, 0.5, -2.5, 1e-13, 1e-12, 1e300, -1e300, 0.1};
            if (r < 0.9)
            {
                return Expression::constant(kConstants[uniform(sizeof(kConstants) / sizeof(kConstants[0]))]);
            }
            return Expression::constant(std::uniform_real_distribution<double>(-1e3, 1e3)(rng_));
        }

        std::size_t uniform(std::size_t count)
        {
            return std::uniform_int_distribution<std::size_t>(0, count - 1)(rng_);
        }

        bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }

        std::mt19937_64 rng_;
    };

    bool sameBits(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof(double)) == 0;
    }

    constexpr int kTrees = 3000;
    constexpr int kVectorsPerTree = 12;
}  // namespace

TEST(HeuristicSemantics, CompiledProgramEqualsTreeWalkBitForBit)
{
    RandomTrees random(1);
    for (int i = 0; i < kTrees; ++i)
    {
        const Heuristic heuristic = random.heuristic(5);
        const Program program = heuristic.compile();
        ASSERT_EQ(program.componentCount(), heuristic.componentCount());
        ASSERT_EQ(program.terminalsUsed(), heuristic.terminalsUsed());
        for (int v = 0; v < kVectorsPerTree; ++v)
        {
            const std::vector<double> terminals = random.terminals();
            double compiled[kMaxComponents];
            double reference[kMaxComponents];
            program.evaluate(terminals.data(), compiled);
            heuristic.evaluate(terminals.data(), reference);
            for (std::size_t k = 0; k < heuristic.componentCount(); ++k)
            {
                ASSERT_TRUE(std::isfinite(compiled[k]) && std::fabs(compiled[k]) <= kSaturationBound)
                    << heuristic.toString();
                ASSERT_TRUE(sameBits(compiled[k], reference[k]))
                    << heuristic.toString() << " key " << k << ": " << compiled[k] << " vs " << reference[k] << "\n"
                    << program.disassemble();
            }
        }
    }
}

TEST(HeuristicSemantics, SimplifyPreservesValuesAndNeverGrows)
{
    RandomTrees random(2);
    std::size_t before = 0;
    std::size_t after = 0;
    for (int i = 0; i < kTrees; ++i)
    {
        const Expression original = random.tree(5);
        const Expression simple = simplify(original);
        before += original.size();
        after += simple.size();
        ASSERT_LE(simple.size(), original.size()) << original.toString() << " -> " << simple.toString();
        ASSERT_LE(simple.depth(), original.depth()) << original.toString() << " -> " << simple.toString();
        ASSERT_EQ(simplify(simple), simple) << "not idempotent: " << original.toString();
        for (int v = 0; v < kVectorsPerTree; ++v)
        {
            const std::vector<double> terminals = random.terminals();
            // == rather than bit equality: the only permitted difference is the sign of a zero.
            ASSERT_EQ(simple.evaluate(terminals.data()), original.evaluate(terminals.data()))
                << original.toString() << " -> " << simple.toString();
        }
    }
    // The generator is biased towards simplifiable patterns, so something must have been removed.
    EXPECT_LT(after, before);
}

TEST(HeuristicSemantics, SimplifyAppliesTheDocumentedRewrites)
{
    const auto simplified = [](const char *text) { return parseExpression(text).simplified().toString(); };
    EXPECT_EQ(simplified("g_t + 0"), "g_t");
    EXPECT_EQ(simplified("0 + g_t"), "g_t");
    EXPECT_EQ(simplified("g_t - 0"), "g_t");
    EXPECT_EQ(simplified("g_t * 1"), "g_t");
    EXPECT_EQ(simplified("1 * g_t"), "g_t");
    EXPECT_EQ(simplified("g_t / 1"), "g_t");
    EXPECT_EQ(simplified("g_t * 0"), "0");
    EXPECT_EQ(simplified("(g_t + h_s) - (g_t + h_s)"), "0");
    EXPECT_EQ(simplified("plog(U_s) / plog(U_s)"), "1");
    EXPECT_EQ(simplified("neg(neg(w_t))"), "w_t");
    EXPECT_EQ(simplified("g_t + neg(h_s)"), "g_t - h_s");
    EXPECT_EQ(simplified("g_t - neg(h_s)"), "g_t + h_s");
    EXPECT_EQ(simplified("abs(neg(abs(g_t)))"), "abs(g_t)");
    EXPECT_EQ(simplified("psqrt(abs(g_t))"), "psqrt(g_t)");
    EXPECT_EQ(simplified("abs(psqrt(g_t))"), "psqrt(g_t)");
    EXPECT_EQ(simplified("min(g_t, g_t) + max(h_s, h_s)"), "g_t + h_s");
    EXPECT_EQ(simplified("g_t * (2 + 3)"), "g_t * 5");
    EXPECT_EQ(simplified("g_t * -1"), "neg(g_t)");
    EXPECT_EQ(simplified("0 - g_t"), "neg(g_t)");
    EXPECT_EQ(simplified("plog(0) + psqrt(-4) + 1 / 0"), "3");  // 0 + 2 + 1 under protection.
    EXPECT_EQ(simplified("(pi - pi) * g_t"), "0");
    // Not exact, so not applied.
    EXPECT_EQ(simplified("0 / g_t"), "0 / g_t");
    EXPECT_EQ(simplified("g_t + g_t"), "g_t + g_t");
    EXPECT_EQ(simplified("plog(g_t * h_s)"), "plog(g_t * h_s)");
    EXPECT_EQ(simplified("psqrt(g_t) * psqrt(g_t)"), "psqrt(g_t) * psqrt(g_t)");
    // The paper's heuristic is already simple.
    const Heuristic paper =
        parseHeuristic("((g_t - pi) * plog(1 + abs(U_t - U_s)) / (1 + w_t), psqrt(e_s + e_st) * plog(dbar_t))");
    EXPECT_EQ(paper.simplified(), paper);
}

TEST(HeuristicSemantics, PrintParseRoundTripsOnRandomTrees)
{
    RandomTrees random(3);
    std::unordered_map<std::uint64_t, std::string> seen;
    for (int i = 0; i < kTrees; ++i)
    {
        const Heuristic heuristic = random.heuristic(5);
        const std::string text = heuristic.toString();
        const Heuristic parsed = parseHeuristic(text);
        ASSERT_EQ(parsed, heuristic) << text;
        ASSERT_EQ(parsed.toString(), text);
        ASSERT_EQ(parsed.hash(), heuristic.hash());
        // No two different texts share a hash.
        const auto inserted = seen.emplace(heuristic.hash(), text);
        ASSERT_EQ(inserted.first->second, text);
    }
    EXPECT_GT(seen.size(), static_cast<std::size_t>(kTrees) / 2);
}
