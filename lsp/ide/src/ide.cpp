// Helpers shared by the features.
#include "lightshop/ide/ide.h"

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace lightshop::ide {
namespace {

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

Span word_at(const SourceFile& file, FileId id, uint32_t offset) {
  const std::string& text = file.text();
  uint32_t size = static_cast<uint32_t>(text.size());
  offset = std::min(offset, size);
  uint32_t begin = offset;
  while (begin > 0 && is_word_char(text[begin - 1])) --begin;
  uint32_t end = offset;
  while (end < size && is_word_char(text[end])) ++end;
  return Span{id, begin, end};
}

const compiler::BuiltinInfo* find_builtin(std::string_view name) {
  // The table is built once and never changes, so views of its names stay valid.
  static const std::unordered_map<std::string_view, const compiler::BuiltinInfo*> by_name = [] {
    std::unordered_map<std::string_view, const compiler::BuiltinInfo*> m;
    for (const compiler::BuiltinInfo& b : compiler::builtin_info()) m.emplace(b.name, &b);
    return m;
  }();
  auto it = by_name.find(name);
  return it == by_name.end() ? nullptr : it->second;
}

std::string doc_comment(const Analysis& analysis, const Span& name) {
  int i = token_index_at(analysis, name.begin);
  if (i < 0) return {};
  const auto& tokens = analysis.tokens;
  // Back over the declaration's type and qualifiers to its first token.
  int first = i;
  while (first > 0) {
    const compiler::Token& t = tokens[static_cast<size_t>(first - 1)];
    bool part = t.kind == compiler::TokenKind::TypeName ||
                (t.kind == compiler::TokenKind::Keyword && (t.text == "const" || t.text == "uniform"));
    if (!part) break;
    --first;
  }
  // Tokens view one buffer, the file's text: the bytes between two tokens are its gaps.
  auto newlines_between = [&](const compiler::Token& a, const compiler::Token& b) {
    const char* from = a.text.data() + a.text.size();
    const char* to = b.text.data();
    int n = 0;
    for (const char* p = from; p < to; ++p) n += *p == '\n';
    return n;
  };
  std::vector<std::string_view> lines;
  const compiler::Token* below = &tokens[static_cast<size_t>(first)];
  for (int k = first - 1; k >= 0; --k) {
    const compiler::Token& t = tokens[static_cast<size_t>(k)];
    bool line = t.kind == compiler::TokenKind::LineComment;
    bool block = t.kind == compiler::TokenKind::BlockComment;
    if (!line && !block) break;
    // Only comments on the lines right above count (no blank line between), each on a line
    // of its own (not trailing the statement before).
    if (newlines_between(t, *below) != 1) break;
    if (k > 0 && newlines_between(tokens[static_cast<size_t>(k - 1)], t) == 0) break;
    lines.push_back(t.text);
    below = &t;
    if (block) break;
  }
  std::string out;
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    std::string_view c = *it;
    if (c.substr(0, 2) == "//") {
      c.remove_prefix(2);
      if (!c.empty() && c.front() == ' ') c.remove_prefix(1);
    } else if (c.substr(0, 2) == "/*") {
      c.remove_prefix(2);
      if (c.size() >= 2 && c.substr(c.size() - 2) == "*/") c.remove_suffix(2);
    }
    while (!c.empty() && (c.back() == ' ' || c.back() == '\r')) c.remove_suffix(1);
    if (!out.empty()) out += "\n";
    out += c;
  }
  return out;
}

int token_index_at(const Analysis& analysis, uint32_t offset) {
  const auto& tokens = analysis.tokens;
  auto it = std::upper_bound(tokens.begin(), tokens.end(), offset,
                             [](uint32_t o, const compiler::Token& t) { return o < t.span.begin; });
  if (it == tokens.begin()) return -1;
  return static_cast<int>(it - tokens.begin()) - 1;
}

}  // namespace lightshop::ide
