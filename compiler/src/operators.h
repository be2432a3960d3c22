#pragma once
// The language's operators as one enum, derived from operators.def. An expression records its
// `Op` when it is parsed; every later stage switches on it.
#include <cstdint>
#include <optional>
#include <string_view>

namespace lightshop::compiler {

enum class Op : uint8_t {
  None,  // not an operator expression, or a plain `=`
#define LIGHTSHOP_BINARY_OPERATOR(name, spelling, precedence, op_class) name,
#define LIGHTSHOP_UNARY_OPERATOR(name, spelling) name,
#define LIGHTSHOP_INCREMENT_OPERATOR(name, spelling) name,
#include "operators.def"
};

// Which operands a binary operator takes (docs/language.md, "Operators").
enum class OpClass : uint8_t {
  None,        // not a binary operator
  Logical,     // LtBool and LtBool
  Equality,    // any two values of one type (after promotion)
  Relational,  // two numeric scalars
  Shift,       // LtInt or LtIVec, shifted by a scalar or a vector of its size
  Bitwise,     // LtInt or LtIVec of one size, a scalar broadcast
  Remainder,   // as Bitwise: `%` is defined on integers only
  Arithmetic,  // numbers, vectors and matrices
};

namespace detail {
struct OpInfo {
  std::string_view spelling;
  int precedence;  // binary operators only; -1 otherwise
  OpClass op_class;
};
inline constexpr OpInfo kOps[] = {
    {"=", -1, OpClass::None},
#define LIGHTSHOP_BINARY_OPERATOR(name, spelling, precedence, op_class) \
  {spelling, precedence, OpClass::op_class},
#define LIGHTSHOP_UNARY_OPERATOR(name, spelling) {spelling, -1, OpClass::None},
#define LIGHTSHOP_INCREMENT_OPERATOR(name, spelling) {spelling, -1, OpClass::None},
#include "operators.def"
};
}  // namespace detail

// How the operator is written; "=" for Op::None (a plain assignment).
constexpr std::string_view operator_spelling(Op op) {
  return detail::kOps[static_cast<size_t>(op)].spelling;
}
constexpr OpClass op_class(Op op) {
  return detail::kOps[static_cast<size_t>(op)].op_class;
}
constexpr bool is_binary(Op op) {
  return op_class(op) != OpClass::None;
}
// Binary operators only: a higher value binds tighter; -1 for anything else.
constexpr int precedence(Op op) {
  return detail::kOps[static_cast<size_t>(op)].precedence;
}

// The binary operator spelt `text`, if one is.
constexpr std::optional<Op> binary_operator(std::string_view text) {
#define LIGHTSHOP_BINARY_OPERATOR(name, spelling, precedence, op_class) \
  if (text == spelling) return Op::name;
#include "operators.def"
  return std::nullopt;
}

constexpr std::optional<Op> unary_operator(std::string_view text) {
#define LIGHTSHOP_UNARY_OPERATOR(name, spelling) \
  if (text == spelling) return Op::name;
#include "operators.def"
  return std::nullopt;
}

constexpr std::optional<Op> increment_operator(std::string_view text) {
#define LIGHTSHOP_INCREMENT_OPERATOR(name, spelling) \
  if (text == spelling) return Op::name;
#include "operators.def"
  return std::nullopt;
}

// Compound assignment exists for the operators that compute a value of their left operand's
// kind: `+=` … `%=`, the shifts and the bitwise ones (GLSL's list); not for comparisons or the
// logical operators.
constexpr bool has_compound_assignment(Op op) {
  const OpClass c = op_class(op);
  return c == OpClass::Arithmetic || c == OpClass::Remainder || c == OpClass::Shift || c == OpClass::Bitwise;
}

// `=` gives Op::None; `+=` gives Op::Add; anything else is no assignment.
constexpr std::optional<Op> assignment_operator(std::string_view text) {
  if (text == "=") return Op::None;
  if (text.size() < 2 || text.back() != '=') return std::nullopt;
  const std::optional<Op> op = binary_operator(text.substr(0, text.size() - 1));
  if (op && has_compound_assignment(*op)) return op;
  return std::nullopt;
}

}  // namespace lightshop::compiler
