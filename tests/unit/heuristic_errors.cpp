// Every malformed text fails with HeuristicParseError naming the 1-based column and what was expected.

#include <gtest/gtest.h>

#include <string>

#include "gitstar/planner/heuristic/Parser.h"

using namespace gitstar::heuristic;

namespace
{
    /** Parses `text`, which must fail, and returns the error. */
    HeuristicParseError errorOf(const std::string &text)
    {
        try
        {
            parseHeuristic(text);
        }
        catch (const HeuristicParseError &error)
        {
            return error;
        }
        ADD_FAILURE() << "'" << text << "' parsed without error";
        return HeuristicParseError(0, 0, "", "");
    }

    void expectError(const std::string &text, std::size_t column, const std::string &expected, const std::string &found)
    {
        const HeuristicParseError error = errorOf(text);
        EXPECT_EQ(error.column(), column) << text << ": " << error.what();
        EXPECT_EQ(error.expected(), expected) << text << ": " << error.what();
        EXPECT_EQ(error.found(), found) << text << ": " << error.what();
    }
}  // namespace

TEST(HeuristicErrors, MessageNamesColumnExpectationAndFinding)
{
    const HeuristicParseError error = errorOf("abs(U_t, U_s)");
    EXPECT_STREQ(error.what(), "parse error at column 8: expected ')' after argument list, got ','");
    EXPECT_EQ(error.line(), 1u);
}

TEST(HeuristicErrors, EmptyInput)
{
    expectError("", 1, "an expression", "end of input");
    expectError("   ", 4, "an expression", "end of input");
    expectError("# only a comment", 17, "an expression", "end of input");
    expectError("()", 2, "an expression", "')'");
}

TEST(HeuristicErrors, UnbalancedParentheses)
{
    expectError("(g_t + 1", 9, "')' to close the '(' at column 1", "end of input");
    expectError("g_t + 1)", 8, "an operator or end of input", "')'");
    // The comma sits inside the second '(', so this is an expression, not a tuple.
    expectError("((g_t, h_s)", 6, "')' to close the '(' at column 2", "','");
    expectError("(g_t, h_s", 10, "',' or ')' in the heuristic tuple", "end of input");
    expectError("plog(g_t", 9, "')' after argument list", "end of input");
}

TEST(HeuristicErrors, UnknownIdentifier)
{
    expectError("g_t + foo", 7,
                "a terminal (g_s, g_t, h_s, h_t, c_st, e_s, e_st, dbar_t, U_s, U_t, w_t, D, N), pi, e or a number",
                "unknown identifier 'foo'");
    // Terminal names are case-sensitive.
    expectError("G_T", 1,
                "a terminal (g_s, g_t, h_s, h_t, c_st, e_s, e_st, dbar_t, U_s, U_t, w_t, D, N), pi, e or a number",
                "unknown identifier 'G_T'");
}

TEST(HeuristicErrors, UnknownFunction)
{
    expectError("1 + exp(g_t)", 5, "a function (plog, log, psqrt, sqrt, abs, neg, min, max)", "unknown function 'exp'");
    expectError("g_t(1)", 1, "a function (plog, log, psqrt, sqrt, abs, neg, min, max)", "unknown function 'g_t'");
    expectError("plog + 1", 6, "'(' after the function name 'plog'", "'+'");
}

TEST(HeuristicErrors, WrongArity)
{
    expectError("min(g_t)", 8, "',' before the second argument of 'min'", "')'");
    expectError("max(g_t, h_s, 1)", 13, "')' after argument list", "','");
    expectError("abs(U_t, U_s)", 8, "')' after argument list", "','");
    expectError("neg()", 5, "an expression", "')'");
}

TEST(HeuristicErrors, TrailingGarbage)
{
    expectError("g_t h_s", 5, "an operator or end of input", "identifier 'h_s'");
    expectError("g_t + 1 2", 9, "an operator or end of input", "number '2'");
    expectError("(g_t, h_s) * 2", 12, "end of input after the heuristic tuple", "'*'");
    expectError("g_t @", 5, "an operator or end of input", "character '@'");
    expectError("g_t, h_s", 4, "an operator or end of input", "','");
    expectError(std::string("g_t \xff"), 5, "an operator or end of input", "byte 0xff");
}

TEST(HeuristicErrors, MoreThanThreeComponents)
{
    expectError("(g_t, h_s, e_s, dbar_t)", 15, "')' after at most 3 components", "','");
}

TEST(HeuristicErrors, EmptyComponent)
{
    expectError("(g_t, , h_s)", 7, "an expression", "','");
    expectError("(g_t, h_s,)", 11, "an expression", "')'");
    expectError("(, g_t)", 2, "an expression", "','");
}

TEST(HeuristicErrors, MissingOperand)
{
    expectError("g_t +", 6, "an expression", "end of input");
    expectError("g_t * / h_s", 7, "an expression", "'/'");
    expectError("-", 2, "an expression", "end of input");
}

TEST(HeuristicErrors, NumericLiteralOutOfRange)
{
    const std::string expected = "a number within +-1e300 that does not underflow to 0";
    expectError("g_t + 1e400", 7, expected, "number '1e400'");
    expectError("g_t + 1e301", 7, expected, "number '1e301'");
    expectError("-1e301", 2, expected, "number '1e301' (negated)");
    expectError("1e-400", 1, expected, "number '1e-400'");
    // The bound itself is fine.
    EXPECT_NO_THROW(parseHeuristic("-1e300 + 1e300"));
}

TEST(HeuristicErrors, TooDeep)
{
    // 65 nested plogs exceed the 64-level limit; 64 do not.
    std::string ok = "g_t";
    for (int i = 0; i < 64; ++i)
    {
        ok = "plog(" + ok + ")";
    }
    EXPECT_NO_THROW(parseHeuristic(ok));
    EXPECT_THROW(parseHeuristic("plog(" + ok + ")"), HeuristicParseError);
    // A long left-associative chain is deep as well.
    std::string chain = "g_t";
    for (int i = 0; i < 70; ++i)
    {
        chain += " + 1";
    }
    const HeuristicParseError error = errorOf(chain);
    EXPECT_EQ(error.expected(), "an expression at most 64 levels deep");
    // Redundant parentheses do not deepen the tree, but are bounded to protect the call stack.
    EXPECT_NO_THROW(parseHeuristic(std::string(200, '(') + "g_t" + std::string(200, ')')));
    const HeuristicParseError nesting = errorOf(std::string(100000, '(') + "g_t" + std::string(100000, ')'));
    EXPECT_EQ(nesting.expected(), "at most 256 nested levels");
}

TEST(HeuristicErrors, MultilineTextReportsLineAndColumn)
{
    const HeuristicParseError error = errorOf("# comment\n(g_t,\n  foo)");
    EXPECT_EQ(error.line(), 3u);
    EXPECT_EQ(error.column(), 3u);
    EXPECT_NE(std::string(error.what()).find("parse error at line 3, column 3: expected"), std::string::npos)
        << error.what();
}

TEST(HeuristicErrors, ParseExpressionRejectsTuples)
{
    EXPECT_THROW(parseExpression("(g_t, h_s)"), HeuristicParseError);
    EXPECT_NO_THROW(parseExpression("(g_t + h_s)"));
}
