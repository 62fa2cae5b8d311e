#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gitstar/planner/heuristic/NamedConstant.h"
#include "gitstar/planner/heuristic/Operator.h"
#include "gitstar/planner/heuristic/Terminal.h"

namespace gitstar
{
    namespace heuristic
    {
        /** Deepest expression the parser accepts and the compiler can evaluate on its fixed-size stack. Depth
            counts edges: a lone leaf has depth 0. The paper's GP limits trees to depth 4. */
        constexpr std::size_t kMaxExpressionDepth = 64;

        /** What a node of an expression tree is. */
        enum class NodeKind : std::uint8_t
        {
            Terminal,       ///< A variable read from the terminal vector.
            NamedConstant,  ///< pi or e.
            Constant,       ///< A numeric (ephemeral) constant.
            Operator,       ///< A function of one or two child nodes.
        };

        /** One node of an expression tree in preorder; a small value type. */
        class Node
        {
        public:
            static Node terminal(Terminal terminal);
            static Node namedConstant(NamedConstant constant);

            /** A numeric constant. The value is saturated (see saturate()) and -0 is stored as +0, so that every
                constant prints, parses and compares canonically. */
            static Node constant(double value);

            static Node op(Operator op);

            NodeKind kind() const { return kind_; }

            /** The terminal; only meaningful for kind() == Terminal. */
            Terminal terminal() const { return static_cast<Terminal>(code_); }

            /** The named constant; only meaningful for kind() == NamedConstant. */
            NamedConstant namedConstant() const { return static_cast<NamedConstant>(code_); }

            /** The operator; only meaningful for kind() == Operator. */
            Operator op() const { return static_cast<Operator>(code_); }

            /** The value of a Constant or NamedConstant node (0 for other kinds). */
            double value() const { return value_; }

            /** Number of children: 0 for leaves. */
            std::size_t arity() const { return kind_ == NodeKind::Operator ? heuristic::arity(op()) : 0; }

            bool isLeaf() const { return kind_ != NodeKind::Operator; }

            /** True for Constant and NamedConstant nodes. */
            bool isConstant() const { return kind_ == NodeKind::Constant || kind_ == NodeKind::NamedConstant; }

            /** Text of the node alone: a terminal or constant name, a number, an operator symbol or function. */
            std::string toString() const;

            friend bool operator==(const Node &a, const Node &b)
            {
                return a.kind_ == b.kind_ && a.code_ == b.code_ && a.value_ == b.value_;
            }

            friend bool operator!=(const Node &a, const Node &b) { return !(a == b); }

        private:
            Node(NodeKind kind, std::uint8_t code, double value) : kind_(kind), code_(code), value_(value) {}

            NodeKind kind_;
            std::uint8_t code_;
            double value_;
        };

        /** An expression tree, stored as its nodes in preorder (each operator is followed by its operands'
            subtrees). The flat form makes the tree a plain value: copies are independent, equality is structural,
            and GP's subtree crossover and point mutation are index-range edits. Every Expression is well formed:
            the constructors check arities. Indices below always refer to preorder positions, 0 being the root. */
        class Expression
        {
        public:
            /** The constant 0, so that Expression can live in containers. */
            Expression();

            static Expression terminal(Terminal terminal);
            static Expression namedConstant(NamedConstant constant);
            static Expression constant(double value);

            /** op(operand); throws std::invalid_argument if op is not unary. */
            static Expression unary(Operator op, const Expression &operand);

            /** op(left, right); throws std::invalid_argument if op is not binary. */
            static Expression binary(Operator op, const Expression &left, const Expression &right);

            /** Builds an expression from nodes in preorder; throws std::invalid_argument unless they form exactly
                one well-formed tree. */
            static Expression fromPreorder(std::vector<Node> nodes);

            /** The nodes in preorder. */
            const std::vector<Node> &nodes() const { return nodes_; }

            /** Number of nodes, |psi| of this tree. */
            std::size_t size() const { return nodes_.size(); }

            const Node &node(std::size_t index) const { return nodes_.at(index); }

            const Node &root() const { return nodes_.front(); }

            /** One past the last preorder index of the subtree rooted at `index`. */
            std::size_t subtreeEnd(std::size_t index) const;

            /** The subtree rooted at `index`, as an expression of its own. */
            Expression subtree(std::size_t index) const;

            /** Preorder index of child `which` (0 or 1) of the operator node at `index`; throws
                std::out_of_range if there is no such child. */
            std::size_t child(std::size_t index, std::size_t which) const;

            /** Preorder index of the parent of `index`; throws std::out_of_range for the root. */
            std::size_t parent(std::size_t index) const;

            /** Height of the tree: edges on the longest root-to-leaf path (0 for a single leaf). */
            std::size_t depth() const;

            /** Depth of the node at `index` below the root (0 for the root). */
            std::size_t depthOf(std::size_t index) const;

            /** A copy in which the subtree rooted at `index` is replaced by `replacement` (subtree crossover). */
            Expression withSubtree(std::size_t index, const Expression &replacement) const;

            /** A copy in which the node at `index` is replaced by `replacement`, which must have the same arity
                (point mutation); throws std::invalid_argument otherwise. */
            Expression withNode(std::size_t index, const Node &replacement) const;

            /** The terminals the expression reads. */
            TerminalSet terminalsUsed() const;

            /** Reference evaluation by walking the tree (slow; compile a Program for the engine). Terminals are
                saturated on input, exactly as the Program does, so both give identical results. */
            double evaluate(const double *terminals) const;

            /** An equivalent, usually smaller expression; see simplify(). */
            Expression simplified() const;

            /** Canonical text; see printExpression(). */
            std::string toString() const;

            friend bool operator==(const Expression &a, const Expression &b) { return a.nodes_ == b.nodes_; }

            friend bool operator!=(const Expression &a, const Expression &b) { return !(a == b); }

        private:
            explicit Expression(std::vector<Node> nodes) : nodes_(std::move(nodes)) {}

            std::vector<Node> nodes_;
        };
    }  // namespace heuristic
}  // namespace gitstar
