#include "gitstar/planner/heuristic/Program.h"

#include <algorithm>
#include <stdexcept>

#include "gitstar/planner/heuristic/Printer.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Turns expression trees into instructions, tracking the stack depth they need. */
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
                emit(OpCode::Store, static_cast<std::uint32_t>(keyIndex), -1);
            }

        private:
            void node(const Expression &expression, std::size_t index)
            {
                const Node &current = expression.node(index);
                if (current.isLeaf())
                {
                    const bool terminal = current.kind() == NodeKind::Terminal;
                    emit(terminal ? OpCode::PushTerminal : OpCode::PushConstant, operand(current), +1);
                    return;
                }
                const Operator op = current.op();
                const std::size_t left = index + 1;
                if (arity(op) == 1)
                {
                    node(expression, left);
                    emit(unaryCode(op), 0, 0);
                    return;
                }
                const std::size_t right = expression.child(index, 1);
                const Node &rightNode = expression.node(right);
                const Node &leftNode = expression.node(left);
                if (rightNode.isLeaf())
                {
                    node(expression, left);
                    emit(fusedCode(op, rightNode), operand(rightNode), 0);
                }
                else if (leftNode.isLeaf() && (op == Operator::Add || op == Operator::Multiply))
                {
                    // IEEE addition and multiplication are commutative bit for bit, so the leaf may go right.
                    node(expression, right);
                    emit(fusedCode(op, leftNode), operand(leftNode), 0);
                }
                else if (leftNode.isLeaf() && (op == Operator::Subtract || op == Operator::Divide))
                {
                    node(expression, right);
                    emit(reverseCode(op, leftNode), operand(leftNode), 0);
                }
                else
                {
                    node(expression, left);
                    node(expression, right);
                    emit(stackCode(op), 0, -1);
                }
            }

            /** Terminal index or constant-pool index of a leaf. */
            std::uint32_t operand(const Node &leaf)
            {
                if (leaf.kind() == NodeKind::Terminal)
                {
                    const std::size_t i = index(leaf.terminal());
                    if (!program_.terminalsUsed_.contains(leaf.terminal()))
                    {
                        program_.terminalsUsed_.insert(leaf.terminal());
                        program_.usedTerminals_[program_.usedTerminalCount_++] = static_cast<std::uint8_t>(i);
                    }
                    return static_cast<std::uint32_t>(i);
                }
                std::vector<double> &pool = program_.constants_;
                const auto found = std::find(pool.begin(), pool.end(), leaf.value());
                if (found != pool.end())
                {
                    return static_cast<std::uint32_t>(found - pool.begin());
                }
                pool.push_back(leaf.value());
                return static_cast<std::uint32_t>(pool.size() - 1);
            }

            void emit(OpCode code, std::uint32_t operand, int stackChange)
            {
                program_.code_.push_back({code, operand});
                depth_ = static_cast<std::size_t>(static_cast<long>(depth_) + stackChange);
                program_.stackDepth_ = std::max(program_.stackDepth_, depth_);
            }

            static OpCode unaryCode(Operator op)
            {
                switch (op)
                {
                    case Operator::Log:
                        return OpCode::Log;
                    case Operator::Sqrt:
                        return OpCode::Sqrt;
                    case Operator::Abs:
                        return OpCode::Abs;
                    default:
                        return OpCode::Negate;
                }
            }

            /** Position of a binary operator in each block of six binary opcodes. */
            static int binaryOffset(Operator op)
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

            static OpCode offsetCode(OpCode first, int offset)
            {
                return static_cast<OpCode>(static_cast<int>(first) + offset);
            }

            static OpCode stackCode(Operator op) { return offsetCode(OpCode::Add, binaryOffset(op)); }

            static OpCode fusedCode(Operator op, const Node &leaf)
            {
                const OpCode first = leaf.kind() == NodeKind::Terminal ? OpCode::AddTerminal : OpCode::AddConstant;
                return offsetCode(first, binaryOffset(op));
            }

            static OpCode reverseCode(Operator op, const Node &leaf)
            {
                const bool terminal = leaf.kind() == NodeKind::Terminal;
                if (op == Operator::Subtract)
                {
                    return terminal ? OpCode::ReverseSubtractTerminal : OpCode::ReverseSubtractConstant;
                }
                return terminal ? OpCode::ReverseDivideTerminal : OpCode::ReverseDivideConstant;
            }

            Program &program_;
            std::size_t depth_{0};
        };

        Program Program::compile(const std::vector<Expression> &components)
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
            return program;
        }

        void Program::evaluate(const double *terminals, double *keysOut) const
        {
            namespace k = saturated;
            // Saturating the terminals once up front is what lets every kernel below assume finite inputs.
            double input[kTerminalCount];
            for (std::size_t i = 0; i < usedTerminalCount_; ++i)
            {
                const std::size_t t = usedTerminals_[i];
                input[t] = saturate(terminals[t]);
            }
            const double *pool = constants_.data();
            double stack[kStackCapacity];
            double *top = stack;  // One past the top value.
            for (const Instruction &instruction : code_)
            {
                const std::uint32_t i = instruction.operand;
                switch (instruction.code)
                {
                    case OpCode::PushTerminal:
                        *top++ = input[i];
                        break;
                    case OpCode::PushConstant:
                        *top++ = pool[i];
                        break;
                    case OpCode::Log:
                        top[-1] = k::log(top[-1]);
                        break;
                    case OpCode::Sqrt:
                        top[-1] = k::sqrt(top[-1]);
                        break;
                    case OpCode::Abs:
                        top[-1] = k::abs(top[-1]);
                        break;
                    case OpCode::Negate:
                        top[-1] = k::negate(top[-1]);
                        break;
                    case OpCode::Add:
                        --top;
                        top[-1] = k::add(top[-1], top[0]);
                        break;
                    case OpCode::Subtract:
                        --top;
                        top[-1] = k::subtract(top[-1], top[0]);
                        break;
                    case OpCode::Multiply:
                        --top;
                        top[-1] = k::multiply(top[-1], top[0]);
                        break;
                    case OpCode::Divide:
                        --top;
                        top[-1] = k::divide(top[-1], top[0]);
                        break;
                    case OpCode::Min:
                        --top;
                        top[-1] = k::min(top[-1], top[0]);
                        break;
                    case OpCode::Max:
                        --top;
                        top[-1] = k::max(top[-1], top[0]);
                        break;
                    case OpCode::AddTerminal:
                        top[-1] = k::add(top[-1], input[i]);
                        break;
                    case OpCode::SubtractTerminal:
                        top[-1] = k::subtract(top[-1], input[i]);
                        break;
                    case OpCode::MultiplyTerminal:
                        top[-1] = k::multiply(top[-1], input[i]);
                        break;
                    case OpCode::DivideTerminal:
                        top[-1] = k::divide(top[-1], input[i]);
                        break;
                    case OpCode::MinTerminal:
                        top[-1] = k::min(top[-1], input[i]);
                        break;
                    case OpCode::MaxTerminal:
                        top[-1] = k::max(top[-1], input[i]);
                        break;
                    case OpCode::AddConstant:
                        top[-1] = k::add(top[-1], pool[i]);
                        break;
                    case OpCode::SubtractConstant:
                        top[-1] = k::subtract(top[-1], pool[i]);
                        break;
                    case OpCode::MultiplyConstant:
                        top[-1] = k::multiply(top[-1], pool[i]);
                        break;
                    case OpCode::DivideConstant:
                        top[-1] = k::divide(top[-1], pool[i]);
                        break;
                    case OpCode::MinConstant:
                        top[-1] = k::min(top[-1], pool[i]);
                        break;
                    case OpCode::MaxConstant:
                        top[-1] = k::max(top[-1], pool[i]);
                        break;
                    case OpCode::ReverseSubtractTerminal:
                        top[-1] = k::subtract(input[i], top[-1]);
                        break;
                    case OpCode::ReverseDivideTerminal:
                        top[-1] = k::divide(input[i], top[-1]);
                        break;
                    case OpCode::ReverseSubtractConstant:
                        top[-1] = k::subtract(pool[i], top[-1]);
                        break;
                    case OpCode::ReverseDivideConstant:
                        top[-1] = k::divide(pool[i], top[-1]);
                        break;
                    case OpCode::Store:
                        keysOut[i] = *--top;
                        break;
                }
            }
        }

        std::string Program::disassemble() const
        {
            static const char *const kNames[] = {
                "push_terminal", "push_constant", "plog",          "psqrt",         "abs",          "neg",
                "add",           "sub",           "mul",           "div",           "min",          "max",
                "add_terminal",  "sub_terminal",  "mul_terminal",  "div_terminal",  "min_terminal", "max_terminal",
                "add_constant",  "sub_constant",  "mul_constant",  "div_constant",  "min_constant", "max_constant",
                "rsub_terminal", "rdiv_terminal", "rsub_constant", "rdiv_constant", "store"};
            std::string text;
            for (const Instruction &instruction : code_)
            {
                const auto code = static_cast<std::size_t>(instruction.code);
                text += kNames[code];
                const std::string name = kNames[code];
                if (name.find("terminal") != std::string::npos)
                {
                    text += std::string(" ") + terminalName(static_cast<Terminal>(instruction.operand));
                }
                else if (name.find("constant") != std::string::npos)
                {
                    text += " " + formatConstant(constants_[instruction.operand]);
                }
                else if (instruction.code == OpCode::Store)
                {
                    text += " k" + std::to_string(instruction.operand + 1);
                }
                text += "\n";
            }
            return text;
        }
    }  // namespace heuristic
}  // namespace gitstar
