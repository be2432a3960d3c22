#pragma once
// toml++ parses dotted keys (`a.b.c = 1`) and table headers (`[a.b.c]`) recursively, one level
// per part, and builds tables as deep; 100 000 parts overflow the stack. It bounds nested arrays
// and inline tables (256) but not dotted keys. This scanner runs before the parser and refuses
// a document whose tables would nest deeper than a limit no real file approaches.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace lightshop::input {

// Scene files and manifests nest two or three levels deep; 64 leaves room for anything real.
inline constexpr int kMaxTomlDepth = 64;

struct TomlDepthError {
  std::size_t line = 1, column = 1;  // 1-based, of the key part or bracket that went too deep
  std::string message;
};

// Scans TOML text (strings and comments are skipped as TOML lexes them) and reports the first
// place where a key, table header, array or inline table would nest deeper than `max_depth`
// levels in total. A document the scanner accepts may still be invalid TOML; the parser says so.
std::optional<TomlDepthError> check_toml_depth(std::string_view text, int max_depth = kMaxTomlDepth);

}  // namespace lightshop::input
