// Garbage in, HeuristicParseError out: random bytes, token soup and truncated or mutated valid texts never
// crash the parser and never make it throw anything else. Whatever parses must round-trip and evaluate.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"

using namespace gitstar::heuristic;

namespace
{
    enum class Outcome
    {
        Parsed,
        Rejected,
    };

    /** Parses `text`; fails the test on any exception other than HeuristicParseError, and checks that an
        accepted text round-trips and evaluates to finite keys. */
    Outcome check(const std::string &text)
    {
        try
        {
            const Heuristic heuristic = parseHeuristic(text);
            const std::string printed = heuristic.toString();
            const Heuristic again = parseHeuristic(printed);
            EXPECT_EQ(again, heuristic) << text;
            EXPECT_EQ(again.toString(), printed) << text;
            const double terminals[kTerminalCount] = {1, -2, 0, 1e308, 3, 0.5, -0.25, 7, 1e-13, 2, 9, 4, 100};
            double keys[kMaxComponents];
            heuristic.compile().evaluate(terminals, keys);
            for (std::size_t k = 0; k < heuristic.componentCount(); ++k)
            {
                EXPECT_TRUE(std::isfinite(keys[k])) << text;
            }
            return Outcome::Parsed;
        }
        catch (const HeuristicParseError &error)
        {
            EXPECT_GE(error.column(), 1u) << text;
            EXPECT_GE(error.line(), 1u) << text;
            return Outcome::Rejected;
        }
        catch (const std::exception &error)
        {
            ADD_FAILURE() << "unexpected exception for '" << text << "': " << error.what();
        }
        catch (...)
        {
            ADD_FAILURE() << "unexpected non-standard exception for '" << text << "'";
        }
        return Outcome::Rejected;
    }

    std::vector<std::string> validTexts()
    {
        std::vector<std::string> texts;
        for (const std::string &name : builtinHeuristicNames())
        {
            texts.push_back(*builtinHeuristicText(name));
        }
        texts.push_back("(max(min(g_s, -2.5e-3), neg(N / D)), plog(psqrt(abs(h_t - e))) * 1e10)");
        texts.push_back("# comment\n(g_t,\n sqrt(log(e_st)) - -1)\n");
        return texts;
    }
}  // namespace

TEST(HeuristicFuzz, RandomBytesNeverCrash)
{
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> length(0, 64);
    for (int i = 0; i < 4000; ++i)
    {
        std::string text(static_cast<std::size_t>(length(rng)), '\0');
        for (char &c : text)
        {
            c = static_cast<char>(byte(rng));
        }
        check(text);
    }
}

TEST(HeuristicFuzz, TokenSoupNeverCrashesAndSometimesParses)
{
    const char *pieces[] = {"g_t", "h_s", "U_s", "w_t", "pi", "e",  "1",    "0",     "-2.5", "1e400", "(",
                            ")",   ",",   "+",   "-",   "*",  "/",  "plog", "psqrt", "sqrt", "abs",   "min",
                            "max", "neg", "foo", " ",   "#",  "\n", ".5",   "2e",    "E",    "_"};
    std::mt19937 rng(12);
    std::uniform_int_distribution<std::size_t> piece(0, sizeof(pieces) / sizeof(pieces[0]) - 1);
    std::uniform_int_distribution<int> length(0, 30);
    int parsed = 0;
    for (int i = 0; i < 6000; ++i)
    {
        std::string text;
        const int n = length(rng);
        for (int k = 0; k < n; ++k)
        {
            text += pieces[piece(rng)];
        }
        parsed += check(text) == Outcome::Parsed ? 1 : 0;
    }
    EXPECT_GT(parsed, 0);
}

TEST(HeuristicFuzz, TruncationsOfValidTextsNeverCrash)
{
    for (const std::string &text : validTexts())
    {
        ASSERT_EQ(check(text), Outcome::Parsed) << text;
        for (std::size_t length = 0; length < text.size(); ++length)
        {
            check(text.substr(0, length));
            check(text.substr(length));
        }
    }
}

TEST(HeuristicFuzz, MutationsOfValidTextsNeverCrash)
{
    std::mt19937 rng(13);
    const std::string alphabet = "()+-*/,.eE0123456789_ gtshcUwDNpi#\n\x80";
    std::uniform_int_distribution<std::size_t> symbol(0, alphabet.size() - 1);
    for (const std::string &valid : validTexts())
    {
        std::uniform_int_distribution<std::size_t> position(0, valid.size() - 1);
        for (int i = 0; i < 1000; ++i)
        {
            std::string text = valid;
            const int edits = 1 + static_cast<int>(rng() % 3);
            for (int k = 0; k < edits && !text.empty(); ++k)
            {
                const std::size_t at = position(rng) % text.size();
                switch (rng() % 3)
                {
                    case 0:
                        text[at] = alphabet[symbol(rng)];
                        break;
                    case 1:
                        text.erase(at, 1);
                        break;
                    default:
                        text.insert(at, 1, alphabet[symbol(rng)]);
                        break;
                }
            }
            check(text);
        }
    }
}

TEST(HeuristicFuzz, PathologicalNestingIsRejectedNotOverflowed)
{
    EXPECT_EQ(check(std::string(200000, '(')), Outcome::Rejected);
    EXPECT_EQ(check(std::string(200000, '-') + "g_t"), Outcome::Rejected);
    std::string calls;
    for (int i = 0; i < 50000; ++i)
    {
        calls += "abs(";
    }
    EXPECT_EQ(check(calls + "1"), Outcome::Rejected);
    EXPECT_EQ(check(std::string(200000, ')')), Outcome::Rejected);
    EXPECT_EQ(check(std::string(200000, ',')), Outcome::Rejected);
}
