// The checker. One pass over the tree after the functions and globals have been collected (so
// functions may be used before their definition). Every expression gets a type; the error type
// is accepted silently everywhere, so one mistake produces one message.
#include "checker.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "diagnostic_codes.h"
#include "front_end_limits.h"

namespace lightshop::compiler {

std::string closest_match(std::string_view name, const std::vector<std::string>& candidates) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
  auto distance = [&](std::string_view a, std::string_view b) {
    // Damerau–Levenshtein (optimal string alignment), case differences cost half.
    std::vector<std::vector<double>> d(a.size() + 1, std::vector<double>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = double(i);
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = double(j);
    for (size_t i = 1; i <= a.size(); ++i)
      for (size_t j = 1; j <= b.size(); ++j) {
        double cost = a[i - 1] == b[j - 1] ? 0 : lower(a[i - 1]) == lower(b[j - 1]) ? 0.5 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    return d[a.size()][b.size()];
  };
  if (name.size() > 64) return {};
  std::string best;
  double best_distance = 1e9;
  double limit = std::max(1.0, std::floor(double(name.size()) / 3.0));
  for (const std::string& c : candidates) {
    if (c == name || c.size() > 64) continue;
    double dist = distance(name, c);
    // A missing library prefix (`SampleLF` for `LiSampleLF`) is a common slip: allow it.
    if ((c == "Li" + std::string(name)) || (c == "Lt" + std::string(name))) dist = std::min(dist, 1.0);
    if (dist <= limit && dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

namespace {

bool is_reserved_library_name(std::string_view n) {
  auto prefixed = [&](std::string_view p) { return n.size() > p.size() && n.rfind(p, 0) == 0 && n[p.size()] >= 'A' && n[p.size()] <= 'Z'; };
  return prefixed("Li") || prefixed("Lt") || n.rfind("LI_", 0) == 0 || n.rfind("gl_", 0) == 0;
}

class Checker {
 public:
  Checker(Module& module, const SourceFile& file, FileId id, const CompileOptions& options, DiagnosticList& diagnostics)
      : module_(module), file_(file), id_(id), options_(options), diagnostics_(diagnostics),
        program_(std::make_unique<CheckedProgram>()) {
    program_->library = load_library(program_->types);
    parse_errors_ = diagnostics.has_errors();
  }

  std::unique_ptr<CheckedProgram> run() {
    TypeTable& T = program_->types;
    (void)T;
    scopes_.emplace_back();  // global scope
    declare_scene_and_library();
    // Signatures and globals in source order (a parameter's array size may name a constant
    // declared above it), then every body, so functions may be called before their definition.
    for (TopLevel& item : module_.items) {
      if (item.kind == TopLevel::Global) check_global(*item.global);
      else if (item.kind == TopLevel::Function) collect_function(*item.function);
    }
    for (TopLevel& item : module_.items)
      if (item.kind == TopLevel::Function) check_function(*item.function);
    check_main();
    check_recursion_and_order();
    finish_scene_counts();
    return std::move(program_);
  }

 private:
  using Scope = std::map<std::string, int, std::less<>>;

  // ---------------------------------------------------------------- diagnostics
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
  static std::string q(std::string_view s) { return "`" + std::string(s) + "`"; }

  // ---------------------------------------------------------------- symbols
  int add_symbol(SymbolInfo s) {
    program_->symbols.push_back(std::move(s));
    return int(program_->symbols.size() - 1);
  }
  SymbolInfo& sym(int i) { return program_->symbols[size_t(i)]; }

  void reference(Span span, int symbol, bool is_declaration = false) {
    if (symbol >= 0) program_->references.push_back(Reference{span, symbol, is_declaration});
  }

  int lookup(std::string_view name) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      auto found = it->find(name);
      if (found != it->end()) return found->second;
    }
    return -1;
  }

  // Declares in the innermost scope; reports a redeclaration in the same scope.
  bool declare(std::string_view name, int symbol, Span at) {
    Scope& scope = scopes_.back();
    auto found = scope.find(name);
    if (found != scope.end()) {
      const SymbolInfo& previous = sym(found->second);
      if (previous.kind == SymbolKind::SceneCamera || previous.kind == SymbolKind::SceneLightField ||
          previous.kind == SymbolKind::BuiltinConstant) {
        Diagnostic* d = error(codes::kRedeclared, at, q(name) + " is already the name of " +
                                                         (previous.kind == SymbolKind::BuiltinConstant ? std::string("a library constant")
                                                                                                       : std::string("an object in the scene")));
        if (previous.kind != SymbolKind::BuiltinConstant && options_.scene) {
          const SceneObject* o = options_.scene->find(std::string(name));
          if (o && o->declared_at) note(d, *o->declared_at, "the scene declares it here");
        }
      } else {
        Diagnostic* d = error(codes::kRedeclared, at, q(name) + " is already declared in this scope");
        note(d, previous.declared_at, "previous declaration here");
      }
      return false;
    }
    scope.emplace(std::string(name), symbol);
    return true;
  }

  std::vector<std::string> visible_names() const {
    std::vector<std::string> names;
    for (const Scope& s : scopes_)
      for (const auto& [n, i] : s)
        if (program_->symbols[size_t(i)].kind != SymbolKind::Function) names.push_back(n);
    return names;
  }

  void declare_scene_and_library() {
    // Library constants and scene objects live in the outermost scope.
    for (const BuiltinConstant& c : program_->library.constants) {
      SymbolInfo s;
      s.name = c.name;
      s.kind = SymbolKind::BuiltinConstant;
      s.type = c.type;
      s.read_only = true;
      s.has_value = true;
      s.value = c.value;
      s.glsl_name = c.name;
      scopes_.front().emplace(c.name, add_symbol(s));
    }
    if (options_.scene) {
      for (const SceneObject& o : options_.scene->objects) {
        if (scopes_.front().count(o.name)) continue;
        SymbolInfo s;
        s.name = o.name;
        s.kind = o.kind == SceneObjectKind::Camera ? SymbolKind::SceneCamera : SymbolKind::SceneLightField;
        s.type = program_->types.integer();
        s.read_only = true;
        s.has_value = true;
        s.value = o.id;
        s.scene_id = o.id;
        if (o.declared_at) s.declared_at = *o.declared_at;
        scopes_.front().emplace(o.name, add_symbol(s));
      }
    }
  }

  // ---------------------------------------------------------------- types
  // `LtColor` where the program wrote it, the type's own name otherwise.
  static std::string spelling(const Type* t, std::string_view written) {
    if (!t) return "";
    if (written != "LtColor") return t->name;
    if (t->kind == TypeKind::Array) return "LtColor[" + std::to_string(t->size) + "]";
    return t->is_vector() && t->size == 4 && t->base() == TypeKind::Float ? "LtColor" : t->name;
  }

  const Type* unsupported_type(std::string_view n) const {
    static const char* names[] = {"uint", "double", "mat2", "sampler2D", "uvec2", "dvec2"};
    for (const char* u : names)
      if (n == u) return program_->types.error();
    return nullptr;
  }

  // Resolves a type; `declarator_array` adds an array dimension from the declarator.
  const Type* resolve_type(const TypeSyntax& syntax, bool declarator_array = false, Expr* declarator_size = nullptr,
                           bool allow_void = false) {
    TypeTable& T = program_->types;
    if (syntax.name.empty()) return T.error();
    const Type* t = T.by_name(syntax.name);
    if (!t) {
      if (unsupported_type(syntax.name)) {
        Diagnostic* d = error(codes::kUnknownType, syntax.span, "the GLSL type " + q(syntax.name) + " is not part of LightShop");
        help(d, "LightShop has LtBool, LtInt, LtFloat, LtVec2-4, LtIVec2-4, LtBVec2-4, LtMat3, LtMat4, LtColor and LtRay");
        return T.error();
      }
      std::vector<std::string> candidates = {"LtBool", "LtInt", "LtFloat", "LtVec2", "LtVec3", "LtVec4", "LtIVec2",
                                             "LtIVec3", "LtIVec4", "LtBVec2", "LtBVec3", "LtBVec4", "LtMat3",
                                             "LtMat4", "LtColor", "LtRay", "LtVoid"};
      Span s{id_, syntax.span.begin, syntax.span.begin + uint32_t(syntax.name.size())};
      Diagnostic* d = error(codes::kUnknownType, s, "unknown type " + q(syntax.name));
      std::string m = closest_match(syntax.name, candidates);
      if (!m.empty()) help(d, "did you mean " + q(m) + "?");
      return T.error();
    }
    if (t->kind == TypeKind::Void && !allow_void) {
      error(codes::kTypeMismatch, syntax.span, "a value cannot have type `LtVoid`");
      return T.error();
    }
    if (syntax.is_array) t = array_of(t, syntax.array_size, syntax.span);
    if (declarator_array) t = array_of(t, declarator_size, syntax.span);
    return t;
  }

  const Type* array_of(const Type* element, Expr* size, Span at) {
    TypeTable& T = program_->types;
    if (element->is_error()) return element;
    if (element->kind == TypeKind::Array) {
      error(codes::kUnsupported, at, "arrays of arrays are not supported");
      return T.error();
    }
    if (!size) {
      error(codes::kInvalidArraySize, at, "an array needs a size: write `[N]` with a constant N");
      return T.error();
    }
    const Type* st = check_expr(size);
    if (st->is_error()) return T.error();
    if (st != T.integer() || !size->checked.has_value) {
      error(codes::kInvalidArraySize, size->span, "an array size must be a constant `LtInt`, found " + describe_value(size));
      return T.error();
    }
    double n = size->checked.constant_value;
    if (n < 1 || n > double(limits::kMaxArraySize)) {
      error(codes::kInvalidArraySize, size->span,
            "array size " + std::to_string((long long)n) + " is outside 1.." + std::to_string(limits::kMaxArraySize));
      return T.error();
    }
    return T.array(element, int(n));
  }

  std::string describe_value(Expr* e) {
    if (!e->checked.type) return "a value";
    if (e->checked.is_constant) return "a constant " + q(e->checked.type->name);
    return "a value of type " + q(e->checked.type->name);
  }

  // Can a value of type `from` be used where `to` is expected (GLSL 4.x implicit conversions)?
  bool convertible(const Type* from, const Type* to) const {
    if (from == to) return true;
    if (from->is_error() || to->is_error()) return true;
    if (from->base() == TypeKind::Int && to->base() == TypeKind::Float &&
        ((from->is_scalar() && to->is_scalar()) || (from->is_vector() && to->is_vector() && from->size == to->size)))
      return true;
    return false;
  }

  // Converts `e` to `to` in place if allowed; otherwise reports a mismatch in `context`.
  bool coerce(Expr* e, const Type* to, std::string_view context) {
    const Type* from = e->checked.type;
    if (!from || from->is_error() || to->is_error()) return true;
    if (from == to) return true;
    if (convertible(from, to)) {
      e->checked.converted_to = to;
      return true;
    }
    if (from->kind == TypeKind::Void) {
      error(codes::kVoidValue, e->span, "this call returns no value (`LtVoid`)");
      return false;
    }
    error(codes::kTypeMismatch, e->span,
          std::string(context) + ": expected " + q(to->name) + ", found " + q(from->name));
    return false;
  }

  // ---------------------------------------------------------------- functions
  void collect_function(FunctionDecl& f) {
    {
      SymbolInfo s;
      s.name = std::string(f.name);
      s.kind = SymbolKind::Function;
      s.declared_at = f.name_span;
      s.decl = &f;
      s.type = resolve_type(f.return_type, false, nullptr, /*allow_void=*/true);
      s.type_spelling = spelling(s.type, f.return_type.name);
      for (Param& p : f.params) {
        const Type* pt = resolve_type(p.type, false, nullptr);
        s.param_types.push_back(pt);
        s.param_qualifiers.push_back(p.qualifier);
        s.param_names.push_back(std::string(p.name));
        s.param_spellings.push_back(spelling(pt, p.type.name));
      }
      if (is_reserved_library_name(f.name)) {
        error(codes::kReservedName, f.name_span,
              "names beginning with `Li`, `Lt`, `LI_` or `gl_` are reserved for the library; rename " + q(f.name));
      } else if (program_->library.has_function(f.name)) {
        Diagnostic* d = error(codes::kReservedName, f.name_span, q(f.name) + " is a library function and cannot be redefined");
        help(d, "choose another name for your function");
      }
      // A prototype followed by its definition is one function.
      int existing = -1;
      auto [lo, hi] = functions_.equal_range(std::string(f.name));
      for (auto it = lo; it != hi; ++it)
        if (sym(it->second).param_types == s.param_types) existing = it->second;
      if (existing >= 0) {
        SymbolInfo& prev = sym(existing);
        if (prev.decl->body && f.body) {
          Diagnostic* d = error(codes::kRedeclared, f.name_span, "function " + q(f.name) + " is already defined with these parameters");
          note(d, prev.declared_at, "previous definition here");
          f.symbol = -1;
          return;
        }
        if (prev.type != s.type && !prev.type->is_error() && !s.type->is_error()) {
          Diagnostic* d = error(codes::kRedeclared, f.name_span, "function " + q(f.name) + " was declared with another return type");
          note(d, prev.declared_at, "previous declaration here");
        }
        if (f.body) {
          prev.decl = &f;
          prev.declared_at = f.name_span;
        }
        f.symbol = existing;
        reference(f.name_span, existing, true);
        return;
      }
      int index = add_symbol(s);
      f.symbol = index;
      functions_.emplace(std::string(f.name), index);
      reference(f.name_span, index, true);
    }
  }

  void check_function(FunctionDecl& f) {
    if (f.symbol < 0) return;
    if (!f.body) return;
    SymbolInfo& fs = sym(f.symbol);
    if (fs.decl != &f) return;  // a prototype
    current_function_ = f.symbol;
    current_return_ = fs.type;
    scopes_.emplace_back();
    for (size_t i = 0; i < f.params.size(); ++i) {
      Param& p = f.params[i];
      if (p.name.empty()) continue;
      SymbolInfo s;
      s.name = std::string(p.name);
      s.kind = SymbolKind::Parameter;
      s.type = fs.param_types[i];
      s.type_spelling = i < fs.param_spellings.size() ? fs.param_spellings[i] : "";
      s.declared_at = p.name_span;
      s.scope = f.body->span;
      s.read_only = p.is_const;
      s.function = f.symbol;
      s.used = true;  // parameters are part of the signature; never warn
      int index = add_symbol(s);
      p.symbol = index;
      check_name_allowed(p.name, p.name_span);
      declare(p.name, index, p.name_span);
      reference(p.name_span, index, true);
    }
    loop_depth_ = 0;
    // The body's statements share the parameters' scope, as in GLSL.
    block_end_.push_back(f.body->span.end);
    for (Stmt* s : f.body->body) check_stmt(s);
    block_end_.pop_back();
    scopes_.pop_back();
    // After a syntax error the body may be cut short; its missing return is no news.
    if (!parse_errors_ && !fs.type->is_error() && fs.type->kind != TypeKind::Void && !always_returns(f.body)) {
      uint32_t end = f.body->span.end > 0 ? f.body->span.end - 1 : 0;
      Diagnostic* d = error(codes::kMissingReturn, Span{id_, end, end + 1},
                            "function " + q(f.name) + " can reach its end without returning a value");
      note(d, f.name_span, "declared to return " + q(fs.type->name) + " here");
    }
    warn_unused_locals(f.symbol);
    current_function_ = -1;
  }

  // Warnings only when there are no errors: an error often makes a variable look unused.
  void warn_unused_locals(int function) {
    std::vector<int> locals;
    locals.swap(locals_);
    if (diagnostics_.has_errors()) return;
    for (int index : locals) {
      const SymbolInfo& s = sym(index);
      if (s.function == function && s.kind == SymbolKind::Variable && !s.used && !s.name.empty() && s.name[0] != '_')
        diagnostics_.add(Diagnostic{Severity::Warning, std::string(codes::kUnusedVariable), s.declared_at,
                                    "variable " + q(s.name) + " is never used", {}});
    }
  }

  static bool always_returns(const Stmt* s) {
    if (!s) return false;
    switch (s->kind) {
      case StmtKind::Return: return true;
      case StmtKind::Block:
        for (const Stmt* c : s->body)
          if (always_returns(c)) return true;
        return false;
      case StmtKind::If: return always_returns(s->then_branch) && always_returns(s->else_branch);
      case StmtKind::Error: return true;  // already diagnosed; do not pile on
      default: return false;
    }
  }

  void check_main() {
    auto [lo, hi] = functions_.equal_range("main");
    if (lo == hi) {
      if (diagnostics_.has_errors()) return;  // a parse error may have eaten it
      Diagnostic* d = error(codes::kBadMain, Span{id_, 0, 0}, "the program has no `main` function");
      help(d, "every program needs `LtColor main(LtVec2 currentPixel)`, run once per output pixel");
      return;
    }
    const SymbolInfo& m = sym(lo->second);
    TypeTable& T = program_->types;
    bool ok = m.param_types.size() == 1 && (m.param_types[0] == T.vector(TypeKind::Float, 2) || m.param_types[0]->is_error()) &&
              (m.type == T.vector(TypeKind::Float, 4) || m.type->is_error()) &&
              m.param_qualifiers[0] == ParamQualifier::In && std::next(lo) == hi;
    if (!ok) {
      Diagnostic* d = error(codes::kBadMain, m.declared_at, "`main` must be declared as `LtColor main(LtVec2 currentPixel)`");
      help(d, "it is run once per output pixel; `currentPixel` is in pixels from the lower-left corner");
      return;
    }
    program_->main = m.decl;
    if (!m.decl->body) error(codes::kBadMain, m.declared_at, "`main` is declared but never defined");
  }

  void check_recursion_and_order() {
    // Depth-first over the call graph: a back edge is recursion; the post-order is the emission
    // order (callees first), deterministic because calls are visited in source order.
    std::vector<int> state(program_->symbols.size(), 0);
    std::vector<int> stack;
    std::function<void(int)> visit = [&](int f) {
      state[size_t(f)] = 1;
      stack.push_back(f);
      for (auto& [callee, span] : calls_[f]) {
        if (state[size_t(callee)] == 1) {
          if (!reported_recursion_.count(callee)) {
            reported_recursion_.insert(callee);
            std::string chain;
            auto it = std::find(stack.begin(), stack.end(), callee);
            for (; it != stack.end(); ++it) chain += q(sym(*it).name) + " calls ";
            chain += q(sym(callee).name);
            Diagnostic* d = error(codes::kRecursion, span,
                                  callee == f ? "function " + q(sym(f).name) + " calls itself; recursion is not allowed"
                                              : "recursion is not allowed: " + chain);
            help(d, "GLSL has no recursion; rewrite it as a loop");
          }
          continue;
        }
        if (state[size_t(callee)] == 0) visit(callee);
      }
      stack.pop_back();
      state[size_t(f)] = 2;
      program_->function_order.push_back(f);
    };
    for (TopLevel& item : module_.items)
      if (item.kind == TopLevel::Function && item.function->symbol >= 0 && item.function->body &&
          sym(item.function->symbol).decl == item.function && state[size_t(item.function->symbol)] == 0)
        visit(item.function->symbol);
  }

  void finish_scene_counts() {
    CheckedProgram& p = *program_;
    if (options_.scene) {
      p.num_cameras = std::max(1, options_.scene->camera_count);
      p.num_lightfields = options_.scene->lightfield_count;
    } else {
      int max_camera = 0;
      for (int c : p.camera_ids) max_camera = std::max(max_camera, c + 1);
      p.num_cameras = std::max(1, max_camera);
      int max_lf = 0;
      for (int c : p.sample_lf_ids) max_lf = std::max(max_lf, c + 1);
      for (int c : p.warp_lf_ids) max_lf = std::max(max_lf, c + 1);
      p.num_lightfields = std::max(1, max_lf);
    }
  }

  // ---------------------------------------------------------------- globals
  void check_name_allowed(std::string_view name, Span at) {
    if (is_reserved_library_name(name))
      error(codes::kReservedName, at,
            "names beginning with `Li`, `Lt`, `LI_` or `gl_` are reserved for the library; rename " + q(name));
  }

  void check_global(GlobalDecl& g) {
    Stmt* decl = g.declaration;
    if (!decl || decl->kind != StmtKind::Declaration) return;
    SymbolKind kind = g.kind == GlobalKind::Uniform ? SymbolKind::Uniform
                      : g.kind == GlobalKind::Constant ? SymbolKind::Constant
                                                        : SymbolKind::Variable;
    check_declaration(decl, kind, /*global=*/true);
  }

  void check_declaration(Stmt* decl, SymbolKind kind, bool global) {
    TypeTable& T = program_->types;
    const Type* base = resolve_type(decl->type);
    for (Declarator& d : decl->declarators) {
      const Type* t = base;
      if (d.is_array) t = base->is_error() ? base : array_of(base, d.array_size, d.name_span);
      if (d.init) {
        const Type* it = check_expr(d.init);
        coerce(d.init, t, "cannot initialise " + q(d.name) + " with this value");
        if (global && !d.init->checked.is_constant && !it->is_error()) {
          Diagnostic* diag = error(codes::kNotConstant, d.init->span,
                                   std::string(kind == SymbolKind::Uniform ? "a uniform's default" : "a global initialiser") +
                                       " must be a constant expression");
          help(diag, "compute it inside `main` instead, or make the inputs `const`");
        }
      } else if (kind == SymbolKind::Constant || decl->is_const) {
        error(codes::kNotConstant, d.name_span, "the constant " + q(d.name) + " needs a value: write `= ...`");
      }
      if (kind == SymbolKind::Uniform && !t->is_error() && !(t->is_scalar() || t->is_vector() || t->is_matrix())) {
        error(codes::kInvalidUniform, decl->type.span,
              "a uniform must be a scalar, vector or matrix (it is set from the scene or the command line), not " + q(t->name));
      }
      SymbolInfo s;
      s.name = std::string(d.name);
      s.kind = decl->is_const && kind == SymbolKind::Variable ? SymbolKind::Constant : kind;
      s.type = t;
      s.type_spelling = spelling(t, decl->type.name);
      s.declared_at = d.name_span;
      s.read_only = s.kind == SymbolKind::Constant || s.kind == SymbolKind::Uniform;
      s.function = global ? -1 : current_function_;
      s.used = global;
      if (s.kind == SymbolKind::Constant && d.init && d.init->checked.has_value && t->is_scalar()) {
        s.has_value = true;
        s.value = convert_value(d.init->checked.constant_value, t);
      }
      if (s.kind == SymbolKind::Uniform && d.init) s.default_value = constant_components(d.init, t);
      s.scope = global ? Span{id_, 0, uint32_t(file_.text().size())} : Span{id_, d.name_span.begin, scope_end()};
      check_name_allowed(d.name, d.name_span);
      int index = add_symbol(s);
      if (!global) locals_.push_back(index);
      d.symbol = index;
      declare(d.name, index, d.name_span);
      reference(d.name_span, index, true);
      if (global) program_->global_order.push_back(index);
      (void)T;
    }
  }

  uint32_t scope_end() const { return block_end_.empty() ? uint32_t(file_.text().size()) : block_end_.back(); }

  static double convert_value(double v, const Type* t) {
    if (t->kind == TypeKind::Int) return std::trunc(v);
    if (t->kind == TypeKind::Bool) return v != 0 ? 1 : 0;
    return v;
  }

  // The components of a constant initialiser (for uniform defaults), or empty if unknown.
  std::vector<double> constant_components(Expr* e, const Type* t) {
    std::vector<double> out;
    std::function<bool(Expr*)> collect = [&](Expr* x) -> bool {
      if (x->checked.has_value) {
        out.push_back(x->checked.constant_value);
        return true;
      }
      if (x->kind == ExprKind::Construct) {
        for (Expr* a : x->operands)
          if (!collect(a)) return false;
        return true;
      }
      return false;
    };
    if (!collect(e)) return {};
    int n = t->components();
    if (int(out.size()) == n) return out;
    if (out.size() == 1 && t->is_vector()) return std::vector<double>(size_t(n), out[0]);
    if (out.size() == 1 && t->is_matrix()) {
      std::vector<double> m(size_t(n), 0.0);
      for (int i = 0; i < t->size; ++i) m[size_t(i * t->size + i)] = out[0];
      return m;
    }
    return {};
  }

  // ---------------------------------------------------------------- statements
  void check_stmt(Stmt* s) {
    if (!s) return;
    switch (s->kind) {
      case StmtKind::Error:
      case StmtKind::Empty: return;
      case StmtKind::Block:
        scopes_.emplace_back();
        block_end_.push_back(s->span.end);
        for (Stmt* c : s->body) check_stmt(c);
        block_end_.pop_back();
        scopes_.pop_back();
        return;
      case StmtKind::Declaration: check_declaration(s, SymbolKind::Variable, false); return;
      case StmtKind::Expression:
        if (s->expr) check_expr(s->expr);
        return;
      case StmtKind::If:
        check_condition(s->expr, "`if`");
        check_branch(s->then_branch);
        check_branch(s->else_branch);
        return;
      case StmtKind::While:
      case StmtKind::DoWhile:
        check_condition(s->expr, s->kind == StmtKind::While ? "`while`" : "`do ... while`");
        ++loop_depth_;
        check_branch(s->then_branch);
        --loop_depth_;
        return;
      case StmtKind::For:
        scopes_.emplace_back();
        block_end_.push_back(s->span.end);
        check_stmt(s->init);
        if (s->expr) check_condition(s->expr, "`for`");
        if (s->step) check_expr(s->step);
        ++loop_depth_;
        check_branch(s->then_branch);
        --loop_depth_;
        block_end_.pop_back();
        scopes_.pop_back();
        return;
      case StmtKind::Break:
      case StmtKind::Continue:
        if (loop_depth_ == 0)
          error(codes::kBreakOutsideLoop, s->span,
                std::string(s->kind == StmtKind::Break ? "`break`" : "`continue`") + " outside a loop");
        return;
      case StmtKind::Return: {
        if (current_return_ == nullptr) return;
        if (s->expr) {
          const Type* t = check_expr(s->expr);
          if (current_return_->kind == TypeKind::Void) {
            if (!t->is_error()) error(codes::kReturnMismatch, s->expr->span, "this function returns `LtVoid`; remove the value");
          } else {
            if (!current_return_->is_error() && !t->is_error() && !convertible(t, current_return_)) {
              Diagnostic* d = error(codes::kReturnMismatch, s->expr->span,
                                    "returning " + q(t->name) + " from a function that returns " + q(current_return_->name));
              note(d, sym(current_function_).declared_at, "the return type is declared here");
            } else {
              coerce(s->expr, current_return_, "return value");
            }
          }
        } else if (!current_return_->is_error() && current_return_->kind != TypeKind::Void) {
          error(codes::kReturnMismatch, s->span, "this function must return a value of type " + q(current_return_->name));
        }
        return;
      }
    }
  }

  // A branch that is a single declaration still gets its own scope, as in GLSL.
  void check_branch(Stmt* s) {
    if (!s) return;
    if (s->kind == StmtKind::Block) {
      check_stmt(s);
      return;
    }
    scopes_.emplace_back();
    block_end_.push_back(s->span.end);
    check_stmt(s);
    block_end_.pop_back();
    scopes_.pop_back();
  }

  void check_condition(Expr* e, std::string_view what) {
    if (!e) return;
    const Type* t = check_expr(e);
    if (t->is_error()) return;
    if (t != program_->types.boolean()) {
      Diagnostic* d = error(codes::kConditionNotBool, e->span, "the condition of " + std::string(what) + " must be `LtBool`, found " + q(t->name));
      if (t->is_vector() && t->base() == TypeKind::Bool) help(d, "use `any(...)` or `all(...)` to reduce a vector of booleans");
    }
  }

  // ---------------------------------------------------------------- expressions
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

  // Records each expression's type in pre-order (a slot taken on entry, filled on exit), so the
  // list comes out sorted by position for the tools without a sort.
  const Type* check_expr(Expr* e) {
    if (e->checked.type) return e->checked.type;
    auto& types = program_->expression_types;
    size_t slot = types.size();
    types.push_back(ExpressionType{e->span, {}});
    const Type* t = check_expr_inner(e);
    if (!t->is_error()) types[slot].type = t->name;
    return t;
  }

  const Type* check_expr_inner(Expr* e) {
    TypeTable& T = program_->types;
    switch (e->kind) {
      case ExprKind::Error: return set(e, T.error());
      case ExprKind::IntLiteral: {
        long long v = 0;
        bool ok = true;
        std::string text(e->text);
        try {
          size_t used = 0;
          v = std::stoll(text, &used, 0);
          ok = used == text.size();
        } catch (...) {
          ok = false;
        }
        if (!ok || v > 2147483647LL) {
          error(codes::kIntegerTooLarge, e->span, "integer literal " + q(e->text) + " does not fit in 32 bits (`LtInt`)");
          return set(e, T.error());
        }
        set_value(e, double(v));
        return set(e, T.integer());
      }
      case ExprKind::FloatLiteral: {
        std::string text(e->text);
        if (!text.empty() && (text.back() == 'f' || text.back() == 'F')) text.pop_back();
        double v = std::strtod(text.c_str(), nullptr);
        set_value(e, v);
        return set(e, T.floating());
      }
      case ExprKind::BoolLiteral:
        set_value(e, e->text == "true" ? 1 : 0);
        return set(e, T.boolean());
      case ExprKind::Name: return check_name(e);
      case ExprKind::Unary: return check_unary(e);
      case ExprKind::Binary: return check_binary(e);
      case ExprKind::Assign: return check_assign(e);
      case ExprKind::Ternary: return check_ternary(e);
      case ExprKind::Call: return check_call(e);
      case ExprKind::Construct: return check_construct(e);
      case ExprKind::Member: return check_member(e);
      case ExprKind::Index: return check_index(e);
      case ExprKind::PostIncrement:
      case ExprKind::PreIncrement: {
        const Type* t = check_expr(e->operands[0]);
        if (t->is_error()) return set(e, t);
        if (!(t->base() == TypeKind::Int || t->base() == TypeKind::Float) || !(t->is_scalar() || t->is_vector())) {
          error(codes::kInvalidOperands, e->span, q(e->text) + " needs a numeric variable, found " + q(t->name));
          return set(e, T.error());
        }
        require_lvalue(e->operands[0], "cannot " + std::string(e->text == "++" ? "increment" : "decrement"));
        return set(e, t);
      }
      case ExprKind::ArrayLength: {
        const Type* t = check_expr(e->operands[0]);
        if (t->is_error()) return set(e, t);
        if (t->kind == TypeKind::Array || t->is_vector() || t->is_matrix()) {
          set_value(e, t->kind == TypeKind::Array ? t->size : t->size);
          return set(e, T.integer());
        }
        error(codes::kUnknownField, e->name_span, q(t->name) + " has no `length()`; only arrays, vectors and matrices do");
        return set(e, T.error());
      }
    }
    return set(e, T.error());
  }

  const Type* check_name(Expr* e) {
    TypeTable& T = program_->types;
    int s = lookup(e->text);
    if (s < 0) {
      auto fn = functions_.find(std::string(e->text));
      if (fn != functions_.end() || program_->library.has_function(e->text)) {
        error(codes::kUnknownName, e->span, q(e->text) + " is a function; call it with `(...)`");
        return set(e, T.error());
      }
      Diagnostic* d = error(codes::kUnknownName, e->span, "unknown name " + q(e->text));
      std::vector<std::string> names = visible_names();
      std::string m = closest_match(e->text, names);
      if (!m.empty()) help(d, "did you mean " + q(m) + "?");
      return set(e, T.error());
    }
    SymbolInfo& info = sym(s);
    info.used = true;
    e->checked.symbol = s;
    reference(e->span, s);
    if (info.has_value) set_value(e, info.value);
    else e->checked.is_constant = info.kind == SymbolKind::Constant;
    e->checked.is_lvalue = !info.read_only;
    return set(e, info.type);
  }

  bool require_lvalue(Expr* e, const std::string& action) {
    if (!e->checked.type || e->checked.type->is_error()) return false;
    // Find the root variable to name it in the message.
    Expr* root = e;
    while (root->kind == ExprKind::Member || root->kind == ExprKind::Index) root = root->operands[0];
    if (e->checked.is_lvalue) return true;
    if (root->kind == ExprKind::Name && root->checked.symbol >= 0) {
      const SymbolInfo& s = sym(root->checked.symbol);
      std::string what = s.kind == SymbolKind::Uniform ? "the uniform " : s.kind == SymbolKind::Constant ? "the constant "
                         : s.kind == SymbolKind::BuiltinConstant ? "the library constant "
                         : (s.kind == SymbolKind::SceneCamera || s.kind == SymbolKind::SceneLightField) ? "the scene object "
                         : s.kind == SymbolKind::Parameter ? "the `const` parameter "
                                                            : "";
      if (e->kind == ExprKind::Member && e->checked.swizzle && root->checked.is_lvalue) {
        error(codes::kNotAssignable, e->name_span, action + ": the swizzle " + q(e->text) + " repeats a component");
        return false;
      }
      Diagnostic* d = error(codes::kNotAssignable, e->span, action + " " + what + q(s.name) + ": it is read-only");
      if (s.kind == SymbolKind::Uniform) help(d, "uniforms are set from the scene or `--set`; copy it into a local variable to change it");
      else if (s.declared_at.end > 0 && s.kind != SymbolKind::SceneCamera && s.kind != SymbolKind::SceneLightField) note(d, s.declared_at, "declared here");
      return false;
    }
    error(codes::kNotAssignable, e->span, action + " this expression: it is not a variable");
    return false;
  }

  const Type* check_unary(Expr* e) {
    TypeTable& T = program_->types;
    Expr* x = e->operands[0];
    const Type* t = check_expr(x);
    if (t->is_error()) return set(e, t);
    std::string_view op = e->text;
    bool ok = false;
    if (op == "-" || op == "+") ok = (t->base() == TypeKind::Int || t->base() == TypeKind::Float) && (t->is_scalar() || t->is_vector() || t->is_matrix());
    else if (op == "!") ok = t == T.boolean();
    else if (op == "~") ok = t->base() == TypeKind::Int && (t->is_scalar() || t->is_vector());
    if (!ok) {
      error(codes::kInvalidOperands, e->span, "unary " + q(op) + " cannot be applied to " + q(t->name));
      return set(e, T.error());
    }
    if (x->checked.has_value) {
      double v = x->checked.constant_value;
      set_value(e, op == "-" ? -v : op == "!" ? (v != 0 ? 0 : 1) : op == "~" ? double(~(long long)v) : v);
    } else {
      mark_constant(e, x->checked.is_constant);
    }
    return set(e, t);
  }

  // The type of `a op b` with GLSL's rules, after int→float promotion. Records the conversions
  // on the operands. nullptr when the operator does not apply.
  const Type* binary_result(std::string_view op, Expr* a, Expr* b, bool for_compound = false) {
    TypeTable& T = program_->types;
    const Type* ta = a->checked.type;
    const Type* tb = b->checked.type;
    auto numeric = [](const Type* t) { return (t->base() == TypeKind::Int || t->base() == TypeKind::Float) && (t->is_scalar() || t->is_vector() || t->is_matrix()); };
    if (op == "&&" || op == "||" || op == "^^") return ta == T.boolean() && tb == T.boolean() ? T.boolean() : nullptr;
    if (op == "==" || op == "!=") {
      if (ta == tb) return ta->kind == TypeKind::Void ? nullptr : T.boolean();
      if (numeric(ta) && numeric(tb) && !ta->is_matrix() && !tb->is_matrix()) {
        // Promote the base, then broadcast a scalar against a vector (DESIGN.md: `dir != 0`).
        TypeKind base = (ta->base() == TypeKind::Float || tb->base() == TypeKind::Float) ? TypeKind::Float : TypeKind::Int;
        const Type* pa = T.with_base(ta, base);
        const Type* pb = T.with_base(tb, base);
        if (pa == pb) {
          if (pa != ta) a->checked.converted_to = pa;
          if (pb != tb) b->checked.converted_to = pb;
          return T.boolean();
        }
        if (pa->is_vector() && pb->is_scalar()) {
          b->checked.converted_to = pa;
          if (pa != ta) a->checked.converted_to = pa;
          return T.boolean();
        }
        if (pb->is_vector() && pa->is_scalar()) {
          a->checked.converted_to = pb;
          if (pb != tb) b->checked.converted_to = pb;
          return T.boolean();
        }
      }
      if (ta->is_vector() && tb->is_scalar() && ta->base() == TypeKind::Bool && tb == T.boolean()) {
        b->checked.converted_to = ta;
        return T.boolean();
      }
      return nullptr;
    }
    bool bitwise = op == "&" || op == "|" || op == "^" || op == "<<" || op == ">>" || op == "%";
    if (bitwise) {
      if (ta->base() != TypeKind::Int || tb->base() != TypeKind::Int || ta->is_matrix() || tb->is_matrix()) return nullptr;
      if (!(ta->is_scalar() || ta->is_vector()) || !(tb->is_scalar() || tb->is_vector())) return nullptr;
      if (op == "<<" || op == ">>") return (tb->is_scalar() || tb == ta) ? ta : nullptr;
      if (ta == tb) return ta;
      if (ta->is_vector() && tb->is_scalar()) return ta;
      if (tb->is_vector() && ta->is_scalar() && !for_compound) return tb;
      return nullptr;
    }
    if (!numeric(ta) || !numeric(tb)) return nullptr;
    bool relational = op == "<" || op == ">" || op == "<=" || op == ">=";
    TypeKind base = (ta->base() == TypeKind::Float || tb->base() == TypeKind::Float) ? TypeKind::Float : TypeKind::Int;
    const Type* pa = ta->is_matrix() ? ta : T.with_base(ta, base);
    const Type* pb = tb->is_matrix() ? tb : T.with_base(tb, base);
    if (for_compound && pa != ta) return nullptr;  // `int += float` would narrow
    auto commit = [&](const Type* result) {
      if (pa != ta) a->checked.converted_to = pa;
      if (pb != tb) b->checked.converted_to = pb;
      return result;
    };
    if (relational) return pa->is_scalar() && pb->is_scalar() ? commit(T.boolean()) : nullptr;
    if (pa == pb) {
      if (pa->is_matrix() && op == "*") return commit(pa);  // matrix product
      return commit(pa);
    }
    if (pa->is_scalar() && (pb->is_vector() || pb->is_matrix())) return for_compound ? nullptr : commit(pb);
    if (pb->is_scalar() && (pa->is_vector() || pa->is_matrix())) return commit(pa);
    if (op == "*" && pa->is_matrix() && pb->is_vector() && pb->size == pa->size) return for_compound ? nullptr : commit(pb);
    if (op == "*" && pa->is_vector() && pb->is_matrix() && pa->size == pb->size) return commit(pa);
    return nullptr;
  }

  const Type* check_binary(Expr* e) {
    TypeTable& T = program_->types;
    Expr* a = e->operands[0];
    Expr* b = e->operands[1];
    const Type* ta = check_expr(a);
    const Type* tb = check_expr(b);
    if (ta->is_error() || tb->is_error()) return set(e, T.error());
    const Type* r = binary_result(e->text, a, b);
    if (!r) {
      Diagnostic* d = error(codes::kInvalidOperands, e->name_span,
                            "operator " + q(e->text) + " cannot be applied to " + q(ta->name) + " and " + q(tb->name));
      if ((e->text == "&&" || e->text == "||") && (ta->is_vector() || tb->is_vector()))
        help(d, "use `any(...)` or `all(...)` on vectors of booleans");
      else if (ta->is_vector() && tb->is_vector() && ta->size != tb->size)
        help(d, "the vectors have different sizes; use a swizzle such as `.xyz` to match them");
      return set(e, T.error());
    }
    bool constant = a->checked.is_constant && b->checked.is_constant;
    if (a->checked.has_value && b->checked.has_value && r->is_scalar()) {
      double x = a->checked.constant_value, y = b->checked.constant_value;
      bool ints = (a->checked.converted_to ? a->checked.converted_to : ta)->base() == TypeKind::Int &&
                  (b->checked.converted_to ? b->checked.converted_to : tb)->base() == TypeKind::Int;
      std::string_view op = e->text;
      double v = 0;
      bool known = true;
      if (op == "+") v = x + y;
      else if (op == "-") v = x - y;
      else if (op == "*") v = x * y;
      else if (op == "/") {
        if (y == 0) known = false;
        else v = ints ? std::trunc(x / y) : x / y;
      } else if (op == "%") {
        if (y == 0) known = false;
        else v = double((long long)x % (long long)y);
      } else if (op == "<") v = x < y;
      else if (op == ">") v = x > y;
      else if (op == "<=") v = x <= y;
      else if (op == ">=") v = x >= y;
      else if (op == "==") v = x == y;
      else if (op == "!=") v = x != y;
      else if (op == "&&") v = (x != 0) && (y != 0);
      else if (op == "||") v = (x != 0) || (y != 0);
      else if (op == "^^") v = (x != 0) != (y != 0);
      else if (op == "&") v = double((long long)x & (long long)y);
      else if (op == "|") v = double((long long)x | (long long)y);
      else if (op == "^") v = double((long long)x ^ (long long)y);
      else if (op == "<<") v = (y >= 0 && y < 32) ? double((long long)((unsigned long long)(long long)x << (long long)y) & 0xffffffffLL) : 0;
      else if (op == ">>") v = (y >= 0 && y < 32) ? double((long long)x >> (long long)y) : 0;
      else known = false;
      if (known && (!ints || std::fabs(v) <= 2147483648.0)) set_value(e, v);
      else mark_constant(e, constant);
    } else {
      mark_constant(e, constant);
    }
    return set(e, r);
  }

  const Type* check_assign(Expr* e) {
    TypeTable& T = program_->types;
    Expr* lhs = e->operands[0];
    Expr* rhs = e->operands[1];
    const Type* tl = check_expr(lhs);
    const Type* tr = check_expr(rhs);
    if (tl->is_error() || tr->is_error()) return set(e, tl->is_error() ? tl : tr);
    if (!require_lvalue(lhs, "cannot assign to")) return set(e, T.error());
    if (e->text == "=") {
      coerce(rhs, tl, "cannot assign this value to " + describe_target(lhs));
      return set(e, tl);
    }
    std::string op(e->text.substr(0, e->text.size() - 1));
    const Type* r = binary_result(op, lhs, rhs, /*for_compound=*/true);
    lhs->checked.converted_to = nullptr;  // the target itself is never converted
    if (!r || r != tl) {
      error(codes::kInvalidOperands, e->name_span,
            "operator " + q(e->text) + " cannot be applied to " + q(tl->name) + " and " + q(tr->name));
      return set(e, T.error());
    }
    return set(e, tl);
  }

  std::string describe_target(Expr* lhs) {
    if (lhs->kind == ExprKind::Name) return q(lhs->text) + " (" + q(lhs->checked.type->name) + ")";
    return "a " + q(lhs->checked.type->name);
  }

  const Type* check_ternary(Expr* e) {
    TypeTable& T = program_->types;
    check_condition(e->operands[0], "`?:`");
    const Type* a = check_expr(e->operands[1]);
    const Type* b = check_expr(e->operands[2]);
    if (a->is_error() || b->is_error()) return set(e, T.error());
    const Type* r = nullptr;
    if (a == b) r = a;
    else if (convertible(a, b)) {
      e->operands[1]->checked.converted_to = b;
      r = b;
    } else if (convertible(b, a)) {
      e->operands[2]->checked.converted_to = a;
      r = a;
    }
    if (!r || r->kind == TypeKind::Void) {
      error(codes::kTypeMismatch, e->span, "the branches of `?:` have different types: " + q(a->name) + " and " + q(b->name));
      return set(e, T.error());
    }
    mark_constant(e, e->operands[0]->checked.is_constant && e->operands[1]->checked.is_constant && e->operands[2]->checked.is_constant);
    return set(e, r);
  }

  // ---- calls
  struct Candidate {
    int cost = 0;
    bool viable = false;
  };

  Candidate match(const std::vector<const Type*>& params, const ExprList& args) {
    Candidate c;
    if (params.size() != args.size()) return c;
    c.viable = true;
    for (size_t i = 0; i < args.size(); ++i) {
      const Type* at = args[i]->checked.type;
      if (at->is_error() || params[i]->is_error()) continue;
      if (at == params[i]) continue;
      if (convertible(at, params[i])) c.cost += 1;
      else {
        c.viable = false;
        return c;
      }
    }
    return c;
  }

  // GLSL 4.x resolution: the viable candidate needing the fewest implicit conversions wins;
  // `ties` counts the candidates at that cost (more than one with conversions is ambiguous).
  struct Selection {
    int best = -1;
    int cost = 0;
    int ties = 0;
  };
  Selection select_overload(const std::vector<std::pair<int, std::vector<const Type*>>>& candidates, const ExprList& args) {
    Selection s{-1, 1 << 30, 0};
    for (const auto& [id, params] : candidates) {
      Candidate c = match(params, args);
      if (!c.viable) continue;
      if (c.cost < s.cost) s = Selection{id, c.cost, 1};
      else if (c.cost == s.cost) ++s.ties;
    }
    return s;
  }

  std::string arg_list(const ExprList& args) {
    std::string s = "(";
    for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i]->checked.type->name;
    return s + ")";
  }

  const Type* check_call(Expr* e) {
    TypeTable& T = program_->types;
    bool any_error = false;
    for (Expr* a : e->operands)
      if (check_expr(a)->is_error()) any_error = true;
    // A local variable hides a function of the same name (as in GLSL).
    int local = lookup(e->text);
    if (local >= 0 && sym(local).kind != SymbolKind::Function) {
      error(codes::kUnknownFunction, e->name_span, q(e->text) + " is a variable, not a function");
      return set(e, T.error());
    }
    // User functions.
    auto [lo, hi] = functions_.equal_range(std::string(e->text));
    if (lo != hi) {
      std::vector<std::pair<int, std::vector<const Type*>>> candidates;
      for (auto it = lo; it != hi; ++it) candidates.emplace_back(it->second, sym(it->second).param_types);
      auto [best, best_cost, ties] = select_overload(candidates, e->operands);
      if (best < 0) {
        if (any_error) return set(e, T.error());
        bool single = std::next(lo) == hi;
        Diagnostic* d;
        if (single && sym(lo->second).param_types.size() != e->operands.size())
          d = error(codes::kArgumentCount, e->span,
                    q(e->text) + " takes " + std::to_string(sym(lo->second).param_types.size()) + " argument(s) but " +
                        std::to_string(e->operands.size()) + " were given");
        else
          d = error(codes::kNoMatchingOverload, e->span, "no overload of " + q(e->text) + " takes " + arg_list(e->operands));
        for (auto it = lo; it != hi; ++it) note(d, sym(it->second).declared_at, "candidate: " + user_signature(it->second));
        return set(e, T.error());
      }
      if (ties > 1 && best_cost > 0) {
        Diagnostic* d = error(codes::kAmbiguousCall, e->span, "the call " + std::string(e->text) + arg_list(e->operands) + " is ambiguous");
        for (auto it = lo; it != hi; ++it)
          if (match(sym(it->second).param_types, e->operands).viable) note(d, sym(it->second).declared_at, "candidate: " + user_signature(it->second));
        return set(e, T.error());
      }
      SymbolInfo& f = sym(best);
      f.used = true;
      for (size_t i = 0; i < e->operands.size(); ++i) {
        coerce(e->operands[i], f.param_types[i], "argument");
        if (f.param_qualifiers[i] != ParamQualifier::In) {
          e->operands[i]->checked.converted_to = nullptr;
          if (e->operands[i]->checked.type != f.param_types[i] && !e->operands[i]->checked.type->is_error()) {
            error(codes::kTypeMismatch, e->operands[i]->span,
                  "an `out` argument must have exactly the parameter's type " + q(f.param_types[i]->name));
          } else {
            require_lvalue(e->operands[i], "cannot pass as an `out` argument");
          }
        }
      }
      e->checked.symbol = best;
      reference(e->name_span, best);
      if (current_function_ >= 0) calls_[current_function_].emplace_back(best, e->name_span);
      return set(e, f.type);
    }
    // Library functions.
    const Library& lib = program_->library;
    static const std::vector<int> kNone;
    const std::vector<int>* found = lib.find(e->text);
    const std::vector<int>& overloads = found ? *found : kNone;
    if (overloads.empty()) {
      Diagnostic* d = error(codes::kUnknownFunction, e->name_span, "unknown function " + q(e->text));
      std::vector<std::string> names = lib.names;
      for (const auto& [n, i] : functions_) names.push_back(n);
      std::string m = closest_match(e->text, names);
      if (!m.empty()) help(d, "did you mean " + q(m) + "?");
      return set(e, T.error());
    }
    if (any_error) {
      // Still pick a result type when every overload agrees, so the caller type-checks.
      const Type* r = lib.overloads[size_t(overloads[0])].result;
      for (int o : overloads)
        if (lib.overloads[size_t(o)].result != r) r = T.error();
      return set(e, r);
    }
    std::vector<std::pair<int, std::vector<const Type*>>> candidates;
    for (int o : overloads) {
      std::vector<const Type*> params;
      for (const BuiltinParam& p : lib.overloads[size_t(o)].params) params.push_back(p.type);
      candidates.emplace_back(o, std::move(params));
    }
    auto [best, best_cost, ties] = select_overload(candidates, e->operands);
    if (best < 0) {
      bool same_arity = false;
      for (int o : overloads) same_arity |= lib.overloads[size_t(o)].params.size() == e->operands.size();
      Diagnostic* d;
      if (!same_arity && overloads.size() >= 1) {
        size_t n = lib.overloads[size_t(overloads[0])].params.size();
        d = error(codes::kArgumentCount, e->span,
                  q(e->text) + " takes " + std::to_string(n) + " argument(s) but " + std::to_string(e->operands.size()) + " were given");
      } else {
        d = error(codes::kNoMatchingOverload, e->span, "no overload of " + q(e->text) + " takes " + arg_list(e->operands));
      }
      int shown = 0;
      for (int o : overloads) {
        if (shown == 8) {
          help(d, "and " + std::to_string(overloads.size() - 8) + " more overloads");
          break;
        }
        help(d, "candidate: " + lib.overloads[size_t(o)].signature());
        ++shown;
      }
      return set(e, T.error());
    }
    if (ties > 1 && best_cost > 0) {
      Diagnostic* d = error(codes::kAmbiguousCall, e->span, "the call " + std::string(e->text) + arg_list(e->operands) + " is ambiguous");
      for (int o : overloads) {
        std::vector<const Type*> params;
        for (const BuiltinParam& p : lib.overloads[size_t(o)].params) params.push_back(p.type);
        if (match(params, e->operands).viable) help(d, "candidate: " + lib.overloads[size_t(o)].signature());
      }
      return set(e, T.error());
    }
    const BuiltinOverload& o = lib.overloads[size_t(best)];
    bool all_constant = true;
    for (size_t i = 0; i < e->operands.size(); ++i) {
      coerce(e->operands[i], o.params[i].type, "argument");
      all_constant &= e->operands[i]->checked.is_constant;
      check_scene_argument(e, o, i);
    }
    e->checked.builtin = best;
    if (!o.snippet.empty()) program_->snippets.insert(o.snippet);
    program_->used_builtins.insert(best);
    // GLSL math on constants is a constant expression; library calls never are, nor the math that
    // glslang cannot evaluate at compile time (library.def `fold=no`).
    mark_constant(e, all_constant && !o.is_library && o.foldable);
    return set(e, o.result);
  }

  void check_scene_argument(Expr* call, const BuiltinOverload& o, size_t i) {
    const BuiltinParam& p = o.params[i];
    if (p.tag == ParamTag::None) return;
    Expr* arg = call->operands[i];
    bool camera = p.tag == ParamTag::Camera;
    bool is_warp = o.lowering == BuiltinLowering::PerLightField && o.name == "LiWarpRayLookup";
    if (!arg->checked.has_value) {
      if (camera) program_->dynamic_camera = true;
      else if (is_warp) program_->dynamic_warp_lf = true;
      else program_->dynamic_sample_lf = true;
      return;
    }
    int id = int(arg->checked.constant_value);
    const char* what = camera ? "camera" : "light field";
    // A scene name of the wrong kind is the likeliest slip: say so.
    if (arg->kind == ExprKind::Name && arg->checked.symbol >= 0) {
      const SymbolInfo& s = sym(arg->checked.symbol);
      bool is_camera = s.kind == SymbolKind::SceneCamera, is_lf = s.kind == SymbolKind::SceneLightField;
      if ((camera && is_lf) || (!camera && is_camera)) {
        Diagnostic* d = error(codes::kWrongSceneKind, arg->span,
                              q(s.name) + " is a " + (is_camera ? "camera" : "light field") + ", but " + q(o.name) +
                                  " expects a " + what + " here");
        if (s.declared_at.end > 0) note(d, s.declared_at, "the scene declares it here");
        return;
      }
    }
    int count = options_.scene ? (camera ? options_.scene->camera_count : options_.scene->lightfield_count) : -1;
    if (id < 0 || (count >= 0 && id >= count)) {
      Diagnostic* d = error(codes::kNoSuchSceneObject, arg->span,
                            std::string(what) + " id " + std::to_string(id) + " does not exist" +
                                (count >= 0 ? "; the scene has " + std::to_string(count) + " " + what + (count == 1 ? "" : "s")
                                            : ": ids start at 0"));
      if (options_.scene && count > 0) {
        std::string names;
        for (const SceneObject& so : options_.scene->objects)
          if ((so.kind == SceneObjectKind::Camera) == camera) names += (names.empty() ? "" : ", ") + q(so.name) + " = " + std::to_string(so.id);
        help(d, std::string("the scene's ") + what + "s: " + names);
      }
      return;
    }
    if (options_.scene && !camera) {
      for (const SceneObject& so : options_.scene->objects) {
        if (so.kind != SceneObjectKind::LightField || so.id != id) continue;
        if (is_warp && so.content == LightFieldContent::Color) {
          Diagnostic* d = error(codes::kWrongSceneKind, arg->span, "light field " + q(so.name) + " holds colours, but `LiWarpRayLookup` needs a ray table (made by `lsfield warp`)");
          if (so.declared_at) note(d, *so.declared_at, "the scene declares it here");
          return;
        }
        if (!is_warp && so.content == LightFieldContent::RayTable) {
          Diagnostic* d = error(codes::kWrongSceneKind, arg->span, "light field " + q(so.name) + " is a ray table; sample it with `LiWarpRayLookup`");
          if (so.declared_at) note(d, *so.declared_at, "the scene declares it here");
          return;
        }
      }
    }
    if (camera) program_->camera_ids.insert(id);
    else if (is_warp) program_->warp_lf_ids.insert(id);
    else program_->sample_lf_ids.insert(id);
  }

  std::string user_signature(int f) {
    const SymbolInfo& s = sym(f);
    std::string r = s.type->name + " " + s.name + "(";
    for (size_t i = 0; i < s.param_types.size(); ++i) {
      if (i) r += ", ";
      if (s.param_qualifiers[i] == ParamQualifier::Out) r += "out ";
      if (s.param_qualifiers[i] == ParamQualifier::InOut) r += "inout ";
      r += s.param_types[i]->name;
      if (!s.param_names[i].empty()) r += " " + s.param_names[i];
    }
    return r + ")";
  }

  // ---- constructors
  const Type* check_construct(Expr* e) {
    TypeTable& T = program_->types;
    bool any_error = false;
    for (Expr* a : e->operands)
      if (check_expr(a)->is_error()) any_error = true;
    const Type* t = resolve_type(e->construct_type);
    if (t->is_error() || any_error) return set(e, T.error());
    std::string name = std::string(e->construct_type.name);
    bool constant = true;
    for (Expr* a : e->operands) constant &= a->checked.is_constant;
    auto fail = [&](std::string message) {
      Diagnostic* d = error(codes::kInvalidConstructor, e->span, message);
      (void)d;
      return set(e, T.error());
    };
    if (t->kind == TypeKind::Ray) {
      const Type* v3 = T.vector(TypeKind::Float, 3);
      if (e->operands.size() != 2) return fail("`LtRay(pos, dir)` takes 2 arguments (two `LtVec3`), found " + std::to_string(e->operands.size()));
      for (Expr* a : e->operands) coerce(a, v3, "`LtRay` components are `LtVec3`");
      mark_constant(e, false);
      return set(e, t);
    }
    if (t->kind == TypeKind::Array) {
      if (int(e->operands.size()) != t->size)
        return fail(q(t->name) + " needs " + std::to_string(t->size) + " elements, found " + std::to_string(e->operands.size()));
      for (Expr* a : e->operands) coerce(a, t->element, "array element");
      mark_constant(e, constant);
      return set(e, t);
    }
    // Scalars, vectors, matrices: GLSL's constructor rules; components of any base convert.
    int needed = t->components();
    if (e->operands.empty()) return fail(q(name) + " needs at least one argument");
    for (Expr* a : e->operands) {
      const Type* at = a->checked.type;
      if (!(at->is_scalar() || at->is_vector() || at->is_matrix()))
        return fail("cannot build " + q(name) + " from " + q(at->name));
    }
    if (e->operands.size() == 1) {
      const Type* at = e->operands[0]->checked.type;
      if (at->is_scalar()) {
        // Scalar: broadcast (vectors), diagonal (matrices), conversion (scalars).
        if (e->operands[0]->checked.has_value && t->is_scalar()) set_value(e, convert_value(e->operands[0]->checked.constant_value, t));
        else mark_constant(e, constant);
        return set(e, t);
      }
      if (t->is_matrix() && at->is_matrix()) {
        mark_constant(e, constant);
        return set(e, t);
      }
      if (t->is_matrix() && !at->is_matrix()) {
        if (at->components() != needed) return fail(q(name) + " needs " + std::to_string(needed) + " components, found " + std::to_string(at->components()));
      } else if (at->components() < needed) {
        return fail(q(name) + " needs " + std::to_string(needed) + " components, found " + std::to_string(at->components()));
      } else if (at->is_matrix() && !t->is_matrix()) {
        return fail("cannot build " + q(name) + " from the matrix " + q(at->name));
      }
      mark_constant(e, constant);
      return set(e, t);
    }
    int total = 0;
    for (size_t i = 0; i < e->operands.size(); ++i) {
      const Type* at = e->operands[i]->checked.type;
      if (at->is_matrix()) return fail("a matrix argument must be the only argument of " + q(name));
      if (total >= needed) return fail("too many arguments for " + q(name) + ": it has " + std::to_string(needed) + " components");
      total += at->components();
    }
    if (total < needed) return fail(q(name) + " needs " + std::to_string(needed) + " components, found " + std::to_string(total));
    if (total > needed && t->is_scalar()) return fail("too many arguments for " + q(name));
    mark_constant(e, constant);
    return set(e, t);
  }

  // ---- members, swizzles, indexing
  const Type* check_member(Expr* e) {
    TypeTable& T = program_->types;
    Expr* base = e->operands[0];
    const Type* t = check_expr(base);
    if (t->is_error()) return set(e, t);
    std::string_view field = e->text;
    if (t->kind == TypeKind::Ray) {
      if (field == "pos" || field == "dir") {
        e->checked.is_lvalue = base->checked.is_lvalue;
        mark_constant(e, false);
        return set(e, T.vector(TypeKind::Float, 3));
      }
      Diagnostic* d = error(codes::kUnknownField, e->name_span, "`LtRay` has no field " + q(field));
      std::string m = closest_match(field, {"pos", "dir"});
      help(d, m.empty() ? "its fields are `pos` and `dir` (both `LtVec3`)" : "did you mean " + q(m) + "?");
      return set(e, T.error());
    }
    if (t->is_vector() || t->is_scalar()) {
      static const std::string_view sets[3] = {"xyzw", "rgba", "stpq"};
      int size = t->is_scalar() ? 1 : t->size;
      int which = -1;
      bool repeats = false;
      bool ok = field.size() >= 1 && field.size() <= 4;
      unsigned seen = 0;
      for (size_t i = 0; ok && i < field.size(); ++i) {
        int found = -1, in_set = -1;
        for (int s = 0; s < 3 && found < 0; ++s) {
          size_t p = sets[s].find(field[i]);
          if (p != std::string_view::npos) {
            found = int(p);
            in_set = s;
          }
        }
        if (found < 0 || found >= size) ok = false;
        else if (which >= 0 && in_set != which) ok = false;
        else {
          which = in_set;
          if (seen & (1u << found)) repeats = true;
          seen |= 1u << found;
        }
      }
      if (!ok) {
        Diagnostic* d = error(codes::kUnknownField, e->name_span, q(t->name) + " has no field or swizzle " + q(field));
        help(d, size == 1 ? "a scalar has only `.x`" : "swizzles use up to four of `" + std::string(sets[0].substr(0, size_t(size))) + "` (or `rgba`, `stpq`), not mixed");
        return set(e, T.error());
      }
      e->checked.swizzle = true;
      e->checked.is_lvalue = base->checked.is_lvalue && !repeats;
      mark_constant(e, base->checked.is_constant);
      if (field.size() == 1 && base->checked.has_value) set_value(e, base->checked.constant_value);
      return set(e, T.vector(t->base(), int(field.size())));
    }
    error(codes::kUnknownField, e->name_span, q(t->name) + " has no fields");
    return set(e, T.error());
  }

  const Type* check_index(Expr* e) {
    TypeTable& T = program_->types;
    Expr* base = e->operands[0];
    Expr* index = e->operands[1];
    const Type* t = check_expr(base);
    const Type* it = check_expr(index);
    if (t->is_error() || it->is_error()) return set(e, T.error());
    if (it != T.integer()) {
      error(codes::kTypeMismatch, index->span, "an index must be an `LtInt`, found " + q(it->name));
      return set(e, T.error());
    }
    const Type* element;
    int size;
    if (t->kind == TypeKind::Array) {
      element = t->element;
      size = t->size;
    } else if (t->is_vector()) {
      element = T.vector(t->base(), 1);
      size = t->size;
    } else if (t->is_matrix()) {
      element = T.vector(TypeKind::Float, t->size);
      size = t->size;
    } else {
      error(codes::kNotIndexable, base->span, "cannot index a value of type " + q(t->name));
      return set(e, T.error());
    }
    if (index->checked.has_value) {
      double i = index->checked.constant_value;
      if (i < 0 || i >= size) {
        error(codes::kIndexOutOfRange, index->span,
              "index " + std::to_string((long long)i) + " is out of range for " + q(t->name) + " (0.." + std::to_string(size - 1) + ")");
        return set(e, T.error());
      }
    }
    e->checked.is_lvalue = base->checked.is_lvalue;
    mark_constant(e, base->checked.is_constant && index->checked.is_constant);
    return set(e, element);
  }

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
  int current_function_ = -1;
  const Type* current_return_ = nullptr;
  int loop_depth_ = 0;
  bool parse_errors_ = false;  // lexing or parsing already failed
  std::vector<int> locals_;    // the current function's local variables
};

}  // namespace

std::unique_ptr<CheckedProgram> check(Module& module, const SourceFile& file, FileId id, const CompileOptions& options,
                                      DiagnosticList& diagnostics) {
  return Checker(module, file, id, options, diagnostics).run();
}

}  // namespace lightshop::compiler
