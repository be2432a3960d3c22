#include "lightshop/input/toml_bounds.h"

#include <vector>

namespace lightshop::input {

std::optional<TomlDepthError> check_toml_depth(std::string_view text, int max_depth) {
  enum class Mode { key, header, value };
  struct Open {
    char bracket;  // '[' (array) or '{' (inline table)
    int depth;     // tables and arrays around the values inside
  };
  std::vector<Open> stack;
  Mode mode = Mode::key;
  int section = 0;      // parts of the last [table] header
  int key_parts = 1;    // parts of the key being read
  int value_depth = 0;  // depth of the value after `=`
  std::size_t line = 1, line_start = 0;

  auto base = [&] { return stack.empty() ? section : stack.back().depth; };
  auto fail = [&](std::size_t at, int depth) -> std::optional<TomlDepthError> {
    return TomlDepthError{line, at - line_start + 1,
                          "keys, tables and arrays nest " + std::to_string(depth) +
                              " levels deep here (the limit is " + std::to_string(max_depth) + ")"};
  };

  std::size_t i = 0;
  const std::size_t n = text.size();
  auto newline = [&](std::size_t at) {
    ++line;
    line_start = at + 1;
  };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      newline(i);
      if (stack.empty()) mode = Mode::key, key_parts = 1;
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      // Strings (and quoted keys): skipped as TOML lexes them, counting the lines they span.
      bool multi = text.substr(i, 3) == (c == '"' ? "\"\"\"" : "'''");
      i += multi ? 3 : 1;
      while (i < n) {
        if (text[i] == '\\' && c == '"' && i + 1 < n) {
          if (text[i + 1] == '\n') newline(i + 1);
          i += 2;
          continue;
        }
        if (text[i] == '\n') {
          if (!multi) break;  // unterminated: the parser reports it
          newline(i);
        }
        if (text[i] == c && (!multi || text.substr(i, 3) == (c == '"' ? "\"\"\"" : "'''"))) {
          i += multi ? 3 : 1;
          // A multi-line string may end in up to two more quotes of its own.
          while (multi && i < n && text[i] == c) ++i;
          break;
        }
        ++i;
      }
      continue;
    }
    switch (mode) {
      case Mode::key:
        if (c == '[' && stack.empty() && key_parts == 1) {
          mode = Mode::header;
          section = 1;
          ++i;
          if (i < n && text[i] == '[') ++i;
          continue;
        }
        if (c == '.') {
          ++key_parts;
          if (base() + key_parts > max_depth) return fail(i, base() + key_parts);
        } else if (c == '=') {
          mode = Mode::value;
          value_depth = base() + key_parts;
        } else if (c == '}' && !stack.empty()) {
          stack.pop_back();  // an empty inline table, or a trailing comma
          mode = Mode::value;
          value_depth = base();
        }
        break;
      case Mode::header:
        if (c == '.') {
          ++section;
          if (section > max_depth) return fail(i, section);
        } else if (c == ']') {
          mode = Mode::value;  // what follows on the line is a comment or an error
          value_depth = section;
          if (i + 1 < n && text[i + 1] == ']') ++i;
          stack.clear();
        }
        break;
      case Mode::value:
        if (c == '[' || c == '{') {
          int depth = (stack.empty() || stack.back().bracket == '{' ? value_depth : stack.back().depth) + 1;
          if (depth > max_depth) return fail(i, depth);
          stack.push_back({c, depth});
          if (c == '{') mode = Mode::key, key_parts = 1;
        } else if ((c == ']' || c == '}') && !stack.empty()) {
          stack.pop_back();
          value_depth = base();
        } else if (c == ',' && !stack.empty() && stack.back().bracket == '{') {
          mode = Mode::key;
          key_parts = 1;
        }
        break;
    }
    ++i;
  }
  return std::nullopt;
}

}  // namespace lightshop::input
