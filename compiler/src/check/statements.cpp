// Statements: blocks and their scopes, conditions, loops, `break`/`continue`, `return`.
#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {

bool Checker::always_returns(const Stmt* s) {
  if (!s) return false;
  switch (s->kind) {
    case StmtKind::Return:
      return true;
    case StmtKind::Block:
      for (const Stmt* c : s->body)
        if (always_returns(c)) return true;
      return false;
    case StmtKind::If:
      return always_returns(s->then_branch) && always_returns(s->else_branch);
    case StmtKind::Error:
      return true;  // already diagnosed; do not pile on
    default:
      return false;
  }
}

// ---------------------------------------------------------------- statements
void Checker::check_stmt(Stmt* s) {
  if (does_nothing(s)) return;
  switch (s->kind) {
    case StmtKind::Block:
      scopes_.emplace_back();
      block_end_.push_back(s->span.end);
      for (Stmt* c : s->body) check_stmt(c);
      block_end_.pop_back();
      scopes_.pop_back();
      return;
    case StmtKind::Declaration:
      check_declaration(s, SymbolKind::Variable, false);
      return;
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
          if (!t->is_error())
            error(codes::kReturnMismatch, s->expr->span, "this function returns `LtVoid`; remove the value");
        } else {
          if (!current_return_->is_error() && !t->is_error() && !convertible(t, current_return_)) {
            Diagnostic* d = error(
                codes::kReturnMismatch, s->expr->span,
                "returning " + q(t->name) + " from a function that returns " + q(current_return_->name));
            note(d, sym(current_function_).declared_at, "the return type is declared here");
          } else {
            coerce(s->expr, current_return_, "return value");
          }
        }
      } else if (!current_return_->is_error() && current_return_->kind != TypeKind::Void) {
        error(codes::kReturnMismatch, s->span,
              "this function must return a value of type " + q(current_return_->name));
      }
      return;
    }
    case StmtKind::Error:
    case StmtKind::Empty:
      return;  // does_nothing(s): not reached
  }
}

// A branch that is a single declaration still gets its own scope, as in GLSL.
void Checker::check_branch(Stmt* s) {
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

void Checker::check_condition(Expr* e, std::string_view what) {
  if (!e) return;
  const Type* t = check_expr(e);
  if (t->is_error()) return;
  if (t != program_->types.boolean()) {
    Diagnostic* d = error(codes::kConditionNotBool, e->span,
                          "the condition of " + std::string(what) + " must be `LtBool`, found " + q(t->name));
    if (t->is_vector() && t->base() == TypeKind::Bool)
      help(d, "use `any(...)` or `all(...)` to reduce a vector of booleans");
  }
}

}  // namespace lightshop::compiler
