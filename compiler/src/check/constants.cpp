// Constant evaluation: folding scalar operators and reading constant initialisers.
#include <cmath>
#include <functional>

#include "checker_impl.h"
#include "integer_division.h"

namespace lightshop::compiler {

double fold_unary(Op op, double v) {
  switch (op) {
    case Op::Negate:
      return -v;
    case Op::LogicalNot:
      return v != 0 ? 0 : 1;
    case Op::BitNot:
      return double(~(long long)v);
    default:
      return v;
  }
}

namespace {
bool in_int32(double v) {
  return v >= -2147483648.0 && v <= 2147483647.0 && v == std::trunc(v);
}
}  // namespace

// Integer results outside 32 bits are left unfolded (GLSL wraps them; the driver computes them).
std::optional<double> fold_binary(Op op, double x, double y, bool ints) {
  double v = 0;
  bool known = true;
  switch (op) {
    case Op::Add:
      v = x + y;
      break;
    case Op::Subtract:
      v = x - y;
      break;
    case Op::Multiply:
      v = x * y;
      break;
    case Op::Divide:
      if (ints) {
        // Folded by the rule every backend runs (integer_division.h), never a trapping division.
        if (in_int32(x) && in_int32(y))
          v = divide_ints(int32_t(x), int32_t(y));
        else
          known = false;
      } else if (y == 0) {
        known = false;
      } else {
        v = x / y;
      }
      break;
    case Op::Remainder:
      if (in_int32(x) && in_int32(y))
        v = remainder_ints(int32_t(x), int32_t(y));
      else
        known = false;
      break;
    case Op::Less:
      v = x < y;
      break;
    case Op::Greater:
      v = x > y;
      break;
    case Op::LessEqual:
      v = x <= y;
      break;
    case Op::GreaterEqual:
      v = x >= y;
      break;
    case Op::Equal:
      v = x == y;
      break;
    case Op::NotEqual:
      v = x != y;
      break;
    case Op::LogicalAnd:
      v = (x != 0) && (y != 0);
      break;
    case Op::LogicalOr:
      v = (x != 0) || (y != 0);
      break;
    case Op::LogicalXor:
      v = (x != 0) != (y != 0);
      break;
    case Op::BitAnd:
      v = double((long long)x & (long long)y);
      break;
    case Op::BitOr:
      v = double((long long)x | (long long)y);
      break;
    case Op::BitXor:
      v = double((long long)x ^ (long long)y);
      break;
    case Op::ShiftLeft:
      v = (y >= 0 && y < 32)
              ? double((long long)((unsigned long long)(long long)x << (long long)y) & 0xffffffffLL)
              : 0;
      break;
    case Op::ShiftRight:
      v = (y >= 0 && y < 32) ? double((long long)x >> (long long)y) : 0;
      break;
    default:
      known = false;
      break;
  }
  if (known && (!ints || std::fabs(v) <= 2147483648.0)) return v;
  return std::nullopt;
}

double Checker::convert_value(double v, const Type* t) {
  if (t->kind == TypeKind::Int) return std::trunc(v);
  if (t->kind == TypeKind::Bool) return v != 0 ? 1 : 0;
  return v;
}

// The components of a constant initialiser (for uniform defaults), or empty if unknown.
std::vector<double> Checker::constant_components(Expr* e, const Type* t) {
  std::vector<double> out;
  std::function<bool(Expr*)> collect = [&](Expr* x) -> bool {
    if (x->checked.has_value) {
      out.push_back(x->checked.constant_value);
      return true;
    }
    if (x->kind == ExprKind::Construct) {
      for (Expr* a : x->operands)
        if (!collect(a)) return false;
      return true;
    }
    return false;
  };
  if (!collect(e)) return {};
  int n = t->components();
  if (int(out.size()) == n) return out;
  if (out.size() == 1 && t->is_vector()) return std::vector<double>(size_t(n), out[0]);
  if (out.size() == 1 && t->is_matrix()) {
    std::vector<double> m(size_t(n), 0.0);
    for (int i = 0; i < t->size; ++i) m[size_t(i * t->size + i)] = out[0];
    return m;
  }
  return {};
}

}  // namespace lightshop::compiler
