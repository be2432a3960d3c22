#pragma once
// The `ide` layer: what an editor asks of a LightShop file, as plain functions over the compiler's
// `Analysis`. Byte offsets in and out; no JSON, no UTF-16, no protocol.
// Architecture invariant: nothing here includes a JSON or LSP header; the server (lsp/server)
// is the only code that knows the protocol, and it calls only these functions for semantics.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/scene_symbols.h"
#include "lightshop/diagnostics/source.h"

namespace lightshop::ide {

using compiler::Analysis;

// ---- hover.cpp
struct Hover {
  Span range;
  std::string markdown;
};
// `scene` (may be null) adds what the scene says of a scene name (its kind and id).
std::optional<Hover> hover(const Analysis& analysis, const SourceFile& file, uint32_t offset,
                           const compiler::SceneSymbols* scene = nullptr);

// ---- completion.cpp
enum class CompletionKind { Keyword, Type, Function, Variable, Constant, Parameter, Field, Scene };
struct CompletionItem {
  std::string label;
  CompletionKind kind = CompletionKind::Variable;
  std::string detail;         // a type or a signature
  std::string documentation;  // markdown, may be empty
  std::string sort_text;      // what the list is ordered by: locals before globals before library
};
struct Completion {
  Span replace;  // the partial word the items replace (empty at the cursor when none)
  std::vector<CompletionItem> items;
};
Completion complete(const Analysis& analysis, const SourceFile& file, uint32_t offset,
                    const compiler::SceneSymbols* scene = nullptr);

// ---- signature_help.cpp
struct SignatureParameter {
  uint32_t label_begin = 0;  // byte range of the parameter within the signature's label
  uint32_t label_end = 0;
};
struct Signature {
  std::string label;  // "LtRay LiGetRay(LtInt camera, LtVec2 pixel, LtVec2 lensSample)"
  std::string documentation;
  std::vector<SignatureParameter> parameters;
};
struct SignatureHelp {
  std::vector<Signature> signatures;
  uint32_t active_signature = 0;
  uint32_t active_parameter = 0;
};
std::optional<SignatureHelp> signature_help(const Analysis& analysis, const SourceFile& file,
                                            uint32_t offset);
// The parameter ranges of a signature label (exposed for tests and hover).
std::vector<SignatureParameter> signature_parameters(const std::string& label);

// ---- navigation.cpp (definition, references)
// The symbol named at `offset`: by the reference there, or the identifier just before it.
std::optional<int> symbol_at(const Analysis& analysis, uint32_t offset);
// The declaration of the symbol at `offset` (none for built-ins; scene names are declared in
// the scene file, whose spans carry its FileId).
std::optional<Span> definition(const Analysis& analysis, uint32_t offset);
std::vector<Span> references(const Analysis& analysis, uint32_t offset, bool include_declaration);
// Occurrences to highlight: the same as references, in this file.
std::vector<Span> highlights(const Analysis& analysis, uint32_t offset);

// ---- rename.cpp
struct RenameTarget {
  Span range;        // the identifier under the cursor
  std::string name;  // its current spelling
};
struct RenameResult {
  std::vector<Span> edits;  // every occurrence, each replaced by the new name
  std::string error;        // set when the rename is refused
};
// Refused (nullopt, with `why`) for built-ins, scene names, keywords and places with no symbol.
std::optional<RenameTarget> prepare_rename(const Analysis& analysis, uint32_t offset,
                                           std::string* why = nullptr);
RenameResult rename(const Analysis& analysis, uint32_t offset, const std::string& new_name);

// ---- document_symbols.cpp
enum class OutlineKind { Function, Variable, Constant, Uniform, Parameter, Struct, Field };
struct OutlineSymbol {
  std::string name;
  std::string detail;  // the type or the signature
  OutlineKind kind = OutlineKind::Variable;
  Span range;                           // the whole declaration
  Span selection;                       // the name
  std::vector<OutlineSymbol> children;  // a struct's fields
};
std::vector<OutlineSymbol> document_symbols(const Analysis& analysis, FileId file);

// ---- semantic_tokens.cpp
// The order is the server's legend: keep the two in step (the server derives it from these).
enum class TokenType {
  Keyword,
  Type,
  Function,
  Variable,
  Parameter,
  Property,
  Number,
  Comment,
  Operator,
  EnumMember,
  Struct,
  String
};
inline constexpr const char* kTokenTypeNames[] = {"keyword",   "type",       "function", "variable",
                                                  "parameter", "property",   "number",   "comment",
                                                  "operator",  "enumMember", "struct",   "string"};
enum TokenModifier : uint32_t {
  kDeclaration = 1u << 0,
  kReadonly = 1u << 1,
  kDefaultLibrary = 1u << 2,
};
inline constexpr const char* kTokenModifierNames[] = {"declaration", "readonly", "defaultLibrary"};
struct SemanticToken {
  Span span;  // may cover several lines (block comments): the server splits it
  TokenType type = TokenType::Variable;
  uint32_t modifiers = 0;
};
// In text order, not overlapping.
std::vector<SemanticToken> semantic_tokens(const Analysis& analysis);

// ---- folding.cpp
struct FoldingRange {
  uint32_t begin = 0;  // byte offsets of the first and last folded text
  uint32_t end = 0;
  bool is_comment = false;
};
std::vector<FoldingRange> folding_ranges(const Analysis& analysis, const SourceFile& file);

// ---- formatting.cpp
struct TextEdit {
  Span range;
  std::string text;
};
// Edits that turn the file into its formatted form (none when it already is, or cannot be:
// files with lexical errors are left alone).
std::vector<TextEdit> format(const SourceFile& file, FileId id);

// ---- quick_fix.cpp
// The fixes the compiler attaches to its diagnostics (a misspelt name replaced by the one meant),
// as edits.
struct QuickFix {
  std::string title;
  std::vector<TextEdit> edits;
  std::string diagnostic_code;  // the diagnostic it fixes
  Span diagnostic_span;
};
// The fixes for diagnostics that overlap [begin, end].
std::vector<QuickFix> quick_fixes(const Analysis& analysis, const SourceFile& file, FileId id, uint32_t begin,
                                  uint32_t end);

// ---- shared helpers (ide.cpp)
// The comment written just above a declaration (consecutive `//` lines or one `/* */` block,
// markers stripped), as its documentation; empty when there is none.
std::string doc_comment(const Analysis& analysis, const Span& declaration_name);
// The library entry named `name` (functions and constants), or null.
const compiler::BuiltinInfo* find_builtin(std::string_view name);
// The identifier-like word around `offset` (may be empty, at `offset`).
Span word_at(const SourceFile& file, FileId id, uint32_t offset);
// Index of the token containing `offset`, or the one just before it; -1 when none.
int token_index_at(const Analysis& analysis, uint32_t offset);

}  // namespace lightshop::ide
