#pragma once
// The checker: names, types, overloads, constants, control flow, scene ids. Its output is the
// symbol table and what the GLSL writer needs to know of the program as a whole.
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ast.h"
#include "builtins.h"
#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {

struct SymbolInfo {
  std::string name;
  SymbolKind kind = SymbolKind::Variable;
  const Type* type = nullptr;  // functions: the result type
  Span declared_at;
  Span scope;
  bool read_only = false;
  bool has_value = false;  // a constant scalar with a known value
  // A `const` whose initialiser is a constant expression (a local `const` may have another one:
  // it is read-only, but naming it is not a constant expression).
  bool constant_expression = false;
  double value = 0;
  bool used = false;
  bool named = false;  // some expression names it (for a uniform, read-only: the program reads it)
  int function = -1;   // the function a local belongs to (symbol index), -1 for globals
  // Functions
  FunctionDecl* decl = nullptr;  // the definition (or the prototype when there is none)
  std::vector<const Type*> param_types;
  std::vector<ParamQualifier> param_qualifiers;
  std::vector<std::string> param_names;
  // Type names as the program spells them (`LtColor` where it says so; the interned type is
  // LtVec4 either way), for tools. `type_spelling` is the variable's or the result's.
  std::string type_spelling;
  std::vector<std::string> param_spellings;
  // Uniforms
  std::vector<double> default_value;
  UniformMetadata metadata;  // `[[ ... ]]` (check/metadata.cpp)
  bool is_color = false;
  // Scene objects
  int scene_id = -1;
};

struct CheckedProgram {
  TypeTable types;
  const Library& library = standard_library();
  std::deque<SymbolInfo> symbols;  // a deque: references stay valid while symbols are added
  FunctionDecl* main = nullptr;
  std::vector<int> function_order;  // user function symbols, callees before callers
  std::vector<int> global_order;    // global variable/const/uniform symbols in source order
  std::set<std::string> snippets;   // library snippets the program needs
  std::set<int> used_builtins;      // indices into library.overloads of the overloads called
  // An integer `/`, `%`, `/=` or `%=` that is not folded: the writer emits kIntegerDivisionGlsl.
  bool divides_integers = false;
  std::set<int> sample_lf_ids;  // constant ids given to LiSampleLF
  std::set<int> warp_lf_ids;    // constant ids given to LiWarpRayLookup
  // Constant ids given to LiSampleDepth: also in sample_lf_ids, since its snippet reads the light
  // field's uniforms as LiSampleLF's does (docs/glsl-interface.md, "Depth").
  std::set<int> depth_lf_ids;
  bool dynamic_sample_lf = false;
  bool dynamic_warp_lf = false;
  bool dynamic_depth_lf = false;
  std::set<int> camera_ids;
  bool dynamic_camera = false;
  int num_cameras = 1;
  int num_lightfields = 1;
  // Every loop statement's iterations per pass (loop_shape.h), decided with the complexity
  // estimate, which weighs its body (estimate_complexity).
  std::unordered_map<const Stmt*, int> iterations_per_pass;
  // For tools.
  std::vector<Reference> references;
  std::vector<ExpressionType> expression_types;
};

// "LtColor f(out LtFloat x, LtColor c)", as hover and the checker's notes show it.
std::string function_signature(const SymbolInfo& function);

// What the evaluation-order check (check/evaluation_order.cpp) keeps of one body, so that it can
// be decided once the whole program's calls are known, also for bodies analyze_edit does not
// check again. A conflict is a pair of accesses, in operands whose order the language does not
// fix, that touch one variable with at least one write; an access that is a call of a user
// function stands for every global the call reads or writes, which only the call graph says.
struct OrderAccess {
  std::string variable;  // empty for a call
  int global = -1;       // the global variable's symbol, -1 for a local or a call
  int call = -1;         // the user function called, -1 for a variable
  bool write = false;
  Span span;
};
struct OrderConflict {
  OrderAccess first, second;
  uint32_t expression = 0;  // which full expression of the body: one error per variable in each
  bool too_large = false;   // the expression was past the limit of comparisons (first: its span)
};
struct GlobalAccess {
  int global = -1;
  bool write = false;
  Span span;  // its first such access in the body
};
struct OrderFacts {
  std::vector<OrderConflict> conflicts;
  std::vector<GlobalAccess> globals;
};

// What checking one function body added to the program, kept so that after an edit inside that
// body alone only it is checked again (analyze_edit): one entry per function item (prototypes
// included, with `checked` false), in source order. Everything whole-program is recomputed from
// these: the call graph (recursion), `main`'s checks, the evaluation-order errors, and the
// unused-variable warnings, which a full check shows only while no error precedes them.
struct FunctionFacts {
  bool checked = false;                       // the item is a definition whose body was checked
  Span body;                                  // `{` to `}`
  int symbol = -1;                            // the function's symbol
  uint32_t first_local = 0, local_count = 0;  // its parameters and locals among the symbols
  std::vector<Diagnostic> diagnostics;        // what the body check reported, in order
  std::vector<Diagnostic> unused;             // its W0001 warnings, shown when no error precedes
  std::vector<std::pair<int, Span>> calls;    // the user functions it calls, in source order
  OrderFacts order;                           // what the evaluation-order check needs of it
};

// Checking one body for real and replaying the facts of all the others: `facts` are in the
// previous text's offsets; positions of `file` at or after `edit_end` move by `delta`.
struct BodyReplay {
  const std::vector<FunctionFacts>* facts = nullptr;
  size_t checked_item = 0;  // index among the function items of the one checked
  FileId file;
  uint32_t edit_end = 0;
  int64_t delta = 0;
  Span shift(Span s) const;
  Diagnostic shift(Diagnostic d) const;
};

// For a program of several files: each file's id with the files whose names it sees (its own and
// those it imports, directly or not).
using FileVisibility = std::vector<std::pair<FileId, std::set<FileId>>>;

// `facts`, when given, receives one FunctionFacts per function item.
std::unique_ptr<CheckedProgram> check(Module& module, const SourceFile& file, FileId id,
                                      const CompileOptions& options, DiagnosticList& diagnostics,
                                      std::vector<FunctionFacts>* facts = nullptr,
                                      const BodyReplay* replay = nullptr,
                                      const FileVisibility* visibility = nullptr);

}  // namespace lightshop::compiler
