#include "gitstar/planner/heuristic/Lexer.h"

#include <cstdio>

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            // Locale-independent character classes: the text is ASCII by definition.
            bool isDigit(char c)
            {
                return c >= '0' && c <= '9';
            }

            bool isIdentifierStart(char c)
            {
                return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
            }

            bool isIdentifierPart(char c)
            {
                return isIdentifierStart(c) || isDigit(c);
            }

            bool isSpace(char c)
            {
                return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
            }

            /** Length of the numeric literal starting at `begin` (which is a digit, or '.' before a digit). An
                exponent is only taken when digits follow it, so "2e" lexes as 2 followed by the identifier e. */
            std::size_t numberLength(std::string_view text, std::size_t begin)
            {
                std::size_t end = begin;
                while (end < text.size() && isDigit(text[end]))
                {
                    ++end;
                }
                if (end < text.size() && text[end] == '.')
                {
                    ++end;
                    while (end < text.size() && isDigit(text[end]))
                    {
                        ++end;
                    }
                }
                if (end < text.size() && (text[end] == 'e' || text[end] == 'E'))
                {
                    std::size_t exponent = end + 1;
                    if (exponent < text.size() && (text[exponent] == '+' || text[exponent] == '-'))
                    {
                        ++exponent;
                    }
                    if (exponent < text.size() && isDigit(text[exponent]))
                    {
                        end = exponent;
                        while (end < text.size() && isDigit(text[end]))
                        {
                            ++end;
                        }
                    }
                }
                return end - begin;
            }

            TokenKind punctuation(char c)
            {
                switch (c)
                {
                    case '+':
                        return TokenKind::Plus;
                    case '-':
                        return TokenKind::Minus;
                    case '*':
                        return TokenKind::Star;
                    case '/':
                        return TokenKind::Slash;
                    case '(':
                        return TokenKind::LeftParen;
                    case ')':
                        return TokenKind::RightParen;
                    case ',':
                        return TokenKind::Comma;
                    default:
                        return TokenKind::Invalid;
                }
            }
        }  // namespace

        std::vector<Token> tokenize(std::string_view text)
        {
            std::vector<Token> tokens;
            std::size_t position = 0;
            while (true)
            {
                while (position < text.size() && (isSpace(text[position]) || text[position] == '#'))
                {
                    if (text[position] == '#')
                    {
                        while (position < text.size() && text[position] != '\n')
                        {
                            ++position;
                        }
                    }
                    else
                    {
                        ++position;
                    }
                }
                if (position >= text.size())
                {
                    tokens.push_back({TokenKind::End, text.substr(text.size()), text.size()});
                    return tokens;
                }
                const char c = text[position];
                std::size_t length = 1;
                TokenKind kind;
                if (isDigit(c) || (c == '.' && position + 1 < text.size() && isDigit(text[position + 1])))
                {
                    kind = TokenKind::Number;
                    length = numberLength(text, position);
                }
                else if (isIdentifierStart(c))
                {
                    kind = TokenKind::Identifier;
                    while (position + length < text.size() && isIdentifierPart(text[position + length]))
                    {
                        ++length;
                    }
                }
                else
                {
                    kind = punctuation(c);
                }
                tokens.push_back({kind, text.substr(position, length), position});
                position += length;
            }
        }

        std::string describeToken(const Token &token)
        {
            switch (token.kind)
            {
                case TokenKind::Number:
                    return "number '" + std::string(token.text) + "'";
                case TokenKind::Identifier:
                    return "identifier '" + std::string(token.text) + "'";
                case TokenKind::End:
                    return "end of input";
                case TokenKind::Invalid:
                {
                    const auto byte = static_cast<unsigned char>(token.text.empty() ? '\0' : token.text[0]);
                    if (byte >= 0x21 && byte <= 0x7e)
                    {
                        return std::string("character '") + static_cast<char>(byte) + "'";
                    }
                    char buffer[16];
                    std::snprintf(buffer, sizeof(buffer), "byte 0x%02x", static_cast<unsigned int>(byte));
                    return buffer;
                }
                default:
                    return "'" + std::string(token.text) + "'";
            }
        }
    }  // namespace heuristic
}  // namespace gitstar
