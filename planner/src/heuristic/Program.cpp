#include "gitstar/planner/heuristic/Program.h"

#include <algorithm>
#include <stdexcept>

#include "gitstar/planner/heuristic/Printer.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            /** Where an operand of a binary operator comes from, in the order of the opcode forms. */
            enum class Source
            {
                Stack,
                Terminal,
                Constant,
            };

            Source sourceOf(const Node &node)
            {
                if (node.isLeaf())
                {
                    return node.kind() == NodeKind::Terminal ? Source::Terminal : Source::Constant;
                }
                return Source::Stack;
            }

            /** Position of a binary operator within each form's block of six opcodes. */
            int binaryOffset(Operator op)
            {
                switch (op)
                {
                    case Operator::Add:
                        return 0;
                    case Operator::Subtract:
                        return 1;
                    case Operator::Multiply:
                        return 2;
                    case Operator::Divide:
                        return 3;
                    case Operator::Min:
                        return 4;
                    default:
                        return 5;
                }
            }

            /** Position of a unary operator within each form's block of four opcodes. */
            int unaryOffset(Operator op)
            {
                switch (op)
                {
                    case Operator::Log:
                        return 0;
                    case Operator::Sqrt:
                        return 1;
                    case Operator::Abs:
                        return 2;
                    default:
                        return 3;
                }
            }
        }  // namespace

        /** Turns expression trees into instructions, choosing for every operator the opcode form that reads its
            leaf operands directly, and tracking the stack depth the code needs. */
        class Program::Compiler
        {
        public:
            explicit Compiler(Program &program) : program_(program) {}

            void component(const Expression &expression, std::size_t keyIndex)
            {
                if (expression.depth() > kMaxExpressionDepth)
                {
                    throw std::length_error("Program::compile: component " + std::to_string(keyIndex) + " is " +
                                            std::to_string(expression.depth()) + " levels deep, at most " +
                                            std::to_string(kMaxExpressionDepth) + " fit the evaluation stack");
                }
                node(expression, 0);
                Instruction store{OpCode::Store, static_cast<std::uint8_t>(keyIndex), 0, 0.0};
                emit(store, -1);
            }

        private:
            void node(const Expression &expression, std::size_t index)
            {
                const Node &current = expression.node(index);
                if (current.isLeaf())
                {
                    Instruction push{OpCode::PushConstant, 0, 0, 0.0};
                    if (sourceOf(current) == Source::Terminal)
                    {
                        push.code = OpCode::PushTerminal;
                    }
                    setLeft(push, current);
                    emit(push, +1);
                    return;
                }
                const Operator op = current.op();
                const std::size_t left = index + 1;
                const Node &leftNode = expression.node(left);
                if (arity(op) == 1)
                {
                    Instruction apply{offset(OpCode::LogTop, unaryOffset(op)), 0, 0, 0.0};
                    if (sourceOf(leftNode) == Source::Terminal)
                    {
                        apply.code = offset(OpCode::LogTerminal, unaryOffset(op));
                        setLeft(apply, leftNode);
                        emit(apply, +1);
                        return;
                    }
                    node(expression, left);
                    emit(apply, 0);
                    return;
                }
                const std::size_t right = expression.child(index, 1);
                const Node &rightNode = expression.node(right);
                const Source leftSource = sourceOf(leftNode);
                const Source rightSource = sourceOf(rightNode);
                Instruction apply{OpCode::AddBelowTop, 0, 0, 0.0};
                int stackChange = 0;
                if (leftSource != Source::Stack && rightSource != Source::Stack)
                {
                    if (leftSource == Source::Constant && rightSource == Source::Constant)
                    {
                        // Only unsimplified trees get here; push one constant and fuse the other.
                        node(expression, left);
                        apply.code = OpCode::AddTopConstant;
                    }
                    else
                    {
                        apply.code = leftSource == Source::Terminal
                                         ? (rightSource == Source::Terminal ? OpCode::AddTerminalTerminal
                                                                            : OpCode::AddTerminalConstant)
                                         : OpCode::AddConstantTerminal;
                        setLeft(apply, leftNode);
                        stackChange = +1;
                    }
                    setRight(apply, rightNode);
                }
                else if (rightSource != Source::Stack)
                {
                    node(expression, left);
                    apply.code = rightSource == Source::Terminal ? OpCode::AddTopTerminal : OpCode::AddTopConstant;
                    setRight(apply, rightNode);
                }
                else if (leftSource != Source::Stack)
                {
                    node(expression, right);
                    apply.code = leftSource == Source::Terminal ? OpCode::AddTerminalTop : OpCode::AddConstantTop;
                    setLeft(apply, leftNode);
                }
                else
                {
                    node(expression, left);
                    node(expression, right);
                    stackChange = -1;
                }
                apply.code = offset(apply.code, binaryOffset(op));
                emit(apply, stackChange);
            }

            /** Makes `leaf` the left operand: a terminal index or the constant immediate. */
            void setLeft(Instruction &instruction, const Node &leaf)
            {
                if (leaf.kind() == NodeKind::Terminal)
                {
                    instruction.left = static_cast<std::uint8_t>(index(leaf.terminal()));
                    program_.terminalsUsed_.insert(leaf.terminal());
                }
                else
                {
                    instruction.constant = leaf.value();
                }
            }

            /** Makes `leaf` the right operand. At most one operand of an instruction is a constant. */
            void setRight(Instruction &instruction, const Node &leaf)
            {
                if (leaf.kind() == NodeKind::Terminal)
                {
                    instruction.right = static_cast<std::uint8_t>(index(leaf.terminal()));
                    program_.terminalsUsed_.insert(leaf.terminal());
                }
                else
                {
                    instruction.constant = leaf.value();
                }
            }

            static OpCode offset(OpCode first, int by) { return static_cast<OpCode>(static_cast<int>(first) + by); }

            void emit(const Instruction &instruction, int stackChange)
            {
                program_.code_.push_back(instruction);
                depth_ = static_cast<std::size_t>(static_cast<long>(depth_) + stackChange);
                program_.stackDepth_ = std::max(program_.stackDepth_, depth_);
            }

            Program &program_;
            std::size_t depth_{0};
        };

        Program Program::compile(const std::vector<Expression> &components, Mode mode)
        {
            if (components.empty() || components.size() > kMaxComponents)
            {
                throw std::invalid_argument("Program::compile: a heuristic has 1 to " + std::to_string(kMaxComponents) +
                                            " components, not " + std::to_string(components.size()));
            }
            Program program;
            Compiler compiler(program);
            for (std::size_t k = 0; k < components.size(); ++k)
            {
                compiler.component(components[k], k);
            }
            program.componentCount_ = components.size();
            if (mode == Mode::NativeWhenAvailable)
            {
                program.native_ = findNativeKernel(components);
            }
            return program;
        }

        void Program::evaluate(const double *terminals, double *keysOut) const
        {
            if (native_ != nullptr)
            {
                native_(terminals, keysOut);
                return;
            }
            namespace k = saturated;
            // The top of the stack lives in `top`, a register, and only deeper values go to memory: nearly every
            // instruction consumes its predecessor's result, and a round trip through memory would put a
            // store-to-load forwarding delay on that dependency chain for every single instruction. A push
            // spills `top` even when the stack is logically empty; the matching Store pops that value back.
            double top = 0.0;
            double stack[kStackCapacity];
            double *below = stack;  // One past the deepest value that is not in `top`.
            // Terminals are saturated where they are read; that work is off the dependency chain.
            const auto terminal = [terminals](std::uint8_t i) { return saturate(terminals[i]); };
            for (const Instruction &in : code_)
            {
                switch (in.code)
                {
                    case OpCode::PushTerminal:
                        *below++ = top;
                        top = terminal(in.left);
                        break;
                    case OpCode::PushConstant:
                        *below++ = top;
                        top = in.constant;
                        break;
                    case OpCode::Store:
                        keysOut[in.left] = top;
                        top = *--below;
                        break;
                    case OpCode::LogTop:
                        top = k::log(top);
                        break;
                    case OpCode::SqrtTop:
                        top = k::sqrt(top);
                        break;
                    case OpCode::AbsTop:
                        top = k::abs(top);
                        break;
                    case OpCode::NegateTop:
                        top = k::negate(top);
                        break;
                    case OpCode::LogTerminal:
                        *below++ = top;
                        top = k::log(terminal(in.left));
                        break;
                    case OpCode::SqrtTerminal:
                        *below++ = top;
                        top = k::sqrt(terminal(in.left));
                        break;
                    case OpCode::AbsTerminal:
                        *below++ = top;
                        top = k::abs(terminal(in.left));
                        break;
                    case OpCode::NegateTerminal:
                        *below++ = top;
                        top = k::negate(terminal(in.left));
                        break;
                    case OpCode::AddBelowTop:
                        top = k::add(*--below, top);
                        break;
                    case OpCode::SubtractBelowTop:
                        top = k::subtract(*--below, top);
                        break;
                    case OpCode::MultiplyBelowTop:
                        top = k::multiply(*--below, top);
                        break;
                    case OpCode::DivideBelowTop:
                        top = k::divide(*--below, top);
                        break;
                    case OpCode::MinBelowTop:
                        top = k::min(*--below, top);
                        break;
                    case OpCode::MaxBelowTop:
                        top = k::max(*--below, top);
                        break;
                    case OpCode::AddTopTerminal:
                        top = k::add(top, terminal(in.right));
                        break;
                    case OpCode::SubtractTopTerminal:
                        top = k::subtract(top, terminal(in.right));
                        break;
                    case OpCode::MultiplyTopTerminal:
                        top = k::multiply(top, terminal(in.right));
                        break;
                    case OpCode::DivideTopTerminal:
                        top = k::divide(top, terminal(in.right));
                        break;
                    case OpCode::MinTopTerminal:
                        top = k::min(top, terminal(in.right));
                        break;
                    case OpCode::MaxTopTerminal:
                        top = k::max(top, terminal(in.right));
                        break;
                    case OpCode::AddTopConstant:
                        top = k::add(top, in.constant);
                        break;
                    case OpCode::SubtractTopConstant:
                        top = k::subtract(top, in.constant);
                        break;
                    case OpCode::MultiplyTopConstant:
                        top = k::multiply(top, in.constant);
                        break;
                    case OpCode::DivideTopConstant:
                        top = k::divide(top, in.constant);
                        break;
                    case OpCode::MinTopConstant:
                        top = k::min(top, in.constant);
                        break;
                    case OpCode::MaxTopConstant:
                        top = k::max(top, in.constant);
                        break;
                    case OpCode::AddTerminalTop:
                        top = k::add(terminal(in.left), top);
                        break;
                    case OpCode::SubtractTerminalTop:
                        top = k::subtract(terminal(in.left), top);
                        break;
                    case OpCode::MultiplyTerminalTop:
                        top = k::multiply(terminal(in.left), top);
                        break;
                    case OpCode::DivideTerminalTop:
                        top = k::divide(terminal(in.left), top);
                        break;
                    case OpCode::MinTerminalTop:
                        top = k::min(terminal(in.left), top);
                        break;
                    case OpCode::MaxTerminalTop:
                        top = k::max(terminal(in.left), top);
                        break;
                    case OpCode::AddConstantTop:
                        top = k::add(in.constant, top);
                        break;
                    case OpCode::SubtractConstantTop:
                        top = k::subtract(in.constant, top);
                        break;
                    case OpCode::MultiplyConstantTop:
                        top = k::multiply(in.constant, top);
                        break;
                    case OpCode::DivideConstantTop:
                        top = k::divide(in.constant, top);
                        break;
                    case OpCode::MinConstantTop:
                        top = k::min(in.constant, top);
                        break;
                    case OpCode::MaxConstantTop:
                        top = k::max(in.constant, top);
                        break;
                    case OpCode::AddTerminalTerminal:
                        *below++ = top;
                        top = k::add(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::SubtractTerminalTerminal:
                        *below++ = top;
                        top = k::subtract(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::MultiplyTerminalTerminal:
                        *below++ = top;
                        top = k::multiply(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::DivideTerminalTerminal:
                        *below++ = top;
                        top = k::divide(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::MinTerminalTerminal:
                        *below++ = top;
                        top = k::min(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::MaxTerminalTerminal:
                        *below++ = top;
                        top = k::max(terminal(in.left), terminal(in.right));
                        break;
                    case OpCode::AddTerminalConstant:
                        *below++ = top;
                        top = k::add(terminal(in.left), in.constant);
                        break;
                    case OpCode::SubtractTerminalConstant:
                        *below++ = top;
                        top = k::subtract(terminal(in.left), in.constant);
                        break;
                    case OpCode::MultiplyTerminalConstant:
                        *below++ = top;
                        top = k::multiply(terminal(in.left), in.constant);
                        break;
                    case OpCode::DivideTerminalConstant:
                        *below++ = top;
                        top = k::divide(terminal(in.left), in.constant);
                        break;
                    case OpCode::MinTerminalConstant:
                        *below++ = top;
                        top = k::min(terminal(in.left), in.constant);
                        break;
                    case OpCode::MaxTerminalConstant:
                        *below++ = top;
                        top = k::max(terminal(in.left), in.constant);
                        break;
                    case OpCode::AddConstantTerminal:
                        *below++ = top;
                        top = k::add(in.constant, terminal(in.right));
                        break;
                    case OpCode::SubtractConstantTerminal:
                        *below++ = top;
                        top = k::subtract(in.constant, terminal(in.right));
                        break;
                    case OpCode::MultiplyConstantTerminal:
                        *below++ = top;
                        top = k::multiply(in.constant, terminal(in.right));
                        break;
                    case OpCode::DivideConstantTerminal:
                        *below++ = top;
                        top = k::divide(in.constant, terminal(in.right));
                        break;
                    case OpCode::MinConstantTerminal:
                        *below++ = top;
                        top = k::min(in.constant, terminal(in.right));
                        break;
                    case OpCode::MaxConstantTerminal:
                        *below++ = top;
                        top = k::max(in.constant, terminal(in.right));
                        break;
#if defined(__GNUC__)
                    default:
                        // compile() emits only the codes above; saying so drops the jump table's range check.
                        __builtin_unreachable();
#endif
                }
            }
        }

        std::string Program::disassemble() const
        {
            // Opcode names follow the enum: three specials, two unary forms, then eight binary forms.
            static const char *const kUnary[] = {"plog", "psqrt", "abs", "neg"};
            static const char *const kBinary[] = {"add", "sub", "mul", "div", "min", "max"};
            static const char *const kForms[] = {"below top",         "top terminal",     "top constant",
                                                 "terminal top",      "constant top",     "terminal terminal",
                                                 "terminal constant", "constant terminal"};
            std::string text;
            for (const Instruction &in : code_)
            {
                const int code = static_cast<int>(in.code);
                const std::string left = terminalName(static_cast<Terminal>(in.left));
                const std::string right = terminalName(static_cast<Terminal>(in.right));
                const std::string constant = formatConstant(in.constant);
                std::string line;
                if (in.code == OpCode::PushTerminal)
                {
                    line = "push " + left;
                }
                else if (in.code == OpCode::PushConstant)
                {
                    line = "push " + constant;
                }
                else if (in.code == OpCode::Store)
                {
                    line = "store k" + std::to_string(in.left + 1);
                }
                else if (code < static_cast<int>(OpCode::LogTerminal))
                {
                    line = std::string(kUnary[code - static_cast<int>(OpCode::LogTop)]) + " top";
                }
                else if (code < static_cast<int>(OpCode::AddBelowTop))
                {
                    line = std::string(kUnary[code - static_cast<int>(OpCode::LogTerminal)]) + " " + left;
                }
                else
                {
                    const int binary = code - static_cast<int>(OpCode::AddBelowTop);
                    const std::string form = kForms[binary / 6];
                    line = std::string(kBinary[binary % 6]) + " ";
                    // Name each operand by its value where it is not on the stack.
                    const std::string first = form.substr(0, form.find(' '));
                    const std::string second = form.substr(form.find(' ') + 1);
                    line += first == "terminal" ? left : first == "constant" ? constant : first;
                    line += " ";
                    line += second == "terminal" ? right : second == "constant" ? constant : second;
                }
                text += line + "\n";
            }
            return text;
        }
    }  // namespace heuristic
}  // namespace gitstar
