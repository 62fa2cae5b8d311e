#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/heuristic/Heuristic.h"

namespace gitstar
{
    namespace heuristic
    {
        /** The only exception the parser throws (besides std::bad_alloc). what() reads
            "parse error at column 12: expected ')' after argument list, got ','", or
            "parse error at line 3, column 5: ..." when the text spans several lines. */
        class HeuristicParseError : public std::invalid_argument
        {
        public:
            /** `multiline` selects the "line L, column C" form of the message. */
            HeuristicParseError(std::size_t line, std::size_t column, const std::string &expected,
                                const std::string &found, bool multiline = false);

            /** 1-based line of the offending token. */
            std::size_t line() const { return line_; }

            /** 1-based column (in bytes) of the offending token within its line. */
            std::size_t column() const { return column_; }

            /** What the parser expected there, e.g. "')' after argument list". */
            const std::string &expected() const { return expected_; }

            /** What it found, e.g. "','" or "end of input". */
            const std::string &found() const { return found_; }

        private:
            std::size_t line_;
            std::size_t column_;
            std::string expected_;
            std::string found_;
        };

        /** Parses heuristic text. Grammar (whitespace, including newlines, is free; '#' starts a comment that
            runs to the end of the line):

                heuristic  := expression | '(' expression (',' expression){0,2} ')'
                expression := term (('+' | '-') term)*
                term       := unary (('*' | '/') unary)*
                unary      := '-' number | '-' unary | primary
                primary    := number | terminal | 'pi' | 'e' | function '(' args ')' | '(' expression ')'
                function   := plog | log | psqrt | sqrt | abs | neg   (one argument)
                            | min | max                                (two arguments)
                number     := digits ['.' digits] [('e'|'E') ['+'|'-'] digits]  (or '.' digits ...)

            A leading '(' opens a tuple exactly when a ',' appears directly inside it. A '-' before a numeric
            literal makes a negative constant; before anything else it means neg(...). Literals must lie within
            ±kSaturationBound and must not underflow to zero. Expressions deeper than kMaxExpressionDepth are
            rejected. Throws HeuristicParseError for any malformed input. */
        Heuristic parseHeuristic(std::string_view text);

        /** Parses one expression (no tuple); throws HeuristicParseError. */
        Expression parseExpression(std::string_view text);
    }  // namespace heuristic
}  // namespace gitstar
