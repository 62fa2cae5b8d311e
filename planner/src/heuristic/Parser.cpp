#include "gitstar/planner/heuristic/Parser.h"

#include <algorithm>
#include <charconv>
#include <system_error>
#include <utility>

#include "gitstar/planner/heuristic/Lexer.h"
#include "gitstar/planner/heuristic/NamedConstant.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            std::string formatMessage(std::size_t line, std::size_t column, const std::string &expected,
                                      const std::string &found, bool multiline)
            {
                std::string where = multiline ? "line " + std::to_string(line) + ", column " + std::to_string(column)
                                              : "column " + std::to_string(column);
                return "parse error at " + where + ": expected " + expected + ", got " + found;
            }

            /** Guards the call stack against pathological nesting such as 100000 '(' in a row: parentheses do
                not deepen the tree, so the tree-depth limit alone would not catch them. */
            constexpr std::size_t kMaxNesting = 4 * kMaxExpressionDepth;

            /** An expression with its depth, tracked while parsing so the depth limit costs O(1) per node. */
            struct Parsed
            {
                Expression expression;
                std::size_t depth;
            };

            /** Recursive-descent parser over a token vector; see parseHeuristic() for the grammar. */
            class Parser
            {
            public:
                explicit Parser(std::string_view text)
                    : text_(text), tokens_(tokenize(text)), multiline_(text.find('\n') != std::string_view::npos)
                {
                }

                Heuristic heuristic()
                {
                    if (peek().kind == TokenKind::LeftParen && opensTuple())
                    {
                        return tuple();
                    }
                    Expression only = expressionToEnd();
                    return Heuristic(std::vector<Expression>{std::move(only)});
                }

                Expression expressionToEnd()
                {
                    Parsed parsed = expression();
                    expect(TokenKind::End, "an operator or end of input");
                    return std::move(parsed.expression);
                }

            private:
                /** True if a ',' sits directly inside the leading '(' (not inside a nested one), which makes the
                    whole text a tuple rather than an expression that starts with a parenthesis. */
                bool opensTuple() const
                {
                    std::size_t depth = 0;
                    for (const Token &token : tokens_)
                    {
                        if (token.kind == TokenKind::LeftParen)
                        {
                            ++depth;
                        }
                        else if (token.kind == TokenKind::RightParen)
                        {
                            if (--depth == 0)
                            {
                                return false;
                            }
                        }
                        else if (token.kind == TokenKind::Comma && depth == 1)
                        {
                            return true;
                        }
                    }
                    return false;
                }

                Heuristic tuple()
                {
                    next();  // The '(' opensTuple() saw.
                    std::vector<Expression> components;
                    components.push_back(std::move(expression().expression));
                    while (peek().kind == TokenKind::Comma)
                    {
                        if (components.size() == kMaxComponents)
                        {
                            fail(peek(), "')' after at most " + std::to_string(kMaxComponents) + " components");
                        }
                        next();
                        components.push_back(std::move(expression().expression));
                    }
                    expect(TokenKind::RightParen, "',' or ')' in the heuristic tuple");
                    expect(TokenKind::End, "end of input after the heuristic tuple");
                    return Heuristic(std::move(components));
                }

                Parsed expression()
                {
                    Parsed left = term();
                    while (peek().kind == TokenKind::Plus || peek().kind == TokenKind::Minus)
                    {
                        const Token &symbol = next();
                        const Operator op = symbol.kind == TokenKind::Plus ? Operator::Add : Operator::Subtract;
                        Parsed right = term();
                        left = combine(symbol, op, std::move(left), std::move(right));
                    }
                    return left;
                }

                Parsed term()
                {
                    Parsed left = unary();
                    while (peek().kind == TokenKind::Star || peek().kind == TokenKind::Slash)
                    {
                        const Token &symbol = next();
                        const Operator op = symbol.kind == TokenKind::Star ? Operator::Multiply : Operator::Divide;
                        Parsed right = unary();
                        left = combine(symbol, op, std::move(left), std::move(right));
                    }
                    return left;
                }

                Parsed unary()
                {
                    if (peek().kind != TokenKind::Minus)
                    {
                        return primary();
                    }
                    const Token &minus = next();
                    if (peek().kind == TokenKind::Number)
                    {
                        return {Expression::constant(number(next(), true)), 0};
                    }
                    const Nesting nesting(*this, minus);
                    Parsed operand = unary();
                    return wrap(minus, Operator::Negate, std::move(operand));
                }

                Parsed primary()
                {
                    const Token &token = peek();
                    switch (token.kind)
                    {
                        case TokenKind::Number:
                            next();
                            return {Expression::constant(number(token, false)), 0};
                        case TokenKind::Identifier:
                            return identifier();
                        case TokenKind::LeftParen:
                        {
                            const Token &open = next();
                            const Nesting nesting(*this, open);
                            Parsed inner = expression();
                            expect(TokenKind::RightParen, "')' to close the '(' at " + where(open));
                            return inner;
                        }
                        default:
                            fail(token, "an expression");
                    }
                }

                Parsed identifier()
                {
                    const Token &name = next();
                    if (peek().kind == TokenKind::LeftParen)
                    {
                        const std::optional<Operator> op = functionFromName(name.text);
                        if (!op)
                        {
                            fail(name, "a function (plog, log, psqrt, sqrt, abs, neg, min, max)",
                                 "unknown function '" + std::string(name.text) + "'");
                        }
                        return call(name, *op);
                    }
                    if (const std::optional<Terminal> terminal = terminalFromName(name.text))
                    {
                        return {Expression::terminal(*terminal), 0};
                    }
                    if (const std::optional<NamedConstant> constant = namedConstantFromName(name.text))
                    {
                        return {Expression::namedConstant(*constant), 0};
                    }
                    if (functionFromName(name.text))
                    {
                        fail(peek(), "'(' after the function name '" + std::string(name.text) + "'");
                    }
                    fail(name,
                         "a terminal (g_s, g_t, h_s, h_t, c_st, e_s, e_st, dbar_t, U_s, U_t, w_t, D, N), pi, e "
                         "or a number",
                         "unknown identifier '" + std::string(name.text) + "'");
                }

                Parsed call(const Token &name, Operator op)
                {
                    const Nesting nesting(*this, name);
                    next();  // '('
                    Parsed first = expression();
                    if (arity(op) == 1)
                    {
                        expect(TokenKind::RightParen, "')' after argument list");
                        return wrap(name, op, std::move(first));
                    }
                    expect(TokenKind::Comma, "',' before the second argument of '" + std::string(name.text) + "'");
                    Parsed second = expression();
                    expect(TokenKind::RightParen, "')' after argument list");
                    return combine(name, op, std::move(first), std::move(second));
                }

                double number(const Token &token, bool negative) const
                {
                    double value = 0.0;
                    const char *begin = token.text.data();
                    const char *end = begin + token.text.size();
                    const std::from_chars_result result = std::from_chars(begin, end, value);
                    if (result.ec != std::errc() || result.ptr != end || !(value <= kSaturationBound))
                    {
                        fail(token, "a number within +-1e300 that does not underflow to 0",
                             describeToken(token) + (negative ? " (negated)" : ""));
                    }
                    return negative ? -value : value;
                }

                Parsed wrap(const Token &at, Operator op, Parsed operand) const
                {
                    checkDepth(at, operand.depth + 1);
                    return {Expression::unary(op, operand.expression), operand.depth + 1};
                }

                Parsed combine(const Token &at, Operator op, Parsed left, Parsed right) const
                {
                    const std::size_t depth = std::max(left.depth, right.depth) + 1;
                    checkDepth(at, depth);
                    return {Expression::binary(op, left.expression, right.expression), depth};
                }

                void checkDepth(const Token &at, std::size_t depth) const
                {
                    if (depth > kMaxExpressionDepth)
                    {
                        fail(at, "an expression at most " + std::to_string(kMaxExpressionDepth) + " levels deep",
                             "one " + std::to_string(depth) + " levels deep");
                    }
                }

                /** Counts recursion levels for as long as it lives. */
                class Nesting
                {
                public:
                    Nesting(Parser &parser, const Token &at) : parser_(parser)
                    {
                        if (++parser_.nesting_ > kMaxNesting)
                        {
                            parser_.fail(at, "at most " + std::to_string(kMaxNesting) + " nested levels",
                                         "deeper nesting");
                        }
                    }

                    ~Nesting() { --parser_.nesting_; }

                    Nesting(const Nesting &) = delete;
                    Nesting &operator=(const Nesting &) = delete;

                private:
                    Parser &parser_;
                };

                const Token &peek() const { return tokens_[position_]; }

                const Token &next()
                {
                    const Token &token = tokens_[position_];
                    if (token.kind != TokenKind::End)
                    {
                        ++position_;
                    }
                    return token;
                }

                void expect(TokenKind kind, const std::string &expected)
                {
                    if (peek().kind != kind)
                    {
                        fail(peek(), expected);
                    }
                    next();
                }

                std::pair<std::size_t, std::size_t> lineAndColumn(std::size_t offset) const
                {
                    const std::string_view before = text_.substr(0, offset);
                    const std::size_t line =
                        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
                    const std::size_t lineStart = before.rfind('\n');
                    const std::size_t column = lineStart == std::string_view::npos ? offset + 1 : offset - lineStart;
                    return {line, column};
                }

                std::string where(const Token &token) const
                {
                    const auto [line, column] = lineAndColumn(token.offset);
                    return multiline_ ? "line " + std::to_string(line) + ", column " + std::to_string(column)
                                      : "column " + std::to_string(column);
                }

                [[noreturn]] void fail(const Token &token, const std::string &expected) const
                {
                    fail(token, expected, describeToken(token));
                }

                [[noreturn]] void fail(const Token &token, const std::string &expected, const std::string &found) const
                {
                    const auto [line, column] = lineAndColumn(token.offset);
                    throw HeuristicParseError(line, column, expected, found, multiline_);
                }

                std::string_view text_;
                std::vector<Token> tokens_;
                bool multiline_;
                std::size_t position_{0};
                std::size_t nesting_{0};
            };
        }  // namespace

        HeuristicParseError::HeuristicParseError(std::size_t line, std::size_t column, const std::string &expected,
                                                 const std::string &found, bool multiline)
            : std::invalid_argument(formatMessage(line, column, expected, found, multiline)),
              line_(line),
              column_(column),
              expected_(expected),
              found_(found)
        {
        }

        Heuristic parseHeuristic(std::string_view text)
        {
            return Parser(text).heuristic();
        }

        Expression parseExpression(std::string_view text)
        {
            return Parser(text).expressionToEnd();
        }
    }  // namespace heuristic
}  // namespace gitstar
