#include "ray_hoisting.h"

namespace lightshop::compiler {
namespace {

bool is_camera_ray(const CheckedProgram& program, const Expr* e) {
  return e->kind == ExprKind::Call && e->checked.symbol < 0 && e->checked.builtin >= 0 &&
         program.library.overloads[size_t(e->checked.builtin)].lowering == BuiltinLowering::CameraRay;
}

// The variable an lvalue expression writes (`a`, `a.xy`, `a[i].x`), or -1.
int written_root(const Expr* e) {
  while (e && (e->kind == ExprKind::Member || e->kind == ExprKind::Index))
    e = e->operands.empty() ? nullptr : e->operands[0];
  return e && e->kind == ExprKind::Name ? e->checked.symbol : -1;
}

template <class Visit>
void each_expr(const Expr* e, const Visit& visit) {
  if (!e) return;
  visit(e);
  for (const Expr* o : e->operands) each_expr(o, visit);
}

template <class Visit>
void each_stmt_expr(const Stmt* s, const Visit& visit) {
  if (!s) return;
  each_expr(s->expr, visit);
  each_expr(s->step, visit);
  for (const Declarator& d : s->declarators) {
    each_expr(d.array_size, visit);
    each_expr(d.init, visit);
  }
  each_stmt_expr(s->init, visit);
  for (const Stmt* c : s->body) each_stmt_expr(c, visit);
  each_stmt_expr(s->then_branch, visit);
  each_stmt_expr(s->else_branch, visit);
}

void collect_declared(const Stmt* s, std::set<int>& written) {
  if (!s) return;
  for (const Declarator& d : s->declarators)
    if (d.symbol >= 0) written.insert(d.symbol);
  collect_declared(s->init, written);
  for (const Stmt* c : s->body) collect_declared(c, written);
  collect_declared(s->then_branch, written);
  collect_declared(s->else_branch, written);
}

}  // namespace

bool is_invariant(const CheckedProgram& program, const Expr* e, const std::set<int>& written) {
  if (!e) return false;
  switch (e->kind) {
    case ExprKind::IntLiteral:
    case ExprKind::FloatLiteral:
    case ExprKind::BoolLiteral:
    case ExprKind::ArrayLength:
      return true;
    case ExprKind::Name: {
      if (e->checked.symbol < 0 || written.count(e->checked.symbol)) return false;
      const SymbolInfo& s = program.symbols[size_t(e->checked.symbol)];
      switch (s.kind) {
        case SymbolKind::Uniform:
        case SymbolKind::Constant:
        case SymbolKind::BuiltinConstant:
        case SymbolKind::SceneCamera:
        case SymbolKind::SceneLightField:
          return true;
        // Globals may be written by a function the loop calls; locals only where the loop says so.
        case SymbolKind::Variable:
        case SymbolKind::Parameter:
          return s.function >= 0;
        default:
          return false;
      }
    }
    case ExprKind::Unary:
    case ExprKind::Binary:
    case ExprKind::Ternary:
    case ExprKind::Member:
    case ExprKind::Index:
    case ExprKind::Construct:
      for (const Expr* o : e->operands)
        if (!is_invariant(program, o, written)) return false;
      return true;
    default:
      return false;  // calls, assignments, increments, errors
  }
}

void collect_written(const CheckedProgram& program, const Stmt* s, std::set<int>& written) {
  collect_declared(s, written);
  each_stmt_expr(s, [&](const Expr* e) {
    if (e->kind == ExprKind::Assign || e->kind == ExprKind::PreIncrement ||
        e->kind == ExprKind::PostIncrement) {
      if (int root = written_root(e->operands.empty() ? nullptr : e->operands[0]); root >= 0)
        written.insert(root);
    } else if (e->kind == ExprKind::Call && e->checked.symbol >= 0) {
      const SymbolInfo& f = program.symbols[size_t(e->checked.symbol)];
      for (size_t i = 0; i < e->operands.size() && i < f.param_qualifiers.size(); ++i)
        if (f.param_qualifiers[i] != ParamQualifier::In)
          if (int root = written_root(e->operands[i]); root >= 0) written.insert(root);
    }
  });
}

void collect_ray_calls(const CheckedProgram& program, const Stmt* s, std::vector<const Expr*>& calls) {
  each_stmt_expr(s, [&](const Expr* e) {
    if (is_camera_ray(program, e) && e->operands.size() == 3) calls.push_back(e);
  });
}

}  // namespace lightshop::compiler
