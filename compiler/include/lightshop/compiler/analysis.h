#pragma once
// Semantic facts about one file, as plain data, for tools (the language server's `ide` layer):
// every declared symbol, every reference to one, the type of every expression, and the scopes.
// The compiler fills this from the same checker that `compile()` uses: no second front end.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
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
  std::string type;                 // "LtVec3"; for functions the full signature "LtColor f(LtRay r)"
  std::string detail;               // documentation (library functions) or empty
  std::optional<Span> declared_at;  // absent for built-ins
  Span name_span;                   // the identifier in the declaration (== declared_at when present)
  Span scope;                       // the region of text where the name is visible
  int parent = -1;                  // for locals and parameters: the index of their function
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

// What the checker kept of each function body, so that the next analysis after an edit inside
// one body checks that body alone (analyze_edit). Opaque; shared by copies.
struct AnalysisFacts;

struct Analysis {
  std::vector<Token> tokens;  // including comments
  std::vector<Symbol> symbols;
  std::vector<Reference> references;             // sorted by span.begin
  std::vector<ExpressionType> expression_types;  // innermost-last for equal begins
  DiagnosticList diagnostics;
  std::shared_ptr<const AnalysisFacts> facts;
  // A program of several files (imports): every file it reads, this one first. Its references
  // and types are this file's; a diagnostic of an imported file is shown at the import it comes
  // through (its own place a note); analyze_edit does not apply (analyze the whole program).
  std::vector<FileId> files;

  // Symbols visible at `offset` (locals in scope, globals, built-ins, scene names).
  std::vector<int> visible_at(uint32_t offset) const;
  // The reference whose span contains `offset`, if any.
  const Reference* reference_at(uint32_t offset) const;
};

// One file: imports are read past, and the names they would bring are unknown.
Analysis analyze(const SourceManager& sources, FileId file, const CompileOptions& options);
// With options.imports, a file that imports others is analysed with them (they are added to
// `sources`); otherwise as above.
Analysis analyze(SourceManager& sources, FileId file, const CompileOptions& options);

// One change from the previous text to the current one: the bytes [begin, end) of the previous
// text were replaced by `inserted` bytes.
struct TextEdit {
  uint32_t begin = 0, end = 0;
  uint32_t inserted = 0;
};
// The smallest such edit (common prefix and suffix): several changes at once become one.
TextEdit text_edit_between(std::string_view before, std::string_view after);

// The analysis of the file after `edit`, equal to analyze() of it field by field. When the edit
// lies inside one function body and the text around it lexes and parses as before, only that
// body is lexed, parsed and checked again, against the unchanged declarations; its tokens,
// symbols, references, types and diagnostics are spliced into `previous` with the later offsets
// moved, and what is whole-program (recursion, `main`, unused-variable warnings) is recomputed
// from every body's facts; an empty edit (changes that undid each other) gives `previous` again.
// Anything else is analyze(). `previous` must be this file's analysis
// with the same options; `full_because`, when given, receives why the whole file was analysed
// (empty when one body was).
Analysis analyze_edit(const SourceManager& sources, FileId file, const CompileOptions& options,
                      const Analysis& previous, const TextEdit& edit, std::string* full_because = nullptr);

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
