// Evaluation of the built-in heuristics against hand-computed values, and of compiled programs against the
// tree-walking reference.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/Program.h"

using namespace gitstar::heuristic;

namespace
{
    /** A reverse edge whose numbers make the built-ins easy to evaluate by hand. */
    struct Edge
    {
        double terminals[kTerminalCount];

        Edge()
        {
            set(Terminal::CostToComeSource, 1.0);
            set(Terminal::CostToComeTarget, 5.0);
            set(Terminal::CostToGoSource, 2.0);
            set(Terminal::CostToGoTarget, 3.0);
            set(Terminal::EdgeCost, 0.5);
            set(Terminal::EffortToGoSource, 4.0);
            set(Terminal::EdgeEffort, 5.0);
            set(Terminal::EffortToComeTarget, std::exp(2.0));
            set(Terminal::PotentialSource, 0.25);
            set(Terminal::PotentialTarget, 1.25);
            set(Terminal::ImportanceTarget, 3.0);
            set(Terminal::Dimension, 4.0);
            set(Terminal::SampleCount, 100.0);
        }

        void set(Terminal terminal, double value) { terminals[index(terminal)] = value; }
    };
}  // namespace

TEST(HeuristicEvaluate, EitKeyMatchesHandComputedValues)
{
    const Program eit = builtinHeuristic("eit").compile();
    ASSERT_EQ(eit.componentCount(), 3u);
    const Edge edge;
    double keys[3];
    eit.evaluate(edge.terminals, keys);
    EXPECT_EQ(keys[0], 7.5);                            // h_s + c_st + g_t = 2 + 0.5 + 5
    EXPECT_EQ(keys[1], 2.5);                            // h_s + c_st
    EXPECT_DOUBLE_EQ(keys[2], 9.0 + 7.38905609893065);  // e_s + e_st + dbar_t
}

TEST(HeuristicEvaluate, EitKeyWithUnknownEffortSortsLast)
{
    const Program eit = builtinHeuristic("eit").compile();
    Edge edge;
    edge.set(Terminal::EffortToGoSource, std::numeric_limits<double>::infinity());
    double keys[3];
    eit.evaluate(edge.terminals, keys);
    EXPECT_EQ(keys[0], 7.5);
    EXPECT_EQ(keys[2], kSaturationBound);
}

TEST(HeuristicEvaluate, PaperKeyMatchesHandComputedValues)
{
    const Program paper = builtinHeuristic("paper").compile();
    ASSERT_EQ(paper.componentCount(), 2u);
    const Edge edge;
    double keys[2];
    paper.evaluate(edge.terminals, keys);
    // k1 = (5 - pi) * ln(1 + |1.25 - 0.25|) / (1 + 3) = (5 - pi) * ln 2 / 4
    EXPECT_NEAR(keys[0], 0.3220374531240311, 1e-15);
    // k2 = sqrt(4 + 5) * ln(e^2) = 3 * 2
    EXPECT_NEAR(keys[1], 6.0, 1e-14);
}

TEST(HeuristicEvaluate, PaperKeyUsesProtectedLogOnZeroEffort)
{
    const Program paper = builtinHeuristic("paper").compile();
    Edge edge;
    edge.set(Terminal::EffortToComeTarget, 0.0);  // The start itself: log would be -inf.
    edge.set(Terminal::PotentialTarget, 0.25);    // Equal potentials: log(1 + 0) = 0.
    double keys[2];
    paper.evaluate(edge.terminals, keys);
    EXPECT_EQ(keys[0], 0.0);
    EXPECT_EQ(keys[1], 0.0);
}

TEST(HeuristicEvaluate, TerminalsUsedTellsWhichFeaturesToCompute)
{
    const Heuristic eit = builtinHeuristic("eit");
    EXPECT_FALSE(eit.terminalsUsed().needsPotential());
    EXPECT_FALSE(eit.terminalsUsed().needsImportance());
    EXPECT_EQ(eit.terminalsUsed().toString(), "g_t, h_s, c_st, e_s, e_st, dbar_t");
    const Heuristic paper = builtinHeuristic("paper");
    EXPECT_TRUE(paper.terminalsUsed().needsPotential());
    EXPECT_TRUE(paper.terminalsUsed().needsImportance());
    EXPECT_EQ(paper.terminalsUsed().size(), 7u);
    EXPECT_EQ(paper.compile().terminalsUsed(), paper.terminalsUsed());
    EXPECT_TRUE(parseHeuristic("U_s").terminalsUsed().needsPotential());
    EXPECT_FALSE(parseHeuristic("U_s").terminalsUsed().needsImportance());
    EXPECT_TRUE(parseHeuristic("1").terminalsUsed().empty());
}

TEST(HeuristicEvaluate, ProgramReadsOnlyTheTerminalsItUses)
{
    // Unused entries may hold garbage (here NaN); the result must not change.
    const Program program = parseHeuristic("(g_t - 1) / h_s").compile();
    double terminals[kTerminalCount];
    for (double &value : terminals)
    {
        value = std::numeric_limits<double>::quiet_NaN();
    }
    terminals[index(Terminal::CostToComeTarget)] = 7.0;
    terminals[index(Terminal::CostToGoSource)] = 2.0;
    double key = 0.0;
    program.evaluate(terminals, &key);
    EXPECT_EQ(key, 3.0);
}

TEST(HeuristicEvaluate, FusedOperandsKeepOperandOrder)
{
    // Leaf operands on either side of every binary operator, which the compiler fuses differently.
    const Edge edge;
    const char *texts[] = {"g_t - 1",
                           "1 - g_t",
                           "g_t / 2",
                           "2 / g_t",
                           "g_t - h_s",
                           "h_s - g_t",
                           "(g_t + 1) - h_s",
                           "h_s - (g_t + 1)",
                           "3 / (g_t + 1)",
                           "h_s / (g_t + 1)",
                           "min(1, g_t + 1)",
                           "max(g_t + 1, 1)",
                           "min(h_s, g_t * 2)",
                           "2 * (g_t - 1)",
                           "pi - (g_t * h_s)",
                           "(g_t - 1) * (h_s - 3)",
                           "e / (h_s - g_t) - (g_t - h_s) / pi"};
    for (const char *text : texts)
    {
        const Heuristic heuristic = parseHeuristic(text);
        double compiled = 0.0;
        heuristic.compile().evaluate(edge.terminals, &compiled);
        double reference = 0.0;
        heuristic.evaluate(edge.terminals, &reference);
        EXPECT_EQ(compiled, reference) << text;
    }
    double key = 0.0;
    parseHeuristic("1 - g_t").compile().evaluate(edge.terminals, &key);
    EXPECT_EQ(key, -4.0);
    parseHeuristic("2 / (h_s - 4)").compile().evaluate(edge.terminals, &key);
    EXPECT_EQ(key, -1.0);
}

TEST(HeuristicEvaluate, NativeKernelsEqualTheInterpreterBitForBit)
{
    std::mt19937_64 rng(5);
    const double kSpecial[] = {0.0,
                               -0.0,
                               1e-13,
                               1.0,
                               -1.0,
                               1e300,
                               -1e308,
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()};
    for (const std::string &name : builtinHeuristicNames())
    {
        const Heuristic heuristic = builtinHeuristic(name);
        const Program native = heuristic.compile();
        const Program interpreted = Program::compile(heuristic.components(), Program::Mode::Interpret);
        ASSERT_TRUE(native.isNative()) << name;
        ASSERT_FALSE(interpreted.isNative()) << name;
        for (int trial = 0; trial < 20000; ++trial)
        {
            double terminals[kTerminalCount];
            for (double &value : terminals)
            {
                value =
                    rng() % 5 == 0 ? kSpecial[rng() % 10] : std::uniform_real_distribution<double>(-50.0, 50.0)(rng);
            }
            double fast[kMaxComponents];
            double slow[kMaxComponents];
            native.evaluate(terminals, fast);
            interpreted.evaluate(terminals, slow);
            ASSERT_EQ(std::memcmp(fast, slow, heuristic.componentCount() * sizeof(double)), 0) << name;
        }
    }
    EXPECT_FALSE(parseHeuristic("(g_t, h_s)").compile().isNative());
    // Structurally different but equivalent texts are not recognised; that only costs speed.
    EXPECT_FALSE(parseHeuristic("(c_st + h_s + g_t, h_s + c_st, e_s + e_st + dbar_t)").compile().isNative());
}

TEST(HeuristicEvaluate, ProgramIsCompactAndShallow)
{
    const Program paper = Program::compile(builtinHeuristic("paper").components(), Program::Mode::Interpret);
    EXPECT_EQ(paper.instructionCount(), 14u) << paper.disassemble();
    EXPECT_LE(paper.stackDepth(), 3u) << paper.disassemble();
    EXPECT_NE(paper.disassemble().find("sub g_t 3.141592653589793\nsub U_t U_s\nabs top\n"), std::string::npos)
        << paper.disassemble();
}

TEST(HeuristicEvaluate, CompileRejectsBadComponentCountsAndOverDeepTrees)
{
    EXPECT_THROW(Program::compile({}), std::invalid_argument);
    EXPECT_THROW(Program::compile({Expression(), Expression(), Expression(), Expression()}), std::invalid_argument);
    Expression deep = Expression::terminal(Terminal::Dimension);
    for (std::size_t i = 0; i <= kMaxExpressionDepth; ++i)
    {
        deep = Expression::binary(Operator::Subtract, Expression::constant(1.0), deep);
    }
    EXPECT_THROW(Program::compile({deep}), std::length_error);
    EXPECT_NO_THROW(Program::compile({deep.subtree(2)}));
}

TEST(HeuristicEvaluate, DefaultProgramWritesNothing)
{
    const Program empty;
    EXPECT_EQ(empty.componentCount(), 0u);
    double key = 42.0;
    const double terminals[kTerminalCount] = {};
    empty.evaluate(terminals, &key);
    EXPECT_EQ(key, 42.0);
}
