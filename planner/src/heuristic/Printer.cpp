#include "gitstar/planner/heuristic/Printer.h"

#include <charconv>
#include <system_error>

namespace gitstar
{
    namespace heuristic
    {
        std::string formatConstant(double value)
        {
            char buffer[64];
            const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
            if (result.ec != std::errc())
            {
                return "0";  // Unreachable: 64 bytes hold any double's shortest form.
            }
            return std::string(buffer, result.ptr);
        }

        namespace
        {
            /** How tightly a printed piece binds, to decide where parentheses are needed. */
            enum Binding
            {
                kAdditive = 1,
                kMultiplicative = 2,
                kPrimary = 3,
            };

            struct Printed
            {
                std::string text;
                int binding;
            };

            Printed printAt(const Expression &expression, std::size_t index)
            {
                const Node &node = expression.node(index);
                if (node.isLeaf())
                {
                    return {node.toString(), kPrimary};
                }
                const Operator op = node.op();
                const Printed first = printAt(expression, index + 1);
                if (arity(op) == 1)
                {
                    return {std::string(operatorName(op)) + "(" + first.text + ")", kPrimary};
                }
                const Printed second = printAt(expression, expression.child(index, 1));
                if (!isInfix(op))
                {
                    return {std::string(operatorName(op)) + "(" + first.text + ", " + second.text + ")", kPrimary};
                }
                // Left-associative: an equally binding left operand needs no parentheses, a right one does.
                const int binding = precedence(op);
                std::string text = first.binding < binding ? "(" + first.text + ")" : first.text;
                text += " ";
                text += operatorName(op);
                text += " ";
                text += second.binding <= binding ? "(" + second.text + ")" : second.text;
                return {std::move(text), binding};
            }
        }  // namespace

        std::string printExpression(const Expression &expression)
        {
            return printAt(expression, 0).text;
        }

        std::string printHeuristic(const Heuristic &heuristic)
        {
            if (heuristic.componentCount() == 1)
            {
                return printExpression(heuristic.component(0));
            }
            std::string text = "(";
            for (std::size_t i = 0; i < heuristic.componentCount(); ++i)
            {
                if (i > 0)
                {
                    text += ", ";
                }
                text += printExpression(heuristic.component(i));
            }
            text += ")";
            return text;
        }
    }  // namespace heuristic
}  // namespace gitstar
