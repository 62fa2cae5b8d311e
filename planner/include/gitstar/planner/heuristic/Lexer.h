#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gitstar
{
    namespace heuristic
    {
        /** Kinds of token in heuristic text. */
        enum class TokenKind
        {
            Number,      ///< An unsigned numeric literal such as 1, 0.5, .5 or 2.25e-3.
            Identifier,  ///< [A-Za-z_][A-Za-z0-9_]*: a terminal, named constant or function name.
            Plus,
            Minus,
            Star,
            Slash,
            LeftParen,
            RightParen,
            Comma,
            End,      ///< End of the text; always the last token.
            Invalid,  ///< A byte that starts no token; the parser reports it where it is unexpected.
        };

        /** A token: its kind, its bytes in the source and where they start. */
        struct Token
        {
            TokenKind kind;
            std::string_view text;
            /** 0-based byte offset in the source text. */
            std::size_t offset;
        };

        /** Splits heuristic text into tokens, skipping whitespace and '#' comments (to the end of the line).
            Never fails: bytes that start no token become Invalid tokens. The tokens view `text`, which must
            outlive them. */
        std::vector<Token> tokenize(std::string_view text);

        /** How an error message names a token: "number '1.5'", "identifier 'foo'", "','", "end of input",
            "character '@'" or "byte 0xff". */
        std::string describeToken(const Token &token);
    }  // namespace heuristic
}  // namespace gitstar
