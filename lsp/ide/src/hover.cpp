// Hover: what a name is (its type, or a library function's signatures and documentation, from
// the same table the checker uses), else the type of the innermost expression under the cursor.
#include <algorithm>

#include "lightshop/ide/ide.h"

namespace lightshop::ide {
namespace {

std::string code(const std::string& s) {
  return "```lightshop\n" + s + "\n```";
}

// What the language's own types are, for hovering over a type name.
const char* type_description(std::string_view name) {
  struct Entry {
    std::string_view name;
    const char* text;
  };
  static constexpr Entry kTypes[] = {
      {"LtBool", "a boolean"},
      {"LtInt", "a 32-bit signed integer"},
      {"LtFloat", "a 32-bit float"},
      {"LtVec2", "a vector of 2 floats (`.xy`, `.rg`, `.st`)"},
      {"LtVec3", "a vector of 3 floats (`.xyz`, `.rgb`)"},
      {"LtVec4", "a vector of 4 floats (`.xyzw`, `.rgba`); interchangeable with `LtColor`"},
      {"LtMat3", "a 3×3 float matrix, column-major"},
      {"LtMat4", "a 4×4 float matrix, column-major"},
      {"LtColor", "an RGBA colour in linear, premultiplied form; interchangeable with `LtVec4`"},
      {"LtRay", "a ray: `pos` (origin) and `dir` (direction), both `LtVec3`"},
  };
  for (const Entry& e : kTypes)
    if (e.name == name) return e.text;
  return nullptr;
}

std::string builtin_markdown(const compiler::BuiltinInfo& b) {
  std::string sigs;
  for (const std::string& sig : b.signatures) sigs += (sigs.empty() ? "" : "\n") + sig;
  std::string md = code(sigs);
  md += b.is_constant ? "\n\nlibrary constant" : "";
  if (!b.doc.empty()) md += "\n\n" + b.doc;
  return md;
}

std::string kind_phrase(compiler::SymbolKind kind) {
  using K = compiler::SymbolKind;
  switch (kind) {
    case K::Variable:
      return "variable";
    case K::Constant:
      return "constant";
    case K::Parameter:
      return "parameter";
    case K::Uniform:
      return "uniform (set by the scene, `--set` or the window)";
    case K::Function:
      return "function";
    case K::BuiltinFunction:
      return "library function";
    case K::BuiltinConstant:
      return "library constant";
    case K::SceneCamera:
      return "scene camera";
    case K::SceneLightField:
      return "scene light field";
  }
  return "";
}

std::string symbol_markdown(const Analysis& analysis, const compiler::Symbol& s,
                            const compiler::SceneSymbols* scene) {
  using K = compiler::SymbolKind;
  std::string md;
  switch (s.kind) {
    case K::BuiltinFunction: {
      const compiler::BuiltinInfo* b = find_builtin(s.name);
      std::string sigs;
      if (b) {
        for (const std::string& sig : b->signatures) sigs += (sigs.empty() ? "" : "\n") + sig;
      }
      if (sigs.empty()) sigs = s.type;
      md = code(sigs);
      std::string doc = !s.detail.empty() ? s.detail : (b ? b->doc : "");
      if (!doc.empty()) md += "\n\n" + doc;
      return md;
    }
    case K::Function: {
      md = code(s.type);
      std::string doc = s.declared_at ? doc_comment(analysis, s.name_span) : "";
      if (!doc.empty()) return md + "\n\n" + doc;
      break;
    }
    case K::SceneCamera:
    case K::SceneLightField: {
      std::string id;
      if (scene) {
        if (const compiler::SceneObject* o = scene->find(s.name)) id = " = " + std::to_string(o->id);
      }
      md = code("const LtInt " + s.name + id);
      md += "\n\n" + kind_phrase(s.kind);
      if (!id.empty()) md += ", id" + id.substr(2);
      return md;
    }
    case K::Uniform:
      md = code("uniform " + s.type + " " + s.name);
      break;
    case K::Constant:
    case K::BuiltinConstant:
      md = code("const " + s.type + " " + s.name);
      break;
    default:
      md = code(s.type + " " + s.name);
      break;
  }
  md += "\n\n" + kind_phrase(s.kind);
  if (!s.detail.empty()) md += "\n\n" + s.detail;
  // Globals (uniforms above all) are documented by the comment above them.
  if (s.declared_at && s.parent < 0) {
    std::string doc = doc_comment(analysis, s.name_span);
    if (!doc.empty()) md += "\n\n" + doc;
  }
  return md;
}

}  // namespace

std::optional<Hover> hover(const Analysis& analysis, const SourceFile& file, uint32_t offset,
                           const compiler::SceneSymbols* scene) {
  (void)file;
  int ti = token_index_at(analysis, offset);
  const compiler::Token* token = nullptr;
  if (ti >= 0) {
    const compiler::Token& t = analysis.tokens[static_cast<size_t>(ti)];
    if (offset < t.span.end || (offset == t.span.end && offset > t.span.begin)) token = &t;
  }
  if (token &&
      (token->kind == compiler::TokenKind::LineComment || token->kind == compiler::TokenKind::BlockComment))
    return std::nullopt;

  const compiler::Reference* ref = analysis.reference_at(offset);
  if (ref && ref->symbol >= 0 && ref->symbol < static_cast<int>(analysis.symbols.size()))
    return Hover{ref->span,
                 symbol_markdown(analysis, analysis.symbols[static_cast<size_t>(ref->symbol)], scene)};

  // Library names the checker did not record as references (constants, calls it could not
  // resolve) are still described by the library's table.
  if (token && token->kind == compiler::TokenKind::Identifier) {
    if (const compiler::BuiltinInfo* b = find_builtin(token->text))
      return Hover{token->span, builtin_markdown(*b)};
  }
  if (token && token->kind == compiler::TokenKind::TypeName) {
    if (const char* d = type_description(token->text))
      return Hover{token->span, code(std::string(token->text)) + "\n\n" + d};
  }
  if (token && token->kind == compiler::TokenKind::Keyword) return std::nullopt;

  // The innermost expression containing the cursor: the shortest span, the last of equals.
  const compiler::ExpressionType* best = nullptr;
  for (const compiler::ExpressionType& e : analysis.expression_types) {
    if (e.span.begin > offset) continue;
    if (offset >= e.span.end) continue;
    if (e.type.empty()) continue;
    if (!best || e.span.end - e.span.begin <= best->span.end - best->span.begin) best = &e;
  }
  if (!best) return std::nullopt;
  return Hover{best->span, code(best->type)};
}

}  // namespace lightshop::ide
