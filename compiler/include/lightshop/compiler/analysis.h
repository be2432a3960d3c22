#pragma once
// Semantic facts about one file, as plain data, for tools (the language server's `ide` layer):
// every declared symbol, every reference to one, the type of every expression, and the scopes.
// The compiler fills this from the same checker that `compile()` uses: no second front end.
#include <optional>
#include <string>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/tokens.h"
#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {

enum class SymbolKind {
  Variable,
  Constant,
  Parameter,
  Uniform,
  Function,
  BuiltinFunction,
  BuiltinConstant,
  SceneCamera,
  SceneLightField
};

struct Symbol {
  std::string name;
  SymbolKind kind = SymbolKind::Variable;
  std::string type;       // "LtVec3"; for functions the full signature "LtColor f(LtRay r)"
  std::string detail;     // documentation (library functions) or empty
  std::optional<Span> declared_at;  // absent for built-ins
  Span name_span;         // the identifier in the declaration (== declared_at when present)
  Span scope;             // the region of text where the name is visible
  int parent = -1;        // for locals and parameters: the index of their function
};

struct Reference {
  Span span;   // the identifier token
  int symbol;  // index into Analysis::symbols
  bool is_declaration = false;
};

struct ExpressionType {
  Span span;
  std::string type;  // LightShop type name
};

struct Analysis {
  std::vector<Token> tokens;  // including comments
  std::vector<Symbol> symbols;
  std::vector<Reference> references;          // sorted by span.begin
  std::vector<ExpressionType> expression_types;  // innermost-last for equal begins
  DiagnosticList diagnostics;

  // Symbols visible at `offset` (locals in scope, globals, built-ins, scene names).
  std::vector<int> visible_at(uint32_t offset) const;
  // The reference whose span contains `offset`, if any.
  const Reference* reference_at(uint32_t offset) const;
};

Analysis analyze(const SourceManager& sources, FileId file, const CompileOptions& options);

// Built-in functions and constants of the standard library (the same table the checker uses).
struct BuiltinInfo {
  std::string name;
  std::vector<std::string> signatures;  // "LtRay LiGetRay(LtInt camera, LtVec2 pixel, LtVec2 lensSample)"
  std::string doc;
  bool is_constant = false;
  double value = 0;  // a constant's value (`LI_KEY_A`: 65)
};
const std::vector<BuiltinInfo>& builtin_info();

}  // namespace lightshop::compiler
