#pragma once
// Helpers over interp::Value shared by the evaluator and the library functions.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "ast.h"
#include "checker.h"
#include "integer_division.h"
#include "lightshop/interp/interpreter.h"

namespace lightshop::interp {

using compiler::Type;
using compiler::TypeKind;

// Arrays and structs hold their elements (a struct one per field, in order), not lanes.
inline bool holds_elements(const Type* t) {
  return t->kind == TypeKind::Array || t->kind == TypeKind::Struct;
}

inline Value make_value(const Type* t) {
  Value v;
  v.type = t;
  if (t && t->kind == TypeKind::Array)
    v.elements.assign(static_cast<size_t>(t->size), make_value(t->element));
  if (t && t->kind == TypeKind::Struct) {
    v.elements.reserve(t->fields.size());
    for (const compiler::StructField& f : t->fields) v.elements.push_back(make_value(f.type));
  }
  return v;
}

// Lanes a type's values use (rays 6, arrays and structs 0: they hold elements).
inline int lane_count(const Type* t) {
  if (t->kind == TypeKind::Ray) return 6;
  if (holds_elements(t) || t->kind == TypeKind::Void || t->kind == TypeKind::Error) return 0;
  return t->components();
}

// 32-bit integer arithmetic that wraps (GLSL) without C++'s undefined behaviour.
inline int32_t wrap_add(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
}
inline int32_t wrap_sub(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) - static_cast<uint32_t>(b));
}
inline int32_t wrap_mul(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) * static_cast<uint32_t>(b));
}
inline int32_t wrap_neg(int32_t a) {
  return static_cast<int32_t>(0u - static_cast<uint32_t>(a));
}
// LightShop's integer division and remainder, defined for every operand (integer_division.h).
using compiler::divide_ints;
using compiler::remainder_ints;
// Shift counts outside [0, 31] are undefined in GLSL; the interpreter uses the low five bits.
inline int32_t shift_left(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) << (b & 31));
}
inline int32_t shift_right(int32_t a, int32_t b) {
  return a >> (b & 31);
}

// float -> int: truncation toward zero; values outside the range are undefined in GLSL, here
// they saturate (NaN gives 0).
inline int32_t float_to_int(float f) {
  if (std::isnan(f)) return 0;
  if (f >= 2147483648.0f) return INT32_MAX;
  if (f <= -2147483648.0f) return INT32_MIN;
  return static_cast<int32_t>(f);
}

// One lane converted from base `from` to base `to`.
inline Lane convert_lane(Lane l, TypeKind from, TypeKind to) {
  Lane out;
  out.i = 0;
  if (from == to) return l;
  switch (to) {
    case TypeKind::Float:
      out.f = from == TypeKind::Int ? static_cast<float>(l.i) : (l.i ? 1.0f : 0.0f);
      break;
    case TypeKind::Int:
      out.i = from == TypeKind::Float ? float_to_int(l.f) : (l.i ? 1 : 0);
      break;
    case TypeKind::Bool:
      out.i = from == TypeKind::Float ? (l.f != 0.0f ? 1 : 0) : (l.i != 0 ? 1 : 0);
      break;
    default:
      break;
  }
  return out;
}

inline bool lanes_equal(const Value& a, const Value& b) {
  if (holds_elements(a.type)) {
    for (size_t i = 0; i < a.elements.size(); ++i)
      if (!lanes_equal(a.elements[i], b.elements[i])) return false;
    return true;
  }
  const int n = lane_count(a.type);
  const bool floats = a.type->kind == TypeKind::Ray || a.type->base() == TypeKind::Float;
  for (int i = 0; i < n; ++i) {
    if (floats ? a.lanes[i].f != b.lanes[i].f : a.lanes[i].i != b.lanes[i].i) return false;
  }
  return true;
}

}  // namespace lightshop::interp
