// Completion: after `.`, the fields of a ray or struct and the swizzles of a vector; elsewhere
// the names in scope (locals first), the scene's names, the library, types and keywords.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>

#include "lightshop/ide/ide.h"

namespace lightshop::ide {
namespace {

using compiler::SymbolKind;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Components and element type of a vector type; 0 when not a vector.
struct VectorShape {
  int size = 0;
  std::string scalar;
  std::string prefix;  // "LtVec", "LtIVec", "LtBVec"
};

VectorShape vector_shape(const std::string& type) {
  struct Entry {
    const char* name;
    int size;
    const char* scalar;
    const char* prefix;
  };
  static constexpr Entry kVectors[] = {
      {"LtVec2", 2, "LtFloat", "LtVec"},  {"LtVec3", 3, "LtFloat", "LtVec"},
      {"LtVec4", 4, "LtFloat", "LtVec"},  {"LtColor", 4, "LtFloat", "LtVec"},
      {"vec2", 2, "LtFloat", "LtVec"},    {"vec3", 3, "LtFloat", "LtVec"},
      {"vec4", 4, "LtFloat", "LtVec"},    {"LtIVec2", 2, "LtInt", "LtIVec"},
      {"LtIVec3", 3, "LtInt", "LtIVec"},  {"LtIVec4", 4, "LtInt", "LtIVec"},
      {"ivec2", 2, "LtInt", "LtIVec"},    {"ivec3", 3, "LtInt", "LtIVec"},
      {"ivec4", 4, "LtInt", "LtIVec"},    {"LtBVec2", 2, "LtBool", "LtBVec"},
      {"LtBVec3", 3, "LtBool", "LtBVec"}, {"LtBVec4", 4, "LtBool", "LtBVec"},
      {"bvec2", 2, "LtBool", "LtBVec"},   {"bvec3", 3, "LtBool", "LtBVec"},
      {"bvec4", 4, "LtBool", "LtBVec"},
  };
  for (const Entry& e : kVectors)
    if (type == e.name) return VectorShape{e.size, e.scalar, e.prefix};
  return {};
}

std::string vector_type(const VectorShape& shape, size_t n) {
  if (n == 1) return shape.scalar;
  return shape.prefix + std::to_string(n);
}

void member_items(const std::string& type, std::vector<CompletionItem>& items) {
  if (type == "LtRay") {
    items.push_back({"pos", CompletionKind::Field, "LtVec3", "the ray's origin", "0pos"});
    items.push_back({"dir", CompletionKind::Field, "LtVec3", "the ray's direction", "0dir"});
    return;
  }
  VectorShape shape = vector_shape(type);
  if (shape.size > 0) {
    // Single components, then the usual groups of each naming set; other swizzles are typed.
    static constexpr const char* kSets[] = {"xyzw", "rgba", "stpq"};
    int rank = 0;
    for (const char* set : kSets) {
      std::string letters(set, static_cast<size_t>(shape.size));
      for (size_t n = 1; n <= letters.size(); ++n) {
        if (n == 1) {
          for (char c : letters) {
            std::string label(1, c);
            items.push_back({label, CompletionKind::Field, shape.scalar, "", std::to_string(rank) + label});
          }
        } else {
          std::string label = letters.substr(0, n);
          items.push_back(
              {label, CompletionKind::Field, vector_type(shape, n), "swizzle", std::to_string(rank) + label});
        }
      }
      ++rank;
    }
  }
}

// The type of the expression that ends at `end` (just before a `.`).
std::string type_ending_at(const Analysis& analysis, uint32_t end) {
  const compiler::ExpressionType* best = nullptr;
  for (const compiler::ExpressionType& e : analysis.expression_types) {
    if (e.span.end != end || e.type.empty()) continue;
    if (!best || e.span.begin < best->span.begin) best = &e;
  }
  if (best) return best->type;
  if (end > 0) {
    const compiler::Reference* ref = analysis.reference_at(end - 1);
    if (ref && ref->span.end == end && ref->symbol >= 0 &&
        ref->symbol < static_cast<int>(analysis.symbols.size()))
      return analysis.symbols[static_cast<size_t>(ref->symbol)].type;
  }
  return {};
}

CompletionKind kind_of(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Variable:
      return CompletionKind::Variable;
    case SymbolKind::Constant:
      return CompletionKind::Constant;
    case SymbolKind::Parameter:
      return CompletionKind::Parameter;
    case SymbolKind::Uniform:
      return CompletionKind::Variable;
    case SymbolKind::Function:
      return CompletionKind::Function;
    case SymbolKind::BuiltinFunction:
      return CompletionKind::Function;
    case SymbolKind::BuiltinConstant:
      return CompletionKind::Constant;
    case SymbolKind::SceneCamera:
    case SymbolKind::SceneLightField:
      return CompletionKind::Scene;
  }
  return CompletionKind::Variable;
}

// Locals, then the file's globals, then the scene, then the library, then types and keywords.
char rank_of(SymbolKind kind, int parent) {
  switch (kind) {
    case SymbolKind::Parameter:
      return '0';
    case SymbolKind::Variable:
    case SymbolKind::Constant:
      return parent >= 0 ? '0' : '1';
    case SymbolKind::Uniform:
    case SymbolKind::Function:
      return '1';
    case SymbolKind::SceneCamera:
    case SymbolKind::SceneLightField:
      return '2';
    case SymbolKind::BuiltinFunction:
    case SymbolKind::BuiltinConstant:
      return '3';
  }
  return '5';
}

std::string library_detail(const compiler::BuiltinInfo& b) {
  if (b.signatures.empty()) return {};
  std::string d = b.signatures.front();
  if (b.signatures.size() > 1)
    d += " (+" + std::to_string(b.signatures.size() - 1) + " overload" +
         (b.signatures.size() > 2 ? "s" : "") + ")";
  return d;
}

}  // namespace

namespace {

bool is_punct_token(const compiler::Token& t, std::string_view p) {
  return t.kind == compiler::TokenKind::Punct && t.text == p;
}

// Completion items when `offset` lies inside `[[ ... ]]`, else nullopt.
std::optional<std::vector<CompletionItem>> metadata_items(const Analysis& analysis, uint32_t offset) {
  const auto& tokens = analysis.tokens;
  int last = -1;  // the last significant token before offset
  for (size_t i = 0; i < tokens.size() && tokens[i].span.end <= offset; ++i)
    if (tokens[i].kind != compiler::TokenKind::LineComment &&
        tokens[i].kind != compiler::TokenKind::BlockComment)
      last = static_cast<int>(i);
  // Walk back to an opening `[[` without meeting `]]` or `;`.
  int open = -1;
  for (int i = last; i >= 1; --i) {
    const compiler::Token& t = tokens[static_cast<size_t>(i)];
    if (is_punct_token(t, ";") || is_punct_token(t, "{") || is_punct_token(t, "}")) return std::nullopt;
    if (is_punct_token(t, "]") && is_punct_token(tokens[static_cast<size_t>(i - 1)], "]"))
      return std::nullopt;
    if (is_punct_token(t, "[") && is_punct_token(tokens[static_cast<size_t>(i - 1)], "[")) {
      open = i;
      break;
    }
  }
  if (open < 0) return std::nullopt;
  std::vector<CompletionItem> items;
  const compiler::Token& prev = tokens[static_cast<size_t>(last)];
  if (is_punct_token(prev, "=") && last >= 1 && tokens[static_cast<size_t>(last - 1)].text == "widget") {
    for (const auto& [name, doc] : compiler::metadata_widgets())
      items.push_back({"\"" + std::string(name) + "\"", CompletionKind::Constant, "widget", std::string(doc),
                       "1" + std::string(name)});
    return items;
  }
  if (prev.kind == compiler::TokenKind::TypeName ||
      (prev.kind == compiler::TokenKind::Identifier && prev.text == "string")) {
    std::string_view type =
        prev.text == "int" || prev.text == "LtInt" || prev.text == "LtFloat" ? "float" : prev.text;
    for (const compiler::MetadataKey& k : compiler::metadata_keys())
      if (k.type == type)
        items.push_back({std::string(k.name), CompletionKind::Field, std::string(k.type), std::string(k.doc),
                         "1" + std::string(k.name)});
    return items;
  }
  if (last == open || is_punct_token(prev, ",")) {
    for (const compiler::MetadataKey& k : compiler::metadata_keys())
      items.push_back({std::string(k.type) + " " + std::string(k.name), CompletionKind::Field,
                       "design metadata", std::string(k.doc), "1" + std::string(k.name)});
    return items;
  }
  return items;  // after a name or a value: nothing fits but `=`, `,` or `]]`
}

}  // namespace

Completion complete(const Analysis& analysis, const SourceFile& file, uint32_t offset,
                    const compiler::SceneSymbols* scene) {
  Completion result;
  const std::string& text = file.text();
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text.size()));
  FileId id = analysis.tokens.empty() ? 0 : analysis.tokens.back().span.file;
  Span word = word_at(file, id, offset);
  result.replace = Span{id, word.begin, offset};

  // No completion inside comments or numbers.
  int ti = token_index_at(analysis, offset);
  if (ti >= 0) {
    const compiler::Token& t = analysis.tokens[static_cast<size_t>(ti)];
    bool inside = t.span.begin < offset && offset < t.span.end;
    bool at_end = offset == t.span.end && t.span.begin < offset;
    if (t.kind == compiler::TokenKind::BlockComment && inside) return result;
    if (t.kind == compiler::TokenKind::LineComment && (inside || at_end)) return result;
    if ((t.kind == compiler::TokenKind::IntLiteral || t.kind == compiler::TokenKind::FloatLiteral) &&
        (inside || at_end))
      return result;
  }

  uint32_t before = word.begin;
  while (before > 0 && is_space(text[before - 1])) --before;
  if (before > 0 && text[before - 1] == '.') {
    uint32_t end = before - 1;
    while (end > 0 && is_space(text[end - 1])) --end;
    // `1.` is a number being typed, not a member access.
    if (end > 0 && text[end - 1] >= '0' && text[end - 1] <= '9' && word_at(file, id, end).begin < end &&
        text[word_at(file, id, end).begin] >= '0' && text[word_at(file, id, end).begin] <= '9')
      return result;
    member_items(type_ending_at(analysis, end), result.items);
    return result;
  }

  // Inside a uniform's design metadata `[[ ... ]]`: the metadata names (after a type, those of
  // that type), or the widgets after `widget =`.
  if (std::optional<std::vector<CompletionItem>> items = metadata_items(analysis, word.begin)) {
    result.items = std::move(*items);
    return result;
  }

  // Right after a type the user is naming something new: nothing to complete. After `uniform`
  // or `const` only a type can follow.
  bool types_only = false;
  {
    int p = token_index_at(analysis, word.begin);
    while (p >= 0 && analysis.tokens[static_cast<size_t>(p)].span.end > word.begin) --p;
    while (p >= 0 && (analysis.tokens[static_cast<size_t>(p)].kind == compiler::TokenKind::LineComment ||
                      analysis.tokens[static_cast<size_t>(p)].kind == compiler::TokenKind::BlockComment))
      --p;
    if (p >= 0) {
      const compiler::Token& prev = analysis.tokens[static_cast<size_t>(p)];
      if (prev.kind == compiler::TokenKind::TypeName) return result;
      if (prev.kind == compiler::TokenKind::Keyword && (prev.text == "uniform" || prev.text == "const"))
        types_only = true;
    }
  }
  if (types_only) {
    for (const std::string& t : compiler::type_names())
      result.items.push_back({t, CompletionKind::Type, "", "", (t.rfind("Lt", 0) == 0 ? "4" : "5") + t});
    return result;
  }

  std::set<std::string> seen;
  std::vector<int> visible = analysis.visible_at(offset);
  // Innermost first, so that a local shadows a global of the same name.
  auto scope_size = [&](int index) {
    if (index < 0 || index >= static_cast<int>(analysis.symbols.size())) return UINT32_MAX;
    const Span& s = analysis.symbols[static_cast<size_t>(index)].scope;
    return s.end > s.begin ? s.end - s.begin : UINT32_MAX;
  };
  std::stable_sort(visible.begin(), visible.end(),
                   [&](int a, int b) { return scope_size(a) < scope_size(b); });
  for (int index : visible) {
    if (index < 0 || index >= static_cast<int>(analysis.symbols.size())) continue;
    const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(index)];
    // The innermost declaration of a name shadows the others.
    if (!seen.insert(s.name).second) continue;
    CompletionItem item{s.name, kind_of(s.kind), s.type, s.detail,
                        std::string(1, rank_of(s.kind, s.parent)) + s.name};
    if (s.kind == SymbolKind::BuiltinFunction) {
      for (const compiler::BuiltinInfo& b : compiler::builtin_info())
        if (b.name == s.name) {
          item.detail = library_detail(b);
          if (item.documentation.empty()) item.documentation = b.doc;
        }
    }
    if ((s.kind == SymbolKind::SceneCamera || s.kind == SymbolKind::SceneLightField)) {
      item.detail = s.kind == SymbolKind::SceneCamera ? "scene camera" : "scene light field";
      if (scene)
        if (const compiler::SceneObject* o = scene->find(s.name)) item.detail += " " + std::to_string(o->id);
    }
    result.items.push_back(std::move(item));
  }
  if (scene) {
    for (const compiler::SceneObject& o : scene->objects) {
      if (o.name.empty() || !seen.insert(o.name).second) continue;
      bool camera = o.kind == compiler::SceneObjectKind::Camera;
      result.items.push_back(
          {o.name, CompletionKind::Scene,
           std::string(camera ? "scene camera " : "scene light field ") + std::to_string(o.id), "",
           "2" + o.name});
    }
  }
  for (const compiler::BuiltinInfo& b : compiler::builtin_info()) {
    if (!seen.insert(b.name).second) continue;
    result.items.push_back({b.name, b.is_constant ? CompletionKind::Constant : CompletionKind::Function,
                            library_detail(b), b.doc, "3" + b.name});
  }
  for (const std::string& t : compiler::type_names()) {
    if (!seen.insert(t).second) continue;
    // The LightShop spellings first; the GLSL ones are accepted too.
    result.items.push_back({t, CompletionKind::Type, "", "", (t.rfind("Lt", 0) == 0 ? "4" : "5") + t});
  }
  for (const std::string& k : compiler::keywords()) {
    if (!seen.insert(k).second) continue;
    result.items.push_back({k, CompletionKind::Keyword, "", "", "6" + k});
  }
  return result;
}

}  // namespace lightshop::ide
