// Parsing and canonical printing of G-heuristic text: the paper's expression, precedence, associativity,
// constants, aliases and round trips.

#include <gtest/gtest.h>

#include <string>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/Printer.h"

using namespace gitstar::heuristic;

namespace
{
    const char *const kPaperText =
        "((g_t - pi) * plog(1 + abs(U_t - U_s)) / (1 + w_t), psqrt(e_s + e_st) * plog(dbar_t))";

    Expression t(Terminal terminal)
    {
        return Expression::terminal(terminal);
    }

    Expression c(double value)
    {
        return Expression::constant(value);
    }

    Expression bin(Operator op, const Expression &a, const Expression &b)
    {
        return Expression::binary(op, a, b);
    }

    Expression un(Operator op, const Expression &a)
    {
        return Expression::unary(op, a);
    }

    std::string reprint(const std::string &text)
    {
        return parseHeuristic(text).toString();
    }
}  // namespace

TEST(HeuristicParse, PaperExpressionHasTheExpectedStructure)
{
    const Heuristic paper = parseHeuristic(kPaperText);
    ASSERT_EQ(paper.componentCount(), 2u);

    const Expression pi = Expression::namedConstant(NamedConstant::Pi);
    const Expression k1 =
        bin(Operator::Divide,
            bin(Operator::Multiply, bin(Operator::Subtract, t(Terminal::CostToComeTarget), pi),
                un(Operator::Log, bin(Operator::Add, c(1),
                                      un(Operator::Abs, bin(Operator::Subtract, t(Terminal::PotentialTarget),
                                                            t(Terminal::PotentialSource)))))),
            bin(Operator::Add, c(1), t(Terminal::ImportanceTarget)));
    const Expression k2 =
        bin(Operator::Multiply,
            un(Operator::Sqrt, bin(Operator::Add, t(Terminal::EffortToGoSource), t(Terminal::EdgeEffort))),
            un(Operator::Log, t(Terminal::EffortToComeTarget)));
    EXPECT_EQ(paper.component(0), k1);
    EXPECT_EQ(paper.component(1), k2);
    EXPECT_EQ(paper.toString(), kPaperText);
    EXPECT_EQ(paper.component(0).size(), 15u);
    EXPECT_EQ(paper.component(1).size(), 7u);
    EXPECT_EQ(paper.nodeCount(), 22u);
}

TEST(HeuristicParse, BuiltinsAreCanonicalText)
{
    for (const std::string &name : builtinHeuristicNames())
    {
        const std::string text = *builtinHeuristicText(name);
        EXPECT_EQ(reprint(text), text) << name;
    }
    EXPECT_EQ(builtinHeuristic("paper"), parseHeuristic(kPaperText));
    EXPECT_EQ(builtinHeuristic("eit").nodeCount(), 13u);
}

TEST(HeuristicParse, SqrtAndLogAliasesPrintCanonically)
{
    EXPECT_EQ(reprint("sqrt(e_s + e_st) * log(dbar_t)"), "psqrt(e_s + e_st) * plog(dbar_t)");
    EXPECT_EQ(parseExpression("sqrt(N)"), parseExpression("psqrt(N)"));
    EXPECT_EQ(parseExpression("log(N)"), parseExpression("plog(N)"));
}

TEST(HeuristicParse, MultiplicationBindsTighterThanAddition)
{
    const Expression expected =
        bin(Operator::Add, t(Terminal::CostToGoSource), bin(Operator::Multiply, t(Terminal::EdgeCost), c(2)));
    EXPECT_EQ(parseExpression("h_s + c_st * 2"), expected);
    EXPECT_EQ(parseExpression("h_s+c_st*2"), expected);
    EXPECT_EQ(reprint("(h_s + c_st) * 2"), "(h_s + c_st) * 2");
    EXPECT_EQ(reprint("h_s + (c_st * 2)"), "h_s + c_st * 2");
}

TEST(HeuristicParse, OperatorsAreLeftAssociative)
{
    const Expression a = t(Terminal::CostToComeSource);
    const Expression b = t(Terminal::CostToComeTarget);
    const Expression cc = t(Terminal::EdgeCost);
    EXPECT_EQ(parseExpression("g_s - g_t - c_st"), bin(Operator::Subtract, bin(Operator::Subtract, a, b), cc));
    EXPECT_EQ(parseExpression("g_s / g_t / c_st"), bin(Operator::Divide, bin(Operator::Divide, a, b), cc));
    EXPECT_EQ(parseExpression("g_s / g_t * c_st"), bin(Operator::Multiply, bin(Operator::Divide, a, b), cc));
    // Right-nested operands of equal precedence keep their parentheses, left-nested ones lose them.
    EXPECT_EQ(reprint("g_s - (g_t - c_st)"), "g_s - (g_t - c_st)");
    EXPECT_EQ(reprint("g_s + (g_t + c_st)"), "g_s + (g_t + c_st)");
    EXPECT_EQ(reprint("(g_s - g_t) - c_st"), "g_s - g_t - c_st");
    EXPECT_EQ(reprint("g_s / (g_t * c_st)"), "g_s / (g_t * c_st)");
    EXPECT_EQ(reprint("((((g_s))))"), "g_s");
}

TEST(HeuristicParse, NumericConstantsRoundTripExactly)
{
    EXPECT_EQ(parseExpression("0.5").root().value(), 0.5);
    EXPECT_EQ(parseExpression(".5").root().value(), 0.5);
    EXPECT_EQ(parseExpression("5.").root().value(), 5.0);
    EXPECT_EQ(parseExpression("-2.25e-3").root().value(), -2.25e-3);
    EXPECT_EQ(parseExpression("1E+20").root().value(), 1e20);
    EXPECT_EQ(parseExpression("1e300").root().value(), 1e300);
    EXPECT_EQ(reprint("0.1"), "0.1");
    EXPECT_EQ(reprint("-2.25e-3"), "-0.00225");
    EXPECT_EQ(reprint("1e20"), "1e+20");
    // A value that needs all 17 significant digits.
    const double awkward = 0.1 + 0.2;
    const Expression e = Expression::constant(awkward);
    EXPECT_EQ(parseExpression(e.toString()).root().value(), awkward);
    // Negative zero is stored as zero.
    EXPECT_EQ(reprint("-0"), "0");
}

TEST(HeuristicParse, PrefixMinusOnLiteralIsNegativeConstantOtherwiseNeg)
{
    EXPECT_EQ(parseExpression("-2"), c(-2));
    EXPECT_EQ(parseExpression("- 2"), c(-2));
    EXPECT_EQ(parseExpression("-g_t"), un(Operator::Negate, t(Terminal::CostToComeTarget)));
    EXPECT_EQ(parseExpression("-(2)"), un(Operator::Negate, c(2)));
    EXPECT_EQ(parseExpression("--2"), un(Operator::Negate, c(-2)));
    // Unary minus binds tighter than '*', as in C.
    EXPECT_EQ(parseExpression("-g_t * 2"),
              bin(Operator::Multiply, un(Operator::Negate, t(Terminal::CostToComeTarget)), c(2)));
    EXPECT_EQ(reprint("-g_t * 2"), "neg(g_t) * 2");
    EXPECT_EQ(reprint("g_t - -2"), "g_t - -2");
    EXPECT_EQ(reprint("g_t*-2"), "g_t * -2");
    EXPECT_EQ(reprint("-2 * g_t"), "-2 * g_t");
    EXPECT_EQ(reprint("neg(-2)"), "neg(-2)");
}

TEST(HeuristicParse, NamedConstantsAndTerminals)
{
    EXPECT_EQ(parseExpression("pi").root().kind(), NodeKind::NamedConstant);
    EXPECT_EQ(parseExpression("e").root().namedConstant(), NamedConstant::Euler);
    EXPECT_EQ(parseExpression("e_s").root().terminal(), Terminal::EffortToGoSource);
    // "2e" is the number 2 followed by the constant e, which is not a valid expression; "2*e" is.
    EXPECT_THROW(parseExpression("2e"), HeuristicParseError);
    EXPECT_EQ(reprint("2*e"), "2 * e");
    const char *names[] = {"g_s", "g_t", "h_s", "h_t", "c_st", "e_s", "e_st", "dbar_t", "U_s", "U_t", "w_t", "D", "N"};
    for (std::size_t i = 0; i < kTerminalCount; ++i)
    {
        EXPECT_EQ(parseExpression(names[i]).root().terminal(), static_cast<Terminal>(i)) << names[i];
        EXPECT_EQ(terminalName(static_cast<Terminal>(i)), std::string(names[i]));
    }
}

TEST(HeuristicParse, TuplesOfOneToThreeComponents)
{
    EXPECT_EQ(parseHeuristic("g_t").componentCount(), 1u);
    EXPECT_EQ(parseHeuristic("(g_t)").componentCount(), 1u);
    EXPECT_EQ(parseHeuristic("(g_t, h_s)").componentCount(), 2u);
    EXPECT_EQ(parseHeuristic("(g_t, h_s, min(e_s, e_st))").componentCount(), 3u);
    // A parenthesised first operand is not a tuple.
    EXPECT_EQ(parseHeuristic("(g_t + 1) * 2").componentCount(), 1u);
    EXPECT_EQ(reprint("(g_t + 1) * 2"), "(g_t + 1) * 2");
    EXPECT_EQ(reprint("(min(g_t, 1), 2)"), "(min(g_t, 1), 2)");
    EXPECT_EQ(reprint("(g_t)"), "g_t");
}

TEST(HeuristicParse, WhitespaceNewlinesAndCommentsAreIgnored)
{
    const std::string text = "# a comment line\n(g_t,   # first key\n\th_s)\n";
    EXPECT_EQ(reprint(text), "(g_t, h_s)");
}

TEST(HeuristicParse, EveryOperatorPrintsAndParsesBack)
{
    const char *texts[] = {"g_s + g_t",
                           "g_s - g_t",
                           "g_s * g_t",
                           "g_s / g_t",
                           "plog(g_s)",
                           "psqrt(g_s)",
                           "abs(g_s)",
                           "min(g_s, g_t)",
                           "max(g_s, g_t)",
                           "neg(g_s)",
                           "max(min(1, abs(neg(U_s))), plog(psqrt(D / N)))"};
    for (const char *text : texts)
    {
        EXPECT_EQ(reprint(text), text);
        const Heuristic once = parseHeuristic(text);
        EXPECT_EQ(parseHeuristic(once.toString()), once);
    }
}
