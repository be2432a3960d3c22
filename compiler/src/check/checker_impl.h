#pragma once
// The checker's state, shared by the files that check one concern each (Carbon's check/, Tint's
// resolver): declarations.cpp, statements.cpp, expressions.cpp, overloads.cpp, constants.cpp,
// scene_arguments.cpp, call_graph.cpp, main_function.cpp and evaluation_order.cpp. One pass over
// the tree after the functions and globals have been collected (so functions may be used before
// their definition). Only checker.cpp's check() constructs it.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../checker.h"
#include "../diagnostic_codes.h"
#include "../front_end_limits.h"
#include "../integer_division.h"

namespace lightshop::compiler {

// Constant evaluation of scalar operators (constants.cpp). `ints`: both operands are `LtInt`.
double fold_unary(Op op, double v);
std::optional<double> fold_binary(Op op, double x, double y, bool ints);

class Checker {
 public:
  Checker(Module& module, const SourceFile& file, FileId id, const CompileOptions& options,
          DiagnosticList& diagnostics)
      : module_(module),
        file_(file),
        id_(id),
        options_(options),
        diagnostics_(diagnostics),
        program_(std::make_unique<CheckedProgram>()) {
    parse_errors_ = diagnostics.has_errors();
  }

  std::unique_ptr<CheckedProgram> run();
  void record_facts(std::vector<FunctionFacts>* facts, const BodyReplay* replay) {
    facts_ = facts;
    replay_ = replay;
  }
  void set_visibility(const FileVisibility* visibility) { visibility_ = visibility; }

 private:
  using Scope = std::map<std::string, int, std::less<>>;

  // Diagnostics. Past the stored-error limit `error` returns nullptr, which note and help accept.
  Diagnostic* error(std::string_view code, Span span, std::string message) {
    if (diagnostics_.error_count() >= limits::kMaxStoredErrors) return nullptr;
    return &diagnostics_.error(code, span, std::move(message));
  }
  void note(Diagnostic* d, Span span, std::string message) {
    if (d) d->notes.push_back(DiagnosticNote{span, true, std::move(message)});
  }
  void help(Diagnostic* d, std::string message) {
    if (d) d->notes.push_back(DiagnosticNote{Span{}, false, std::move(message)});
  }
  // "did you mean `X`?": the note, and the fix that puts X in place of the name at `name`.
  void suggest(Diagnostic* d, Span name, const std::string& replacement) {
    help(d, "did you mean " + q(replacement) + "?");
    if (d) d->fixes.push_back(DiagnosticFix{name, replacement});
  }
  static std::string q(std::string_view s) { return "`" + std::string(s) + "`"; }
  static bool has_non_ascii(std::string_view s) {
    for (char c : s)
      if (static_cast<unsigned char>(c) >= 0x80) return true;
    return false;
  }
  // "1 argument", "2 arguments".
  static std::string count_of(size_t n, std::string_view noun) {
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
  }

  // Symbols and the references tools navigate by.
  int add_symbol(SymbolInfo s) {
    program_->symbols.push_back(std::move(s));
    return int(program_->symbols.size() - 1);
  }
  SymbolInfo& sym(int i) { return program_->symbols[size_t(i)]; }
  void reference(Span span, int symbol, bool is_declaration = false) {
    if (symbol >= 0) program_->references.push_back(Reference{span, symbol, is_declaration});
  }
  uint32_t scope_end() const {
    return block_end_.empty() ? uint32_t(file_.text().size()) : block_end_.back();
  }

  // An expression's checked type and constness.
  const Type* set(Expr* e, const Type* t) {
    e->checked.type = t;
    return t;
  }
  void mark_constant(Expr* e, bool is_constant) { e->checked.is_constant = is_constant; }
  void set_value(Expr* e, double v) {
    e->checked.is_constant = true;
    e->checked.has_value = true;
    e->checked.constant_value = v;
  }

  // Overload resolution (overloads.cpp): GLSL 4.x resolution: the viable candidate needing the
  // fewest implicit conversions wins; `ties` counts the candidates at that cost (more than one
  // with conversions is ambiguous).
  struct Candidate {
    int cost = 0;
    bool viable = false;
  };
  struct Selection {
    int best = -1;
    int cost = 0;
    int ties = 0;
  };
  // One overload a call may mean: a user function symbol or a library overload index.
  struct Overload {
    int id = -1;
    std::vector<const Type*> params;
    std::string signature;
    Span declared_at;  // empty for library overloads
  };

  // declarations.cpp
  int lookup(std::string_view name) const;
  bool declare(std::string_view name, int symbol, Span at);
  std::vector<std::string> visible_names() const;
  static std::string spelling(const Type* t, std::string_view written);
  const Type* unsupported_type(std::string_view n) const;
  const Type* resolve_type(const TypeSyntax& syntax, bool declarator_array = false,
                           Expr* declarator_size = nullptr, bool allow_void = false);
  const Type* array_of(const Type* element, Expr* size, Span at);
  void collect_function(FunctionDecl& f);
  void check_function(FunctionDecl& f);
  void replay_function(const FunctionFacts& previous);  // checker.cpp
  void warn_unused_locals(int function);
  void check_name_allowed(std::string_view name, Span at);
  void check_global(GlobalDecl& g);
  void check_struct(StructDecl& s);
  void check_declaration(Stmt* decl, SymbolKind kind, bool global);

  // statements.cpp
  static bool always_returns(const Stmt* s);
  void check_stmt(Stmt* s);
  void check_branch(Stmt* s);
  void check_condition(Expr* e, std::string_view what);

  // expressions.cpp
  std::string describe_value(Expr* e);
  bool convertible(const Type* from, const Type* to) const;
  bool coerce(Expr* e, const Type* to, std::string_view context);
  const Type* check_expr(Expr* e);
  const Type* check_expr_inner(Expr* e);
  const Type* check_name(Expr* e);
  bool require_lvalue(Expr* e, const std::string& action);
  const Type* check_unary(Expr* e);
  const Type* binary_result(Op op, Expr* a, Expr* b, bool for_compound = false);
  const Type* check_binary(Expr* e);
  const Type* check_assign(Expr* e);
  std::string describe_target(Expr* lhs);
  const Type* check_ternary(Expr* e);
  const Type* check_construct(Expr* e);
  const Type* check_member(Expr* e);
  const Type* check_index(Expr* e);

  // overloads.cpp
  Candidate match(const std::vector<const Type*>& params, const ExprList& args);
  Selection select_overload(const std::vector<Overload>& overloads, const ExprList& args);
  std::string arg_list(const ExprList& args);
  void list_candidates(Diagnostic* d, const std::vector<Overload>& overloads, const ExprList* viable_for);
  void report_no_matching_overload(Expr* call, const std::vector<Overload>& overloads);
  void report_ambiguous_call(Expr* call, const std::vector<Overload>& overloads);
  const Type* check_call(Expr* e);

  // constants.cpp
  static double convert_value(double v, const Type* t);
  std::vector<double> constant_components(Expr* e, const Type* t);

  // scene_arguments.cpp
  void declare_scene_and_library();
  void finish_scene_counts();
  void check_scene_argument(Expr* call, const BuiltinOverload& o, size_t i);

  // call_graph.cpp
  void check_recursion_and_order();

  // main_function.cpp
  void check_main();

  // imports.cpp: a name of another file used where that file is not imported (E0706), and the
  // code of a name declared twice: E0702 when the two declarations are in two files.
  void check_imported_names();
  std::string_view redeclared_code(Span previous, Span at) const {
    return previous.file != at.file && visibility_ ? codes::kDefinedInTwoFiles : codes::kRedeclared;
  }

  // evaluation_order.cpp
  void collect_evaluation_order(FunctionDecl& f);
  void replay_evaluation_order(int function, const OrderFacts& previous);
  void check_evaluation_order();

  Module& module_;
  const SourceFile& file_;
  FileId id_;
  const CompileOptions& options_;
  DiagnosticList& diagnostics_;
  std::unique_ptr<CheckedProgram> program_;
  std::vector<Scope> scopes_;
  std::vector<uint32_t> block_end_;
  std::multimap<std::string, int> functions_;
  std::map<int, std::vector<std::pair<int, Span>>> calls_;
  std::set<int> reported_recursion_;
  std::set<std::string, std::less<>> refused_structs_;    // declared, but refused (E0321 or a field's error)
  std::vector<std::pair<int, OrderFacts>> order_bodies_;  // each checked body's, in source order
  int current_function_ = -1;
  // "Did you mean" suggestions for unknown names and functions still to make in this check: each
  // compares the name with every name in scope, so a program of thousands of unknown names gets
  // suggestions for its first ones only (its errors are still reported).
  int suggestions_left_ = 256;
  const Type* current_return_ = nullptr;
  int loop_depth_ = 0;
  bool parse_errors_ = false;                    // lexing or parsing already failed
  std::vector<int> locals_;                      // the current function's local variables
  std::vector<FunctionFacts>* facts_ = nullptr;  // receives each body's facts (analyze_edit)
  const BodyReplay* replay_ = nullptr;           // the bodies not checked again
  const FileVisibility* visibility_ = nullptr;   // a program of several files (imports)
};

}  // namespace lightshop::compiler
