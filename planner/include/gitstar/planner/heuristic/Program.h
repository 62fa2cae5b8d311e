#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/planner/heuristic/Expression.h"
#include "gitstar/planner/heuristic/NativeKernels.h"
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
            halves the instruction count of typical GP trees, and the top of the stack is kept in a register.
            The built-in heuristics skip the interpreter altogether and run a native kernel (NativeKernels.h).

            A Program is immutable after compile() and evaluate() is const and reentrant, so one Program can be
            shared by threads. Its results equal Expression::evaluate() bit for bit. */
        class Program
        {
        public:
            /** Values the evaluation stack can hold; compile() rejects expressions that would need more. */
            static constexpr std::size_t kStackCapacity = kMaxExpressionDepth + 1;

            /** An empty program with no components; evaluate() writes nothing. */
            Program() = default;

            /** How compile() may evaluate. */
            enum class Mode
            {
                /** Use a native kernel when the heuristic is a built-in that has one (see NativeKernels.h). */
                NativeWhenAvailable,
                /** Always interpret the instructions (to test or measure the interpreter). */
                Interpret,
            };

            /** Compiles one program that evaluates `components` in order. Throws std::invalid_argument unless
                there are 1 to kMaxComponents components, and std::length_error if one is deeper than
                kMaxExpressionDepth (never for parsed expressions). */
            static Program compile(const std::vector<Expression> &components, Mode mode = Mode::NativeWhenAvailable);

            /** Evaluates every component for one terminal vector. `terminals` holds kTerminalCount values
                indexed by Terminal (only the ones in terminalsUsed() are read, so the others may be left
                unset); each is saturated on input, so ±inf and NaN are allowed (+inf reads as 1e300, NaN as
                1e300, -inf as -1e300). Writes componentCount() keys to keysOut, each finite and within
                ±kSaturationBound. */
            void evaluate(const double *terminals, double *keysOut) const;

            /** True if evaluate() runs a native kernel rather than the instructions. */
            bool isNative() const { return native_ != nullptr; }

            /** Number of keys evaluate() writes. */
            std::size_t componentCount() const { return componentCount_; }

            /** The terminals evaluate() reads. */
            TerminalSet terminalsUsed() const { return terminalsUsed_; }

            /** Number of instructions (a measure of evaluation cost). */
            std::size_t instructionCount() const { return code_.size(); }

            /** Deepest stack the program uses. */
            std::size_t stackDepth() const { return stackDepth_; }

            /** One line per instruction, for debugging, e.g. "sub g_t 3.141592653589793" or "mul below top".
                Native programs still list the instructions they would otherwise interpret. */
            std::string disassemble() const;

        private:
            /** What an instruction does. Binary opcodes are named <operator><left><right> after where their
                operands come from: Below (the value under the top of the stack), Top (the top of the stack),
                Terminal (the terminal vector) or Constant (the instruction's immediate). Forms whose operands are
                both leaves push their result. Within each form the operators appear in the order Add, Subtract,
                Multiply, Divide, Min, Max, which the compiler relies on. */
            enum class OpCode : std::uint8_t
            {
                PushTerminal,
                PushConstant,
                Store,
                LogTop,
                SqrtTop,
                AbsTop,
                NegateTop,
                LogTerminal,
                SqrtTerminal,
                AbsTerminal,
                NegateTerminal,
                AddBelowTop,
                SubtractBelowTop,
                MultiplyBelowTop,
                DivideBelowTop,
                MinBelowTop,
                MaxBelowTop,
                AddTopTerminal,
                SubtractTopTerminal,
                MultiplyTopTerminal,
                DivideTopTerminal,
                MinTopTerminal,
                MaxTopTerminal,
                AddTopConstant,
                SubtractTopConstant,
                MultiplyTopConstant,
                DivideTopConstant,
                MinTopConstant,
                MaxTopConstant,
                AddTerminalTop,
                SubtractTerminalTop,
                MultiplyTerminalTop,
                DivideTerminalTop,
                MinTerminalTop,
                MaxTerminalTop,
                AddConstantTop,
                SubtractConstantTop,
                MultiplyConstantTop,
                DivideConstantTop,
                MinConstantTop,
                MaxConstantTop,
                AddTerminalTerminal,
                SubtractTerminalTerminal,
                MultiplyTerminalTerminal,
                DivideTerminalTerminal,
                MinTerminalTerminal,
                MaxTerminalTerminal,
                AddTerminalConstant,
                SubtractTerminalConstant,
                MultiplyTerminalConstant,
                DivideTerminalConstant,
                MinTerminalConstant,
                MaxTerminalConstant,
                AddConstantTerminal,
                SubtractConstantTerminal,
                MultiplyConstantTerminal,
                DivideConstantTerminal,
                MinConstantTerminal,
                MaxConstantTerminal,
            };

            /** One instruction; 16 bytes, so the code of a typical GP tree fits in a few cache lines. */
            struct Instruction
            {
                OpCode code;
                /** Left terminal index, or the key index for Store. */
                std::uint8_t left;
                /** Right terminal index. */
                std::uint8_t right;
                /** Constant operand, carried in the instruction so that no constant pool must be read. */
                double constant;
            };

            class Compiler;

            std::vector<Instruction> code_;
            NativeKernel native_{nullptr};
            TerminalSet terminalsUsed_;
            std::size_t componentCount_{0};
            std::size_t stackDepth_{0};
        };
    }  // namespace heuristic
}  // namespace gitstar
