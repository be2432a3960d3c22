// Declarations: scopes and lookup, type syntax, function signatures and bodies, variables.
#include <string>

#include "../diagnostic_codes.h"
#include "../front_end_limits.h"
#include "checker_impl.h"
#include "metadata.h"

namespace lightshop::compiler {

int Checker::lookup(std::string_view name) const {
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
    auto found = it->find(name);
    if (found != it->end()) return found->second;
  }
  return -1;
}

// Declares in the innermost scope; reports a redeclaration in the same scope.
bool Checker::declare(std::string_view name, int symbol, Span at) {
  Scope& scope = scopes_.back();
  auto found = scope.find(name);
  if (found != scope.end()) {
    const SymbolInfo& previous = sym(found->second);
    if (previous.kind == SymbolKind::SceneCamera || previous.kind == SymbolKind::SceneLightField ||
        previous.kind == SymbolKind::BuiltinConstant) {
      Diagnostic* d =
          error(codes::kRedeclared, at,
                q(name) + " is already the name of " +
                    (previous.kind == SymbolKind::BuiltinConstant ? std::string("a library constant")
                                                                  : std::string("an object in the scene")));
      if (previous.kind != SymbolKind::BuiltinConstant && options_.scene) {
        const SceneObject* o = options_.scene->find(std::string(name));
        if (o && o->declared_at) note(d, *o->declared_at, "the scene declares it here");
      }
    } else {
      if (redeclared_code(previous.declared_at, at) == codes::kDefinedInTwoFiles) {
        Diagnostic* d = error(codes::kDefinedInTwoFiles, at,
                              q(name) + " is already declared in another file of the program");
        note(d, previous.declared_at, "declared here");
        help(d, "rename one of them: the files of a program share one set of names");
        return false;
      }
      Diagnostic* d = error(codes::kRedeclared, at, q(name) + " is already declared in this scope");
      note(d, previous.declared_at, "previous declaration here");
    }
    return false;
  }
  scope.emplace(std::string(name), symbol);
  return true;
}

std::vector<std::string> Checker::visible_names() const {
  std::vector<std::string> names;
  for (const Scope& s : scopes_)
    for (const auto& [n, i] : s)
      if (program_->symbols[size_t(i)].kind != SymbolKind::Function) names.push_back(n);
  return names;
}

// ---------------------------------------------------------------- types
// `LtColor` where the program wrote it, the type's own name otherwise.
std::string Checker::spelling(const Type* t, std::string_view written) {
  if (!t) return "";
  if (written != "LtColor") return t->name;
  if (t->kind == TypeKind::Array) return "LtColor[" + std::to_string(t->size) + "]";
  return t->is_vector() && t->size == 4 && t->base() == TypeKind::Float ? "LtColor" : t->name;
}

const Type* Checker::unsupported_type(std::string_view n) const {
  for (const std::string& u : unsupported_type_names())
    if (n == u) return program_->types.error();
  return nullptr;
}

// Resolves a type; `declarator_array` adds an array dimension from the declarator.
const Type* Checker::resolve_type(const TypeSyntax& syntax, bool declarator_array, Expr* declarator_size,
                                  bool allow_void) {
  TypeTable& T = program_->types;
  if (syntax.name.empty()) return T.error();
  const Type* t = T.by_name(syntax.name);
  if (!t && refused_structs_.count(syntax.name)) return T.error();  // reported at the struct
  if (!t) {
    if (unsupported_type(syntax.name)) {
      Diagnostic* d = error(codes::kUnknownType, syntax.span,
                            "the GLSL type " + q(syntax.name) + " is not part of LightShop");
      help(d,
           "LightShop has LtBool, LtInt, LtFloat, LtVec2-4, LtIVec2-4, LtBVec2-4, LtMat3, LtMat4, LtColor "
           "and LtRay");
      return T.error();
    }
    Span s{syntax.span.file, syntax.span.begin, syntax.span.begin + uint32_t(syntax.name.size())};
    Diagnostic* d = error(codes::kUnknownType, s, "unknown type " + q(syntax.name));
    std::string m = closest_match(syntax.name, type_names());
    if (!m.empty()) suggest(d, s, m);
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

const Type* Checker::array_of(const Type* element, Expr* size, Span at) {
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
    error(codes::kInvalidArraySize, size->span,
          "an array size must be a constant `LtInt`, found " + describe_value(size));
    return T.error();
  }
  double n = size->checked.constant_value;
  if (n < 1 || n > double(limits::kMaxArraySize)) {
    error(codes::kInvalidArraySize, size->span,
          "array size " + std::to_string((long long)n) + " is outside 1.." +
              std::to_string(limits::kMaxArraySize));
    return T.error();
  }
  return T.array(element, int(n));
}

// ---------------------------------------------------------------- functions
void Checker::collect_function(FunctionDecl& f) {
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
    if (std::string problem = user_name_problem(f.name); !problem.empty() && !has_non_ascii(f.name)) {
      error(codes::kReservedName, f.name_span, problem + "; rename " + q(f.name));
    } else if (program_->library.has_function(f.name)) {
      Diagnostic* d = error(codes::kReservedName, f.name_span,
                            q(f.name) + " is a library function and cannot be redefined");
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
        bool two_files = redeclared_code(prev.declared_at, f.name_span) == codes::kDefinedInTwoFiles;
        Diagnostic* d = error(redeclared_code(prev.declared_at, f.name_span), f.name_span,
                              "function " + q(f.name) + " is already defined with these parameters" +
                                  (two_files ? " in another file of the program" : ""));
        note(d, prev.declared_at, two_files ? "defined here" : "previous definition here");
        f.symbol = -1;
        return;
      }
      if (prev.type != s.type && !prev.type->is_error() && !s.type->is_error()) {
        Diagnostic* d = error(codes::kRedeclared, f.name_span,
                              "function " + q(f.name) + " was declared with another return type");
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
    int index = add_symbol(std::move(s));
    f.symbol = index;
    functions_.emplace(std::string(f.name), index);
    reference(f.name_span, index, true);
  }
}

void Checker::check_function(FunctionDecl& f) {
  if (f.symbol < 0) return;
  if (!f.body) return;
  SymbolInfo& fs = sym(f.symbol);
  if (fs.decl != &f) return;  // a prototype
  FunctionFacts* facts = facts_ ? &facts_->back() : nullptr;
  size_t diagnostics_before = diagnostics_.all().size();
  if (facts) {
    facts->checked = true;
    facts->body = f.body->span;
    facts->symbol = f.symbol;
    facts->first_local = uint32_t(program_->symbols.size());
  }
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
    int index = add_symbol(std::move(s));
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
    Diagnostic* d = error(codes::kMissingReturn, Span{f.body->span.file, end, end + 1},
                          "function " + q(f.name) + " can reach its end without returning a value");
    note(d, f.name_span, "declared to return " + q(fs.type->name) + " here");
  }
  collect_evaluation_order(f);
  if (facts) {
    facts->diagnostics.assign(diagnostics_.all().begin() + std::ptrdiff_t(diagnostics_before),
                              diagnostics_.all().end());
    if (auto calls = calls_.find(f.symbol); calls != calls_.end()) facts->calls = calls->second;
  }
  warn_unused_locals(f.symbol);
  if (facts) facts->local_count = uint32_t(program_->symbols.size()) - facts->first_local;
  current_function_ = -1;
}

// Warnings only when there are no errors: an error often makes a variable look unused.
// The warnings are kept in the body's facts either way (analyze_edit shows them when a later edit
// removes the errors before them).
void Checker::warn_unused_locals(int function) {
  std::vector<int> locals;
  locals.swap(locals_);
  if (diagnostics_.has_errors() && !facts_) return;
  std::vector<Diagnostic> unused;
  for (int index : locals) {
    const SymbolInfo& s = sym(index);
    if (s.function == function && s.kind == SymbolKind::Variable && !s.used && !s.name.empty() &&
        s.name[0] != '_')
      unused.push_back(Diagnostic{Severity::Warning,
                                  std::string(codes::kUnusedVariable),
                                  s.declared_at,
                                  "variable " + q(s.name) + " is never used",
                                  {}});
  }
  if (!diagnostics_.has_errors())
    for (const Diagnostic& d : unused) diagnostics_.add(d);
  if (facts_) facts_->back().unused = std::move(unused);
}

// ---------------------------------------------------------------- globals
void Checker::check_name_allowed(std::string_view name, Span at) {
  // A non-ASCII character in a name was reported where it is, by the lexer.
  if (std::string problem = user_name_problem(name); !problem.empty() && !has_non_ascii(name))
    error(codes::kReservedName, at, problem + "; rename " + q(name));
}

// ---------------------------------------------------------------- structs
// A struct's fields are resolved in order; it is a type from its declaration on, and a field may
// name only the structs declared above it (GLSL's rule), so no struct can hold itself through
// another.
void Checker::check_struct(StructDecl& sd) {
  TypeTable& T = program_->types;
  if (sd.name.empty()) return;
  const std::string name(sd.name);
  if (sd.malformed) {  // the parser said what is wrong; its uses say nothing more
    if (!T.by_name(sd.name)) refused_structs_.insert(name);
    return;
  }
  bool refused = false;
  check_name_allowed(sd.name, sd.name_span);
  if (const Type* existing = T.by_name(sd.name); existing || refused_structs_.count(sd.name)) {
    const StructDecl* first = nullptr;
    for (const StructDecl& other : module_.structs) {
      if (&other == &sd) break;
      if (other.name == sd.name && !first) first = &other;
    }
    std::string_view code = first ? redeclared_code(first->name_span, sd.name_span) : codes::kRedeclared;
    Diagnostic* d = error(code, sd.name_span,
                          q(sd.name) + " is already the name of a type" +
                              (code == codes::kDefinedInTwoFiles ? " in another file of the program" : ""));
    if (first) note(d, first->name_span, "previous declaration here");
    return;
  }
  if (int previous = lookup(sd.name); previous >= 0 || functions_.count(name)) {
    Diagnostic* d =
        error(previous >= 0 ? redeclared_code(sym(previous).declared_at, sd.name_span) : codes::kRedeclared,
              sd.name_span, q(sd.name) + " is already declared in this scope");
    if (previous >= 0) note(d, sym(previous).declared_at, "previous declaration here");
    refused = true;
  }
  if (sd.fields.empty()) {
    error(codes::kInvalidStruct, sd.name_span,
          "the struct " + q(sd.name) + " has no fields; give it at least one");
    refused = true;
  } else if (sd.fields.size() > limits::kMaxStructFields) {
    error(codes::kInvalidStruct, sd.name_span,
          "the struct " + q(sd.name) + " has " + count_of(sd.fields.size(), "field") + "; the limit is " +
              std::to_string(limits::kMaxStructFields));
    refused = true;
  }
  std::vector<StructField> fields;
  int depth = 1;
  for (size_t i = 0; i < sd.fields.size() && !refused; ++i) {
    FieldDecl& f = sd.fields[i];
    if (f.type.name == sd.name) {
      Diagnostic* d = error(codes::kInvalidStruct, f.type.span,
                            "the struct " + q(sd.name) + " cannot hold itself (its size would be infinite)");
      help(d, "an array of the struct, or a second struct, held where it is used, may be what is meant");
      refused = true;
      break;
    }
    const Type* t = resolve_type(f.type, f.is_array, f.array_size);
    check_name_allowed(f.name, f.name_span);
    for (size_t j = 0; j < i; ++j) {
      if (sd.fields[j].name != f.name) continue;
      Diagnostic* d = error(codes::kRedeclared, f.name_span,
                            "the struct " + q(sd.name) + " already has a field " + q(f.name));
      note(d, sd.fields[j].name_span, "previous declaration here");
      refused = true;
    }
    if (t->is_error()) {
      refused = true;
      continue;
    }
    const Type* inner = t->kind == TypeKind::Array ? t->element : t;
    if (inner->kind == TypeKind::Struct) depth = std::max(depth, inner->size + 1);
    fields.push_back(StructField{std::string(f.name), t});
  }
  if (!refused && depth > limits::kMaxStructDepth) {
    error(codes::kInvalidStruct, sd.name_span,
          "the struct " + q(sd.name) + " nests structs " + std::to_string(depth) + " deep; the limit is " +
              std::to_string(limits::kMaxStructDepth));
    refused = true;
  }
  if (refused) {
    refused_structs_.insert(name);
    return;
  }
  // `lss_` + the name in GLSL: the namer gives no user symbol a name starting with `ls`, so a
  // struct can share its name with nothing there.
  Type* st = T.declare_struct(name, "lss_" + name);
  st->fields = std::move(fields);
  st->size = depth;
  sd.type = st;
}

void Checker::check_global(GlobalDecl& g) {
  Stmt* decl = g.declaration;
  if (!decl || decl->kind != StmtKind::Declaration) return;
  SymbolKind kind = g.kind == GlobalKind::Uniform    ? SymbolKind::Uniform
                    : g.kind == GlobalKind::Constant ? SymbolKind::Constant
                                                     : SymbolKind::Variable;
  check_declaration(decl, kind, /*global=*/true);
}

void Checker::check_declaration(Stmt* decl, SymbolKind kind, bool global) {
  TypeTable& T = program_->types;
  const Type* base = resolve_type(decl->type);
  for (Declarator& d : decl->declarators) {
    const Type* t = base;
    if (d.is_array) t = base->is_error() ? base : array_of(base, d.array_size, d.name_span);
    if (d.init) {
      const Type* it = check_expr(d.init);
      coerce(d.init, t, "cannot initialise " + q(d.name) + " with this value");
      if (global && !d.init->checked.is_constant && !it->is_error()) {
        Diagnostic* diag =
            error(codes::kNotConstant, d.init->span,
                  std::string(kind == SymbolKind::Uniform ? "a uniform's default" : "a global initialiser") +
                      " must be a constant expression");
        help(diag, "compute it inside `main` instead, or make the inputs `const`");
      }
    } else if (kind == SymbolKind::Constant || decl->is_const) {
      error(codes::kNotConstant, d.name_span, "the constant " + q(d.name) + " needs a value: write `= ...`");
    }
    if (kind == SymbolKind::Uniform && !t->is_error() &&
        !(t->is_scalar() || t->is_vector() || t->is_matrix())) {
      error(codes::kInvalidUniform, decl->type.span,
            "a uniform must be a scalar, vector or matrix (it is set from the scene or the command line), "
            "not " +
                q(t->name));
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
    s.constant_expression = s.kind == SymbolKind::Constant && d.init && d.init->checked.is_constant;
    if (s.kind == SymbolKind::Constant && d.init && d.init->checked.has_value && t->is_scalar()) {
      s.has_value = true;
      s.value = convert_value(d.init->checked.constant_value, t);
    }
    if (s.kind == SymbolKind::Uniform && d.init) s.default_value = constant_components(d.init, t);
    if (s.kind == SymbolKind::Uniform && d.metadata && !t->is_error())
      s.metadata = check_metadata(*d.metadata, *t, d.name, s.default_value, diagnostics_);
    if (s.kind == SymbolKind::Uniform)
      s.is_color = !t->is_error() && is_color_uniform(*t, s.type_spelling, s.metadata);
    s.scope = global ? Span{d.name_span.file, 0,
                            d.name_span.file == id_ ? uint32_t(file_.text().size()) : UINT32_MAX}
                     : Span{d.name_span.file, d.name_span.begin, scope_end()};
    check_name_allowed(d.name, d.name_span);
    int index = add_symbol(std::move(s));
    if (!global) locals_.push_back(index);
    d.symbol = index;
    declare(d.name, index, d.name_span);
    reference(d.name_span, index, true);
    if (global) program_->global_order.push_back(index);
    (void)T;
  }
}

}  // namespace lightshop::compiler
