#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/heuristic/Terminal.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Most components a heuristic (and so a compiled program) may have. */
        constexpr std::size_t kMaxComponents = 3;

        /** A heuristic compiled to flat stack-machine code for the engine's inner loop. Evaluation walks a vector
            of small POD instructions with one switch, on a stack array of fixed size: no allocation, no virtual
            call, no recursion. Leaf operands are fused into the instruction that consumes them, which roughly
            halves the instruction count of typical GP trees.

            A Program is immutable after compile() and evaluate() is const and reentrant, so one Program can be
            shared by threads. Its results equal Expression::evaluate() bit for bit. */
        class Program
        {
        public:
            /** Values the evaluation stack can hold; compile() rejects expressions that would need more. */
            static constexpr std::size_t kStackCapacity = kMaxExpressionDepth + 1;

            /** An empty program with no components; evaluate() writes nothing. */
            Program() = default;

            /** Compiles one program that evaluates `components` in order. Throws std::invalid_argument unless
                there are 1 to kMaxComponents components, and std::length_error if one needs a deeper stack than
                kStackCapacity (never for expressions within kMaxExpressionDepth, so never for parsed ones). */
            static Program compile(const std::vector<Expression> &components);

            /** Evaluates every component for one terminal vector. `terminals` holds kTerminalCount values
                indexed by Terminal (only the ones in terminalsUsed() are read, so the others may be left
                unset); each is saturated on input, so ±inf and NaN are allowed (+inf reads as 1e300, NaN as
                1e300, -inf as -1e300). Writes componentCount() keys to keysOut, each finite and within
                ±kSaturationBound. */
            void evaluate(const double *terminals, double *keysOut) const;

            /** Number of keys evaluate() writes. */
            std::size_t componentCount() const { return componentCount_; }

            /** The terminals evaluate() reads. */
            TerminalSet terminalsUsed() const { return terminalsUsed_; }

            /** Number of instructions (a measure of evaluation cost). */
            std::size_t instructionCount() const { return code_.size(); }

            /** Deepest stack the program uses. */
            std::size_t stackDepth() const { return stackDepth_; }

            /** One line per instruction, for debugging, e.g. "push_terminal g_t". */
            std::string disassemble() const;

        private:
            /** What an instruction does. "Terminal"/"Constant" variants take their right operand from the
                terminal vector or constant pool instead of the stack; "Reverse" variants take it as the left
                operand (for constant - expression and constant / expression). */
            enum class OpCode : std::uint8_t
            {
                PushTerminal,
                PushConstant,
                Log,
                Sqrt,
                Abs,
                Negate,
                Add,
                Subtract,
                Multiply,
                Divide,
                Min,
                Max,
                AddTerminal,
                SubtractTerminal,
                MultiplyTerminal,
                DivideTerminal,
                MinTerminal,
                MaxTerminal,
                AddConstant,
                SubtractConstant,
                MultiplyConstant,
                DivideConstant,
                MinConstant,
                MaxConstant,
                ReverseSubtractTerminal,
                ReverseDivideTerminal,
                ReverseSubtractConstant,
                ReverseDivideConstant,
                Store,
            };

            struct Instruction
            {
                OpCode code;
                /** Terminal index, constant-pool index or key index, depending on code. */
                std::uint32_t operand;
            };

            class Compiler;

            std::vector<Instruction> code_;
            std::vector<double> constants_;
            /** Indices of the terminals read, so evaluate() saturates only those. */
            std::array<std::uint8_t, kTerminalCount> usedTerminals_{};
            std::size_t usedTerminalCount_{0};
            TerminalSet terminalsUsed_;
            std::size_t componentCount_{0};
            std::size_t stackDepth_{0};
        };
    }  // namespace heuristic
}  // namespace gitstar
