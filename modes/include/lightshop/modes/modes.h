#pragma once
// The light-field modes (modes.def) as C++: one enum per kind of mode, whose enumerators' values
// are the integers of the GLSL contract, and the names and parsers every layer uses. The scene
// library, the light-field library, the runtime, the C API, Python and the page all take these
// types and spellings from here.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightshop::modes {

#define LIGHTSHOP_MODE_ENUM_VALUE(name, value, text, meaning) name = value,
enum class Sampling : int {
#define LIGHTSHOP_SAMPLING LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
enum class Wrap : int {
#define LIGHTSHOP_WRAP LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
enum class Content : int {
#define LIGHTSHOP_CONTENT LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
enum class Decode : int {
#define LIGHTSHOP_DECODE LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
enum class Layout : int {
#define LIGHTSHOP_LAYOUT LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
enum class Kind : int {
#define LIGHTSHOP_KIND LIGHTSHOP_MODE_ENUM_VALUE
#include "lightshop/modes/modes.def"
};
#undef LIGHTSHOP_MODE_ENUM_VALUE

// One row of the table.
struct ModeInfo {
  std::string_view type;  // "Sampling"
  std::string_view name;  // the enumerator: "quadralinear"
  int value;              // the GLSL contract's integer
  std::string_view text;  // as files and bindings spell it: "quadralinear", "ray-table"
  std::string_view meaning;
};
inline constexpr ModeInfo kAll[] = {
#define LIGHTSHOP_MODE(Type, name, value, text, meaning) {#Type, #name, value, text, meaning},
#include "lightshop/modes/modes.def"
};

struct ModeTypeInfo {
  std::string_view type;          // "Sampling"
  std::string_view key;           // the attribute or field: "sampling"
  std::string_view default_name;  // the enumerator a light field has unless told otherwise
  std::string_view meaning;
};
inline constexpr ModeTypeInfo kTypes[] = {
#define LIGHTSHOP_MODE_TYPE(Type, key, default_name, meaning) {#Type, key, #default_name, meaning},
#include "lightshop/modes/modes.def"
};

// Per enum: its row in kTypes and its default.
template <class E>
struct Traits;
#define LIGHTSHOP_MODE_TYPE(Type, key_, default_name, meaning) \
  template <>                                                  \
  struct Traits<Type> {                                        \
    static constexpr std::string_view type = #Type;            \
    static constexpr std::string_view key = key_;              \
    static constexpr Type default_value = Type::default_name;  \
  };
#include "lightshop/modes/modes.def"

template <class E>
concept Mode = requires {
  Traits<E>::default_value;
};

// The integer the GLSL contract uses for `mode` (the uniform, the `LS_LF_<id>_*` define).
template <Mode E>
constexpr int value(E mode) {
  return static_cast<int>(mode);
}

// The mode's text ("quadralinear", "ray-table"); empty for a value outside the table.
template <Mode E>
constexpr std::string_view name(E mode) {
  for (const ModeInfo& m : kAll)
    if (m.type == Traits<E>::type && m.value == static_cast<int>(mode)) return m.text;
  return {};
}

// The mode spelt `text`, or nullopt.
template <Mode E>
constexpr std::optional<E> parse(std::string_view text) {
  for (const ModeInfo& m : kAll)
    if (m.type == Traits<E>::type && m.text == text) return static_cast<E>(m.value);
  return std::nullopt;
}

// The mode whose GLSL integer is `v`, or nullopt (for values read from files and bindings).
template <Mode E>
constexpr std::optional<E> from_value(int v) {
  for (const ModeInfo& m : kAll)
    if (m.type == Traits<E>::type && m.value == v) return static_cast<E>(m.value);
  return std::nullopt;
}

// Every value with its text, in the table's order.
template <Mode E>
std::vector<std::pair<std::string_view, E>> options() {
  std::vector<std::pair<std::string_view, E>> out;
  for (const ModeInfo& m : kAll)
    if (m.type == Traits<E>::type) out.emplace_back(m.text, static_cast<E>(m.value));
  return out;
}

// The texts of every value, for messages: `"border", "clamp" or "repeat"`.
template <Mode E>
std::string choices() {
  std::string out;
  int n = 0, count = 0;
  for (const ModeInfo& m : kAll) count += m.type == Traits<E>::type;
  for (const ModeInfo& m : kAll) {
    if (m.type != Traits<E>::type) continue;
    if (n > 0) out += n + 1 == count ? " or " : ", ";
    out += "\"" + std::string(m.text) + "\"";
    ++n;
  }
  return out;
}

}  // namespace lightshop::modes
