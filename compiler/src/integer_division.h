#pragma once
// Integer division and remainder, defined for every pair of LtInt operands (docs/language.md,
// "Operators"). GLSL leaves `x / 0`, `x % 0` and `INT_MIN / -1` undefined, and a driver that
// folds or runs them on the CPU traps (SIGFPE), so the language defines them and every backend
// computes the same:
//   x / 0 == 0 and x % 0 == 0;
//   x / -1 == -x, wrapping as two's complement (INT_MIN / -1 == INT_MIN), and x % -1 == 0;
//   otherwise the quotient truncates toward zero and x % y == x - (x / y) * y (the sign of x).
// The checker folds constants with these functions, the interpreter runs them, and the GLSL
// writer divides through kIntegerDivisionGlsl, which computes the same without a division that
// can trap.
#include <cstdint>
#include <string_view>

#include "operators.h"
#include "types.h"

namespace lightshop::compiler {

// `/` or `%` with an integer result (scalar or vector): divided by the rule above.
inline bool divides_integers(Op op, const Type* result) {
  return (op == Op::Divide || op == Op::Remainder) && result && result->base() == TypeKind::Int;
}

inline int32_t divide_ints(int32_t a, int32_t b) {
  if (b == 0) return 0;
  if (b == -1) return static_cast<int32_t>(0u - static_cast<uint32_t>(a));
  return a / b;
}

inline int32_t remainder_ints(int32_t a, int32_t b) {
  if (b == 0 || b == -1) return 0;
  return a % b;
}

// The GLSL the writer emits once a program divides integers: `ls_div` and `ls_mod` for LtInt and
// each LtIVec (both operands of one type; the writer widens a scalar), and `ls_div_assign` and
// `ls_mod_assign` for `/=` and `%=`, whose `inout` target is evaluated once as the operator's is.
// The divisor is never 0 or -1 (those are selected after), and the remainder is computed from the
// quotient because GLSL leaves `%` undefined for negative operands.
inline constexpr std::string_view kIntegerDivisionGlsl = R"(int ls_div(int a, int b) {
  int q = a / ((b == 0 || b == -1) ? 1 : b);
  return b == 0 ? 0 : (b == -1 ? -q : q);
}
int ls_mod(int a, int b) {
  int d = (b == 0 || b == -1) ? 1 : b;
  return a - (a / d) * d;
}
ivec2 ls_div(ivec2 a, ivec2 b) { return ivec2(ls_div(a.x, b.x), ls_div(a.y, b.y)); }
ivec3 ls_div(ivec3 a, ivec3 b) { return ivec3(ls_div(a.x, b.x), ls_div(a.y, b.y), ls_div(a.z, b.z)); }
ivec4 ls_div(ivec4 a, ivec4 b) { return ivec4(ls_div(a.xy, b.xy), ls_div(a.zw, b.zw)); }
ivec2 ls_mod(ivec2 a, ivec2 b) { return ivec2(ls_mod(a.x, b.x), ls_mod(a.y, b.y)); }
ivec3 ls_mod(ivec3 a, ivec3 b) { return ivec3(ls_mod(a.x, b.x), ls_mod(a.y, b.y), ls_mod(a.z, b.z)); }
ivec4 ls_mod(ivec4 a, ivec4 b) { return ivec4(ls_mod(a.xy, b.xy), ls_mod(a.zw, b.zw)); }
int ls_div_assign(inout int a, int b) { a = ls_div(a, b); return a; }
ivec2 ls_div_assign(inout ivec2 a, ivec2 b) { a = ls_div(a, b); return a; }
ivec3 ls_div_assign(inout ivec3 a, ivec3 b) { a = ls_div(a, b); return a; }
ivec4 ls_div_assign(inout ivec4 a, ivec4 b) { a = ls_div(a, b); return a; }
int ls_mod_assign(inout int a, int b) { a = ls_mod(a, b); return a; }
ivec2 ls_mod_assign(inout ivec2 a, ivec2 b) { a = ls_mod(a, b); return a; }
ivec3 ls_mod_assign(inout ivec3 a, ivec3 b) { a = ls_mod(a, b); return a; }
ivec4 ls_mod_assign(inout ivec4 a, ivec4 b) { a = ls_mod(a, b); return a; }
)";

}  // namespace lightshop::compiler
