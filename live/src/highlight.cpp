#include "lightshop/live/highlight.h"

#include <cctype>

#include "lightshop/compiler/tokens.h"

namespace lightshop::live {

std::vector<Styled> highlight_shader(const std::string& text) {
  SourceFile file("", text);
  DiagnosticList ignored;  // the build reports them
  std::vector<Styled> out;
  for (const compiler::Token& t : compiler::lex(file, 0, ignored)) {
    Style style = Style::Plain;
    switch (t.kind) {
      case compiler::TokenKind::LineComment:
      case compiler::TokenKind::BlockComment:
        style = Style::Comment;
        break;
      case compiler::TokenKind::Keyword:
        style = Style::Keyword;
        break;
      case compiler::TokenKind::TypeName:
        style = Style::Type;
        break;
      case compiler::TokenKind::IntLiteral:
      case compiler::TokenKind::FloatLiteral:
        style = Style::Number;
        break;
      case compiler::TokenKind::StringLiteral:
        style = Style::String;
        break;
      case compiler::TokenKind::Punct:
        style = Style::Punctuation;
        break;
      case compiler::TokenKind::Error:
        style = Style::Error;
        break;
      case compiler::TokenKind::Identifier: {
        std::string_view n = t.text;
        bool library =
            (n.size() > 2 && n.starts_with("Li") && std::isupper(static_cast<unsigned char>(n[2]))) ||
            n.starts_with("LI_") || n.starts_with("LT_");
        style = library ? Style::Builtin : Style::Plain;
        break;
      }
      case compiler::TokenKind::EndOfFile:
        break;
    }
    if (style != Style::Plain && t.span.end > t.span.begin) out.push_back({t.span.begin, t.span.end, style});
  }
  return out;
}

std::vector<Styled> highlight_toml(const std::string& text) {
  std::vector<Styled> out;
  auto u = [](size_t v) { return static_cast<uint32_t>(v); };
  size_t line = 0;
  while (line < text.size()) {
    size_t end = text.find('\n', line);
    if (end == std::string::npos) end = text.size();
    size_t i = line;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    bool value_part = false;
    if (i < end && text[i] == '[' && text.find('=', i) > end) {
      size_t close = text.find(']', i);
      size_t stop = close == std::string::npos || close > end ? end : close + 1;
      if (i + 1 < end && text[i + 1] == '[')
        stop = std::min(end, text.find("]]", i) == std::string::npos ? end : text.find("]]", i) + 2);
      out.push_back({u(i), u(stop), Style::Header});
      i = stop;
    }
    while (i < end) {
      char c = text[i];
      if (c == '#') {
        out.push_back({u(i), u(end), Style::Comment});
        break;
      }
      if (c == '"' || c == '\'') {
        size_t j = i + 1;
        while (j < end && text[j] != c) j += (text[j] == '\\' && c == '"') ? 2 : 1;
        j = std::min(end, j + 1);
        out.push_back({u(i), u(j), value_part ? Style::String : Style::Key});
        i = j;
        continue;
      }
      if (c == '=') {
        value_part = true;
        ++i;
        continue;
      }
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == '.') {
        size_t j = i;
        while (j < end && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' ||
                           text[j] == '-' || text[j] == '+' || text[j] == '.'))
          ++j;
        std::string_view word(text.data() + i, j - i);
        Style style = !value_part                           ? Style::Key
                      : (word == "true" || word == "false") ? Style::Keyword
                      : (std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-' ||
                         word[0] == '+' || word[0] == '.')
                          ? Style::Number
                          : Style::Plain;
        if (style != Style::Plain) out.push_back({u(i), u(j), style});
        i = j;
        continue;
      }
      ++i;
    }
    line = end + 1;
  }
  return out;
}

}  // namespace lightshop::live
