// The outline: functions, uniforms, constants, globals and structs with their fields. Locals and
// parameters are left out (as clangd and rust-analyzer do): they clutter the outline, and a
// 2,000-function document would send tens of thousands of them after every change.
#include <algorithm>

#include "lightshop/ide/ide.h"

namespace lightshop::ide {
namespace {

using compiler::SymbolKind;
using compiler::TokenKind;

bool punct(const compiler::Token& t, std::string_view s) {
  return t.kind == TokenKind::Punct && t.text == s;
}

// The whole declaration around a name: back over its type and qualifiers, forward to the end of
// the body or the `;`.
Span declaration_range(const Analysis& analysis, const Span& name) {
  const auto& tokens = analysis.tokens;
  int i = token_index_at(analysis, name.begin);
  if (i < 0) return name;
  auto qualifier = [](const compiler::Token& t) {
    return t.kind == TokenKind::Keyword && (t.text == "const" || t.text == "uniform" || t.text == "in" ||
                                            t.text == "out" || t.text == "inout" || t.text == "struct");
  };
  int first = i;
  if (first > 0 && (tokens[static_cast<size_t>(first - 1)].kind == TokenKind::TypeName ||
                    tokens[static_cast<size_t>(first - 1)].kind == TokenKind::Identifier))
    --first;
  while (first > 0 && qualifier(tokens[static_cast<size_t>(first - 1)])) --first;
  uint32_t end = name.end;
  int depth = 0;
  for (size_t k = static_cast<size_t>(i) + 1; k < tokens.size(); ++k) {
    const compiler::Token& t = tokens[k];
    if (t.kind == TokenKind::EndOfFile) break;
    if (punct(t, "(") || punct(t, "[") || punct(t, "{")) {
      ++depth;
    } else if (punct(t, ")") || punct(t, "]") || punct(t, "}")) {
      if (depth == 0) break;  // a parameter's end
      --depth;
      end = t.span.end;
      if (depth == 0 && punct(t, "}")) break;
      continue;
    } else if (depth == 0 && (punct(t, ";") || punct(t, ","))) {
      if (punct(t, ";")) end = t.span.end;
      break;
    }
    end = t.span.end;
  }
  return Span{name.file, tokens[static_cast<size_t>(first)].span.begin, end};
}

OutlineKind outline_kind(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Function:
      return OutlineKind::Function;
    case SymbolKind::Constant:
      return OutlineKind::Constant;
    case SymbolKind::Uniform:
      return OutlineKind::Uniform;
    case SymbolKind::Parameter:
      return OutlineKind::Parameter;
    default:
      return OutlineKind::Variable;
  }
}

// The structs declared at file scope, read from the tokens (a struct is a type, not a symbol of
// the analysis): `struct Name { Type a; Type b[N], c; };` gives `Name` with the fields a, b, c
// as children, each with its type (and array size) as the detail.
void add_structs(const Analysis& analysis, FileId file, std::vector<OutlineSymbol>& out) {
  std::vector<const compiler::Token*> tokens;
  for (const compiler::Token& t : analysis.tokens)
    if (t.kind != TokenKind::LineComment && t.kind != TokenKind::BlockComment &&
        t.kind != TokenKind::EndOfFile && t.span.file == file)
      tokens.push_back(&t);
  int depth = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const compiler::Token& t = *tokens[i];
    if (punct(t, "{")) ++depth;
    if (punct(t, "}")) depth = std::max(0, depth - 1);
    if (depth != 0 || t.kind != TokenKind::Keyword || t.text != "struct" || i + 2 >= tokens.size() ||
        tokens[i + 1]->kind != TokenKind::Identifier || !punct(*tokens[i + 2], "{"))
      continue;
    OutlineSymbol s;
    s.name = std::string(tokens[i + 1]->text);
    s.detail = "struct";
    s.kind = OutlineKind::Struct;
    s.selection = tokens[i + 1]->span;
    s.range = Span{file, t.span.begin, tokens[i + 2]->span.end};
    std::string type;  // the current field declaration's type
    size_t k = i + 3;
    for (; k < tokens.size() && !punct(*tokens[k], "}"); ++k) {
      const compiler::Token& f = *tokens[k];
      if (punct(f, ";")) {
        type.clear();
        continue;
      }
      const bool named =
          f.kind == TokenKind::Identifier && k + 1 < tokens.size() &&
          (punct(*tokens[k + 1], ";") || punct(*tokens[k + 1], ",") || punct(*tokens[k + 1], "["));
      if (!named) {
        if (type.empty() && (f.kind == TokenKind::TypeName || f.kind == TokenKind::Identifier)) type = f.text;
        continue;
      }
      OutlineSymbol field;
      field.name = std::string(f.text);
      field.detail = type;
      field.kind = OutlineKind::Field;
      field.selection = f.span;
      field.range = f.span;
      // An array field: its size belongs to the detail and the range.
      while (k + 1 < tokens.size() && punct(*tokens[k + 1], "[")) {
        field.detail += "[";
        for (k += 2; k < tokens.size() && !punct(*tokens[k], "]"); ++k) field.detail += tokens[k]->text;
        field.detail += "]";
        if (k < tokens.size()) field.range.end = tokens[k]->span.end;
      }
      s.children.push_back(std::move(field));
    }
    if (k < tokens.size()) {
      s.range.end = tokens[k]->span.end;
      if (k + 1 < tokens.size() && punct(*tokens[k + 1], ";")) s.range.end = tokens[k + 1]->span.end;
    }
    out.push_back(std::move(s));
    i = k;  // past the struct's closing brace: depth is 0 again
  }
}

}  // namespace

std::vector<OutlineSymbol> document_symbols(const Analysis& analysis, FileId file) {
  const auto& symbols = analysis.symbols;
  auto make = [&](int index) {
    const compiler::Symbol& s = symbols[static_cast<size_t>(index)];
    OutlineSymbol o;
    o.name = s.name;
    o.detail = s.type;
    o.kind = outline_kind(s.kind);
    o.selection = s.name_span;
    o.range = declaration_range(analysis, s.name_span);
    if (o.range.begin > o.selection.begin) o.range.begin = o.selection.begin;
    if (o.range.end < o.selection.end) o.range.end = o.selection.end;
    return o;
  };
  std::vector<OutlineSymbol> out;
  for (size_t i = 0; i < symbols.size(); ++i) {
    const compiler::Symbol& s = symbols[i];
    if (!s.declared_at || s.name_span.file != file || s.parent >= 0) continue;
    using K = SymbolKind;
    if (s.kind == K::BuiltinFunction || s.kind == K::BuiltinConstant || s.kind == K::SceneCamera ||
        s.kind == K::SceneLightField)
      continue;
    out.push_back(make(static_cast<int>(i)));
  }
  add_structs(analysis, file, out);
  std::stable_sort(out.begin(), out.end(), [](const OutlineSymbol& a, const OutlineSymbol& b) {
    return a.range.begin < b.range.begin;
  });
  return out;
}

}  // namespace lightshop::ide
