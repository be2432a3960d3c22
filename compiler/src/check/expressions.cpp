// Expressions: literals, names, operators, assignment, constructors, members, swizzles,
// indexing. Every expression gets a type; the error type is accepted silently everywhere.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {
namespace {

// An integer literal's value as C reads it (`0x` hexadecimal, a leading `0` octal, otherwise
// decimal), or nothing when a digit does not belong to that base or the value overflows.
std::optional<long long> int_literal_value(std::string_view text) {
  int base = 10;
  if (text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    base = 16;
    text.remove_prefix(2);
  } else if (text.size() > 1 && text[0] == '0') {
    base = 8;
  }
  long long v = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v, base);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

std::string Checker::describe_value(Expr* e) {
  if (!e->checked.type) return "a value";
  if (e->checked.is_constant) return "a constant " + q(e->checked.type->name);
  return "a value of type " + q(e->checked.type->name);
}

// Can a value of type `from` be used where `to` is expected (GLSL 4.x implicit conversions)?
bool Checker::convertible(const Type* from, const Type* to) const {
  if (from == to) return true;
  if (from->is_error() || to->is_error()) return true;
  if (from->base() == TypeKind::Int && to->base() == TypeKind::Float &&
      ((from->is_scalar() && to->is_scalar()) ||
       (from->is_vector() && to->is_vector() && from->size == to->size)))
    return true;
  return false;
}

// Converts `e` to `to` in place if allowed; otherwise reports a mismatch in `context`.
bool Checker::coerce(Expr* e, const Type* to, std::string_view context) {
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

// Records each expression's type in pre-order (a slot taken on entry, filled on exit), so the
// list comes out sorted by position for the tools without a sort.
const Type* Checker::check_expr(Expr* e) {
  if (e->checked.type) return e->checked.type;
  auto& types = program_->expression_types;
  size_t slot = types.size();
  types.push_back(ExpressionType{e->span, {}});
  const Type* t = check_expr_inner(e);
  if (!t->is_error()) types[slot].type = t->name;
  return t;
}

const Type* Checker::check_expr_inner(Expr* e) {
  TypeTable& T = program_->types;
  switch (e->kind) {
    case ExprKind::Error:
      return set(e, T.error());
    case ExprKind::IntLiteral: {
      std::optional<long long> v = int_literal_value(e->text);
      if (!v || *v > 2147483647LL) {
        error(codes::kIntegerTooLarge, e->span,
              "integer literal " + q(e->text) + " does not fit in 32 bits (`LtInt`)");
        return set(e, T.error());
      }
      set_value(e, double(*v));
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
    case ExprKind::Name:
      return check_name(e);
    case ExprKind::Unary:
      return check_unary(e);
    case ExprKind::Binary:
      return check_binary(e);
    case ExprKind::Assign:
      return check_assign(e);
    case ExprKind::Ternary:
      return check_ternary(e);
    case ExprKind::Call:
      return check_call(e);
    case ExprKind::Construct:
      return check_construct(e);
    case ExprKind::Member:
      return check_member(e);
    case ExprKind::Index:
      return check_index(e);
    case ExprKind::PostIncrement:
    case ExprKind::PreIncrement: {
      const Type* t = check_expr(e->operands[0]);
      if (t->is_error()) return set(e, t);
      if (!(t->base() == TypeKind::Int || t->base() == TypeKind::Float) ||
          !(t->is_scalar() || t->is_vector())) {
        error(codes::kInvalidOperands, e->span,
              q(e->text) + " needs a numeric variable, found " + q(t->name));
        return set(e, T.error());
      }
      require_lvalue(e->operands[0],
                     "cannot " + std::string(e->op == Op::Increment ? "increment" : "decrement"));
      return set(e, t);
    }
    case ExprKind::ArrayLength: {
      const Type* t = check_expr(e->operands[0]);
      if (t->is_error()) return set(e, t);
      if (t->kind == TypeKind::Array || t->is_vector() || t->is_matrix()) {
        set_value(e, t->kind == TypeKind::Array ? t->size : t->size);
        return set(e, T.integer());
      }
      error(codes::kUnknownField, e->name_span,
            q(t->name) + " has no `length()`; only arrays, vectors and matrices do");
      return set(e, T.error());
    }
  }
  return set(e, T.error());
}

const Type* Checker::check_name(Expr* e) {
  TypeTable& T = program_->types;
  int s = lookup(e->text);
  if (s < 0) {
    auto fn = functions_.find(std::string(e->text));
    if (fn != functions_.end() || program_->library.has_function(e->text)) {
      error(codes::kUnknownName, e->span, q(e->text) + " is a function; call it with `(...)`");
      return set(e, T.error());
    }
    Diagnostic* d = error(codes::kUnknownName, e->span, "unknown name " + q(e->text));
    if (suggestions_left_ <= 0) return set(e, T.error());
    --suggestions_left_;
    std::string m = closest_match(e->text, visible_names());
    if (!m.empty())
      suggest(d, e->span, m);
    else if (!options_.scene)
      help(d,
           "names of cameras and light fields come from a scene, and this program was checked without one: a "
           "scene is given by `--scene SCENE.toml`, else named on the shader's first line (`// lightshop: "
           "scene=PATH`), else found as `scene.toml` beside the shader");
    return set(e, T.error());
  }
  SymbolInfo& info = sym(s);
  info.used = true;
  info.named = true;
  e->checked.symbol = s;
  reference(e->span, s);
  if (info.has_value)
    set_value(e, info.value);
  else
    e->checked.is_constant = info.kind == SymbolKind::Constant && info.constant_expression;
  e->checked.is_lvalue = !info.read_only;
  return set(e, info.type);
}

bool Checker::require_lvalue(Expr* e, const std::string& action) {
  if (!e->checked.type || e->checked.type->is_error()) return false;
  // Find the root variable to name it in the message.
  Expr* root = e;
  while (root->kind == ExprKind::Member || root->kind == ExprKind::Index) root = root->operands[0];
  if (e->checked.is_lvalue) return true;
  if (root->kind == ExprKind::Name && root->checked.symbol >= 0) {
    const SymbolInfo& s = sym(root->checked.symbol);
    std::string what = s.kind == SymbolKind::Uniform           ? "the uniform "
                       : s.kind == SymbolKind::Constant        ? "the constant "
                       : s.kind == SymbolKind::BuiltinConstant ? "the library constant "
                       : (s.kind == SymbolKind::SceneCamera || s.kind == SymbolKind::SceneLightField)
                           ? "the scene object "
                       : s.kind == SymbolKind::Parameter ? "the `const` parameter "
                                                         : "";
    if (e->kind == ExprKind::Member && e->checked.swizzle && root->checked.is_lvalue) {
      error(codes::kNotAssignable, e->name_span,
            action + " the swizzle " + q(e->text) + ": it repeats a component");
      return false;
    }
    Diagnostic* d =
        error(codes::kNotAssignable, e->span, action + " " + what + q(s.name) + ": it is read-only");
    if (s.kind == SymbolKind::Uniform)
      help(d, "uniforms are set from the scene or `--set`; copy it into a local variable to change it");
    else if (s.declared_at.end > 0 && s.kind != SymbolKind::SceneCamera &&
             s.kind != SymbolKind::SceneLightField)
      note(d, s.declared_at, "declared here");
    return false;
  }
  error(codes::kNotAssignable, e->span, action + " this expression: it is not a variable");
  return false;
}

const Type* Checker::check_unary(Expr* e) {
  TypeTable& T = program_->types;
  Expr* x = e->operands[0];
  const Type* t = check_expr(x);
  if (t->is_error()) return set(e, t);
  const Op op = e->op;
  bool ok = false;
  switch (op) {
    case Op::Negate:
    case Op::UnaryPlus:
      ok = (t->base() == TypeKind::Int || t->base() == TypeKind::Float) &&
           (t->is_scalar() || t->is_vector() || t->is_matrix());
      break;
    case Op::LogicalNot:
      ok = t == T.boolean();
      break;
    case Op::BitNot:
      ok = t->base() == TypeKind::Int && (t->is_scalar() || t->is_vector());
      break;
    default:
      break;
  }
  if (!ok) {
    error(codes::kInvalidOperands, e->span,
          "unary " + q(operator_spelling(op)) + " cannot be applied to " + q(t->name));
    return set(e, T.error());
  }
  if (x->checked.has_value) {
    set_value(e, fold_unary(op, x->checked.constant_value));
  } else {
    mark_constant(e, x->checked.is_constant);
  }
  return set(e, t);
}

// The type of `a op b` with GLSL's rules, after int→float promotion. Records the conversions
// on the operands. nullptr when the operator does not apply.
const Type* Checker::binary_result(Op op, Expr* a, Expr* b, bool for_compound) {
  TypeTable& T = program_->types;
  const Type* ta = a->checked.type;
  const Type* tb = b->checked.type;
  auto numeric = [](const Type* t) {
    return (t->base() == TypeKind::Int || t->base() == TypeKind::Float) &&
           (t->is_scalar() || t->is_vector() || t->is_matrix());
  };
  const OpClass op_kind = op_class(op);
  if (op_kind == OpClass::Logical) return ta == T.boolean() && tb == T.boolean() ? T.boolean() : nullptr;
  if (op_kind == OpClass::Equality) {
    if (ta == tb) return ta->kind == TypeKind::Void ? nullptr : T.boolean();
    if (numeric(ta) && numeric(tb) && !ta->is_matrix() && !tb->is_matrix()) {
      // Promote the base, then broadcast a scalar against a vector (docs/language.md; the paper writes `dir
      // != 0`).
      TypeKind base =
          (ta->base() == TypeKind::Float || tb->base() == TypeKind::Float) ? TypeKind::Float : TypeKind::Int;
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
  if (op_kind == OpClass::Bitwise || op_kind == OpClass::Shift || op_kind == OpClass::Remainder) {
    if (ta->base() != TypeKind::Int || tb->base() != TypeKind::Int || ta->is_matrix() || tb->is_matrix())
      return nullptr;
    if (!(ta->is_scalar() || ta->is_vector()) || !(tb->is_scalar() || tb->is_vector())) return nullptr;
    if (op_kind == OpClass::Shift) return (tb->is_scalar() || tb == ta) ? ta : nullptr;
    if (ta == tb) return ta;
    if (ta->is_vector() && tb->is_scalar()) return ta;
    if (tb->is_vector() && ta->is_scalar() && !for_compound) return tb;
    return nullptr;
  }
  if (!numeric(ta) || !numeric(tb)) return nullptr;
  const bool relational = op_kind == OpClass::Relational;
  TypeKind base =
      (ta->base() == TypeKind::Float || tb->base() == TypeKind::Float) ? TypeKind::Float : TypeKind::Int;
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
    if (pa->is_matrix() && op == Op::Multiply) return commit(pa);  // matrix product
    return commit(pa);
  }
  if (pa->is_scalar() && (pb->is_vector() || pb->is_matrix())) return for_compound ? nullptr : commit(pb);
  if (pb->is_scalar() && (pa->is_vector() || pa->is_matrix())) return commit(pa);
  if (op == Op::Multiply && pa->is_matrix() && pb->is_vector() && pb->size == pa->size)
    return for_compound ? nullptr : commit(pb);
  if (op == Op::Multiply && pa->is_vector() && pb->is_matrix() && pa->size == pb->size) return commit(pa);
  return nullptr;
}

const Type* Checker::check_binary(Expr* e) {
  TypeTable& T = program_->types;
  Expr* a = e->operands[0];
  Expr* b = e->operands[1];
  const Type* ta = check_expr(a);
  const Type* tb = check_expr(b);
  if (ta->is_error() || tb->is_error()) return set(e, T.error());
  const Type* r = binary_result(e->op, a, b);
  if (!r) {
    Diagnostic* d =
        error(codes::kInvalidOperands, e->name_span,
              "operator " + q(e->text) + " cannot be applied to " + q(ta->name) + " and " + q(tb->name));
    if ((e->op == Op::LogicalAnd || e->op == Op::LogicalOr) && (ta->is_vector() || tb->is_vector()))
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
    std::optional<double> v = fold_binary(e->op, x, y, ints);
    if (v)
      set_value(e, *v);
    else
      mark_constant(e, constant);
  } else {
    mark_constant(e, constant);
  }
  if (divides_integers(e->op, r) && !e->checked.has_value) program_->divides_integers = true;
  return set(e, r);
}

const Type* Checker::check_assign(Expr* e) {
  TypeTable& T = program_->types;
  Expr* lhs = e->operands[0];
  Expr* rhs = e->operands[1];
  const Type* tl = check_expr(lhs);
  const Type* tr = check_expr(rhs);
  if (tl->is_error() || tr->is_error()) return set(e, tl->is_error() ? tl : tr);
  if (!require_lvalue(lhs, "cannot assign to")) return set(e, T.error());
  if (e->op == Op::None) {
    coerce(rhs, tl, "cannot assign this value to " + describe_target(lhs));
    return set(e, tl);
  }
  const Type* r = binary_result(e->op, lhs, rhs, /*for_compound=*/true);
  lhs->checked.converted_to = nullptr;  // the target itself is never converted
  if (!r || r != tl) {
    error(codes::kInvalidOperands, e->name_span,
          "operator " + q(e->text) + " cannot be applied to " + q(tl->name) + " and " + q(tr->name));
    return set(e, T.error());
  }
  if (divides_integers(e->op, tl)) program_->divides_integers = true;
  return set(e, tl);
}

std::string Checker::describe_target(Expr* lhs) {
  if (lhs->kind == ExprKind::Name) return q(lhs->text) + " (" + q(lhs->checked.type->name) + ")";
  return "a " + q(lhs->checked.type->name);
}

const Type* Checker::check_ternary(Expr* e) {
  TypeTable& T = program_->types;
  check_condition(e->operands[0], "`?:`");
  const Type* a = check_expr(e->operands[1]);
  const Type* b = check_expr(e->operands[2]);
  if (a->is_error() || b->is_error()) return set(e, T.error());
  const Type* r = nullptr;
  if (a == b)
    r = a;
  else if (convertible(a, b)) {
    e->operands[1]->checked.converted_to = b;
    r = b;
  } else if (convertible(b, a)) {
    e->operands[2]->checked.converted_to = a;
    r = a;
  }
  if (!r || r->kind == TypeKind::Void) {
    error(codes::kTypeMismatch, e->span,
          "the branches of `?:` have different types: " + q(a->name) + " and " + q(b->name));
    return set(e, T.error());
  }
  mark_constant(e, e->operands[0]->checked.is_constant && e->operands[1]->checked.is_constant &&
                       e->operands[2]->checked.is_constant);
  return set(e, r);
}

// ---- constructors
const Type* Checker::check_construct(Expr* e) {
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
    if (e->operands.size() != 2)
      return fail("`LtRay(pos, dir)` takes 2 arguments (two `LtVec3`), found " +
                  std::to_string(e->operands.size()));
    for (Expr* a : e->operands) coerce(a, v3, "`LtRay` components are `LtVec3`");
    mark_constant(e, false);
    return set(e, t);
  }
  if (t->kind == TypeKind::Struct) {
    if (e->operands.size() != t->fields.size()) {
      std::string fields;
      for (size_t i = 0; i < t->fields.size(); ++i)
        fields += (i ? ", `" : "`") + t->fields[i].type->name + " " + t->fields[i].name + "`";
      Diagnostic* d = error(codes::kInvalidConstructor, e->span,
                            q(name) + " takes " + count_of(t->fields.size(), "argument") +
                                ", one per field, found " + std::to_string(e->operands.size()));
      help(d, "its fields are " + fields);
      return set(e, T.error());
    }
    for (size_t i = 0; i < e->operands.size(); ++i)
      coerce(e->operands[i], t->fields[i].type, "field " + q(t->fields[i].name) + " of " + q(name));
    mark_constant(e, constant);
    return set(e, t);
  }
  if (t->kind == TypeKind::Array) {
    if (int(e->operands.size()) != t->size)
      return fail(q(t->name) + " needs " + std::to_string(t->size) + " elements, found " +
                  std::to_string(e->operands.size()));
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
      if (e->operands[0]->checked.has_value && t->is_scalar())
        set_value(e, convert_value(e->operands[0]->checked.constant_value, t));
      else
        mark_constant(e, constant);
      return set(e, t);
    }
    if (t->is_matrix() && at->is_matrix()) {
      mark_constant(e, constant);
      return set(e, t);
    }
    if (t->is_matrix() && !at->is_matrix()) {
      if (at->components() != needed)
        return fail(q(name) + " needs " + std::to_string(needed) + " components, found " +
                    std::to_string(at->components()));
    } else if (at->components() < needed) {
      return fail(q(name) + " needs " + std::to_string(needed) + " components, found " +
                  std::to_string(at->components()));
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
    if (total >= needed)
      return fail("too many arguments for " + q(name) + ": it has " + std::to_string(needed) + " components");
    total += at->components();
  }
  if (total < needed)
    return fail(q(name) + " needs " + std::to_string(needed) + " components, found " + std::to_string(total));
  if (total > needed && t->is_scalar()) return fail("too many arguments for " + q(name));
  mark_constant(e, constant);
  return set(e, t);
}

// ---- members, swizzles, indexing
const Type* Checker::check_member(Expr* e) {
  TypeTable& T = program_->types;
  Expr* base = e->operands[0];
  const Type* t = check_expr(base);
  if (t->is_error()) return set(e, t);
  std::string_view field = e->text;
  if (t->kind == TypeKind::Ray) {
    if (std::find(ray_members().begin(), ray_members().end(), field) != ray_members().end()) {
      e->checked.is_lvalue = base->checked.is_lvalue;
      mark_constant(e, false);
      return set(e, T.vector(TypeKind::Float, 3));
    }
    Diagnostic* d = error(codes::kUnknownField, e->name_span, "`LtRay` has no field " + q(field));
    std::string m = closest_match(field, ray_members());
    if (m.empty())
      help(d, "its fields are `pos` and `dir` (both `LtVec3`)");
    else
      suggest(d, e->name_span, m);
    return set(e, T.error());
  }
  if (t->is_vector() || t->is_scalar()) {
    const std::vector<std::string>& sets = swizzle_sets();
    int size = t->is_scalar() ? 1 : t->size;
    int which = -1;
    bool repeats = false;
    bool ok = field.size() >= 1 && field.size() <= 4;
    unsigned seen = 0;
    for (size_t i = 0; ok && i < field.size(); ++i) {
      int found = -1, in_set = -1;
      for (int s = 0; s < int(sets.size()) && found < 0; ++s) {
        size_t p = sets[size_t(s)].find(field[i]);
        if (p != std::string::npos) {
          found = int(p);
          in_set = s;
        }
      }
      if (found < 0 || found >= size)
        ok = false;
      else if (which >= 0 && in_set != which)
        ok = false;
      else {
        which = in_set;
        if (seen & (1u << found)) repeats = true;
        seen |= 1u << found;
      }
    }
    if (!ok) {
      Diagnostic* d =
          error(codes::kUnknownField, e->name_span, q(t->name) + " has no field or swizzle " + q(field));
      help(d, size == 1 ? "a scalar has only `.x`"
                        : "swizzles use up to four of `" + sets[0].substr(0, size_t(size)) +
                              "` (or `rgba`, `stpq`), not mixed");
      return set(e, T.error());
    }
    e->checked.swizzle = true;
    e->checked.is_lvalue = base->checked.is_lvalue && !repeats;
    mark_constant(e, base->checked.is_constant);
    if (field.size() == 1 && base->checked.has_value) set_value(e, base->checked.constant_value);
    return set(e, T.vector(t->base(), int(field.size())));
  }
  if (t->kind == TypeKind::Struct) {
    int index = t->field_index(field);
    if (index < 0) {
      Diagnostic* d = error(codes::kUnknownField, e->name_span, q(t->name) + " has no field " + q(field));
      std::vector<std::string> names;
      for (const StructField& f : t->fields) names.push_back(f.name);
      std::string m = closest_match(field, names);
      if (!m.empty())
        suggest(d, e->name_span, m);
      else {
        std::string list;
        for (size_t i = 0; i < names.size(); ++i) list += (i ? ", `" : "`") + names[i] + "`";
        help(d, "its fields are " + list);
      }
      return set(e, T.error());
    }
    e->checked.field = index;
    e->checked.is_lvalue = base->checked.is_lvalue;
    mark_constant(e, base->checked.is_constant);
    return set(e, t->fields[size_t(index)].type);
  }
  error(codes::kUnknownField, e->name_span, q(t->name) + " has no fields");
  return set(e, T.error());
}

const Type* Checker::check_index(Expr* e) {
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
            "index " + std::to_string((long long)i) + " is out of range for " + q(t->name) + " (0.." +
                std::to_string(size - 1) + ")");
      return set(e, T.error());
    }
  }
  e->checked.is_lvalue = base->checked.is_lvalue;
  mark_constant(e, base->checked.is_constant && index->checked.is_constant);
  return set(e, element);
}

}  // namespace lightshop::compiler
