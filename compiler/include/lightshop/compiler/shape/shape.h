#pragma once
// JSON shapes declared once (a .def of LIGHTSHOP_JSON_* entries) and expanded three ways: as C++
// structs (structs.inc), as the nlohmann::json writer of those structs (write.inc) and as
// TypeScript declarations (typescript.inc, which the page's type check reads). A writer fills the
// structs, so a key or a type the TypeScript names is the one the C++ writes.
//
// A .def holds, in order:
//   LIGHTSHOP_JSON_ENUM(NAME)  LIGHTSHOP_JSON_VALUE(NAME, ENUMERATOR, "TEXT") ...
//   LIGHTSHOP_JSON_END_ENUM(NAME)
//       an enum written as one of its strings (TypeScript: a union of string literals)
//   LIGHTSHOP_JSON_OBJECT(NAME)  LIGHTSHOP_JSON_FIELD(NAME, TYPE, MEMBER) ... LIGHTSHOP_JSON_END_OBJECT(NAME)
//       a struct written as an object, each member under its own name (LIGHTSHOP_JSON_NAMED_FIELD
//       (NAME, TYPE, MEMBER, "KEY") for a key that is no C++ name)
// Field types: bool, int, int64_t, double, std::string, an enum or object declared before,
// std::vector<T>, std::array<T, N> through an alias (Vec2, Vec3, IndexPair: a TypeScript tuple), Record<T>
// (an object of T by string key), Nullable<T> (T or null) and std::optional<T> (the key left out when empty).
// A user sets LIGHTSHOP_JSON_DEF to the .def's include path before including an .inc file.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace lightshop::shape {

// T, or null when empty (TypeScript `T | null`).
template <class T>
struct Nullable {
  std::optional<T> value;
  Nullable() = default;
  Nullable(T v) : value(std::move(v)) {}  // NOLINT(google-explicit-constructor)
  Nullable(std::nullopt_t) {}             // NOLINT(google-explicit-constructor)
  bool operator==(const Nullable&) const = default;
};

// An object of T by string key (TypeScript `Record<string, T>`).
template <class T>
using Record = std::map<std::string, T>;

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using IndexPair = std::array<int64_t, 2>;

// The TypeScript spelling of a field's type.
template <class T, class = void>
struct TypeScript;
template <>
struct TypeScript<bool> {
  static std::string name() { return "boolean"; }
};
template <class T>
struct TypeScript<T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>>> {
  static std::string name() { return "number"; }
};
template <>
struct TypeScript<std::string> {
  static std::string name() { return "string"; }
};
template <class T>
struct TypeScript<std::vector<T>> {
  static std::string name() {
    std::string inner = TypeScript<T>::name();
    return (inner.find(' ') != std::string::npos ? "(" + inner + ")" : inner) + "[]";
  }
};
template <class T, size_t N>
struct TypeScript<std::array<T, N>> {
  static std::string name() {
    std::string s = "[";
    for (size_t i = 0; i < N; ++i) s += (i ? ", " : "") + TypeScript<T>::name();
    return s + "]";
  }
};
template <class T>
struct TypeScript<std::map<std::string, T>> {
  static std::string name() { return "Record<string, " + TypeScript<T>::name() + ">"; }
};
template <class T>
struct TypeScript<Nullable<T>> {
  static std::string name() { return TypeScript<T>::name() + " | null"; }
};
// Declared enums and objects: the name their .def gives (shape_name, found by argument-dependent
// lookup, is declared next to each by structs.inc).
template <class T>
struct TypeScript<T, std::enable_if_t<std::is_class_v<T> || std::is_enum_v<T>,
                                      std::void_t<decltype(shape_name(static_cast<const T*>(nullptr)))>>> {
  static std::string name() { return shape_name(static_cast<const T*>(nullptr)); }
};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {
  using type = T;
};

// One member of an interface: `key: T;`, or `key?: T;` for an optional.
template <class T>
std::string typescript_field(const char* key) {
  if constexpr (IsOptional<T>::value)
    return std::string("  ") + key + "?: " + TypeScript<typename T::value_type>::name() + ";\n";
  else
    return std::string("  ") + key + ": " + TypeScript<T>::name() + ";\n";
}

}  // namespace lightshop::shape
