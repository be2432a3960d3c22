// Writing expressions: the parenthesisation rule, explicit conversions, literals and calls.
#include "writer_impl.h"

namespace lightshop::compiler {

std::string Writer::float_literal(std::string_view text) {
  std::string t(text);
  if (!t.empty() && (t.back() == 'f' || t.back() == 'F')) t.pop_back();
  if (t.find_first_of(".eE") == std::string::npos) t += ".0";
  return t;
}

std::string Writer::number(double v, const Type* t) {
  if (t->kind == TypeKind::Bool) return v != 0 ? "true" : "false";
  if (t->kind == TypeKind::Int) return std::to_string((long long)v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

bool Writer::is_operator(const Expr* e) {
  return e->kind == ExprKind::Binary || e->kind == ExprKind::Ternary || e->kind == ExprKind::Assign;
}

// An operand: parenthesised when it is itself an operator expression (see the rule above).
std::string Writer::operand(const Expr* e) {
  std::string s = expr(e);
  if (is_operator(e) && !e->checked.converted_to) return "(" + s + ")";
  return s;
}

std::string Writer::expr(const Expr* e) {
  const Type* to = e->checked.converted_to;
  // A converted constant scalar is written as a literal of the target type: `1.0`, not `float(1)`.
  if (to && to->is_scalar() && e->checked.has_value && e->checked.type && e->checked.type->is_scalar())
    return number(e->checked.constant_value, to);
  std::string s = raw_expr(e);
  if (to && to != e->checked.type) s = to->glsl + "(" + s + ")";
  return s;
}

std::string Writer::args(const ExprList& operands, size_t from) {
  std::string s;
  for (size_t i = from; i < operands.size(); ++i) s += (i > from ? ", " : "") + expr(operands[i]);
  return s;
}

// The arguments of a `widen` built-in (library.def): a scalar where the overload takes one is
// written as a vector of the result's type, `max(v, vec2(x))` for `max(v, x)`. GLSL defines the
// two forms alike; llvmpipe crashed compiling some programs in the scalar form
// (docs/debugging.md, "When the driver crashes").
std::string Writer::widened_args(const ExprList& operands, const BuiltinOverload& o) {
  std::string s;
  for (size_t i = 0; i < operands.size(); ++i) {
    const std::string a = expr(operands[i]);
    s += (i > 0 ? ", " : "") + (o.params[i].type->is_scalar() ? o.result->glsl + "(" + a + ")" : a);
  }
  return s;
}

std::string Writer::raw_expr(const Expr* e) {
  switch (e->kind) {
    case ExprKind::Error:
      return "0";
    case ExprKind::IntLiteral:
      return std::to_string((long long)e->checked.constant_value);
    case ExprKind::FloatLiteral:
      return float_literal(e->text);
    case ExprKind::BoolLiteral:
      return std::string(e->text);
    case ExprKind::Name: {
      const SymbolInfo& s = program_.symbols[size_t(e->checked.symbol)];
      if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
          s.kind == SymbolKind::SceneLightField)
        return number(s.value, s.type);
      return names_[e->checked.symbol];
    }
    case ExprKind::Unary:
      return std::string(operator_spelling(e->op)) + operand_unary(e->operands[0]);
    case ExprKind::Binary:
      if (divides_integers(e->op, e->checked.type)) {
        // Folded by the checker with the same rule when constant; a literal keeps constant
        // initialisers constant expressions in GLSL.
        if (e->checked.has_value) return number(e->checked.constant_value, e->checked.type);
        return integer_division(e->op == Op::Divide ? "ls_div" : "ls_mod", e);
      }
      return operand(e->operands[0]) + " " + std::string(operator_spelling(e->op)) + " " +
             operand(e->operands[1]);
    case ExprKind::Assign:
      if (divides_integers(e->op, e->checked.type))
        return integer_division(e->op == Op::Divide ? "ls_div_assign" : "ls_mod_assign", e);
      return expr(e->operands[0]) + " " +
             (e->op == Op::None ? "=" : std::string(operator_spelling(e->op)) + "=") + " " +
             operand(e->operands[1]);
    case ExprKind::Ternary:
      return operand(e->operands[0]) + " ? " + operand(e->operands[1]) + " : " + operand(e->operands[2]);
    case ExprKind::PreIncrement:
      return std::string(operator_spelling(e->op)) + operand_unary(e->operands[0]);
    case ExprKind::PostIncrement:
      return operand_unary(e->operands[0]) + std::string(operator_spelling(e->op));
    case ExprKind::ArrayLength:
      return std::to_string((long long)e->checked.constant_value);
    case ExprKind::Index:
      return operand_unary(e->operands[0]) + "[" + expr(e->operands[1]) + "]";
    case ExprKind::Member: {
      const Expr* base = e->operands[0];
      if (base->checked.type && base->checked.type->is_scalar()) {
        // GLSL before 4.20 has no scalar swizzles: `s.x` is `s`, `s.xx` is `vec2(s)`.
        std::string b = expr(base);
        if (e->text.size() == 1) return b;
        return e->checked.type->glsl + "(" + b + ")";
      }
      if (base->checked.type && base->checked.type->kind == TypeKind::Struct)
        return operand_unary(base) + "." + glsl_field_name(e->text);
      return operand_unary(base) + "." + std::string(e->text);
    }
    case ExprKind::Construct: {
      const Type* t = e->checked.type;
      std::string name =
          t->kind == TypeKind::Array ? t->element->glsl + "[" + std::to_string(t->size) + "]" : t->glsl;
      return name + "(" + args(e->operands) + ")";
    }
    case ExprKind::Call:
      return call(e);
  }
  return "0";
}

// An integer `/` or `%` (or `/=`, `%=`) through kIntegerDivisionGlsl, whose functions take two
// operands of the result's type: a scalar operand of a vector division is widened.
std::string Writer::integer_division(std::string_view function, const Expr* e) {
  const Type* t = e->checked.type;
  auto widened = [&](const Expr* o) {
    const std::string s = expr(o);
    const Type* ot = o->checked.converted_to ? o->checked.converted_to : o->checked.type;
    return t->is_vector() && ot->is_scalar() ? t->glsl + "(" + s + ")" : s;
  };
  return std::string(function) + "(" + widened(e->operands[0]) + ", " + widened(e->operands[1]) + ")";
}

// Whether GLSL takes `e` as a constant expression: an integer division that is not folded is a
// call of kIntegerDivisionGlsl, and a global whose initialiser holds one is set in main()
// (deferred_globals_), so it is no constant either.
bool Writer::glsl_constant(const Expr* e) const {
  if (!e) return true;
  if (e->kind == ExprKind::Binary && divides_integers(e->op, e->checked.type)) return e->checked.has_value;
  if (e->kind == ExprKind::Name && deferred_globals_.count(e->checked.symbol)) return false;
  for (const Expr* o : e->operands)
    if (!glsl_constant(o)) return false;
  return true;
}

// Unary and postfix operands: anything but a primary gets parentheses.
std::string Writer::operand_unary(const Expr* e) {
  std::string s = expr(e);
  if (e->checked.converted_to) return s;
  switch (e->kind) {
    case ExprKind::Name:
    case ExprKind::Call:
    case ExprKind::Construct:
    case ExprKind::Member:
    case ExprKind::Index:
    case ExprKind::IntLiteral:
    case ExprKind::FloatLiteral:
    case ExprKind::BoolLiteral:
      return s;
    default:
      return "(" + s + ")";
  }
}

std::string Writer::call(const Expr* e) {
  if (e->checked.symbol >= 0) return names_[e->checked.symbol] + "(" + args(e->operands) + ")";
  const BuiltinOverload& o = program_.library.overloads[size_t(e->checked.builtin)];
  if (o.holds == LightFieldUse::Color && e->operands.size() == 2) sampled_rays_.insert(e->operands[1]);
  switch (o.lowering) {
    case BuiltinLowering::CameraRay:
      if (e->operands.size() == 3) return get_ray(e);
      break;
    case BuiltinLowering::Value:
      return o.glsl;
    case BuiltinLowering::PerLightField: {
      const Expr* id = e->operands[0];
      if (id->checked.has_value) {
        std::string rest = args(e->operands, 1);
        return o.glsl + std::to_string((long long)id->checked.constant_value) + "(" + rest + ")";
      }
      return o.glsl + "dyn(" + args(e->operands) + ")";
    }
    case BuiltinLowering::Call:
      break;
  }
  if (o.widen && o.result->is_vector()) return o.glsl + "(" + widened_args(e->operands, o) + ")";
  return o.glsl + "(" + args(e->operands) + ")";
}

}  // namespace lightshop::compiler
