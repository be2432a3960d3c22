#pragma once
// Colouring for the window's editor: the shader from the compiler's own lexer (so the colours
// agree with what the compiler reads), the scene file from a small TOML scanner.
#include <cstdint>
#include <string>
#include <vector>

namespace lightshop::live {

enum class Style { Plain, Comment, Keyword, Type, Number, String, Builtin, Punctuation, Error, Header, Key };

struct Styled {
  uint32_t begin = 0, end = 0;  // byte offsets
  Style style = Style::Plain;
};

// Runs of the shader text that are not plain, in order. `LiXxx` functions and `LI_*`/`LT_*`
// constants of the standard library are Builtin.
std::vector<Styled> highlight_shader(const std::string& text);
// TOML: comments, table headers, keys, strings, numbers and booleans.
std::vector<Styled> highlight_toml(const std::string& text);

}  // namespace lightshop::live
