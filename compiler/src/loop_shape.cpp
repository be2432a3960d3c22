#include "loop_shape.h"

namespace lightshop::compiler {

bool is_loop(const Stmt* s) {
  return s && (s->kind == StmtKind::While || s->kind == StmtKind::DoWhile || s->kind == StmtKind::For);
}

namespace {

bool holds_loop(const Stmt* s) {
  if (!s) return false;
  if (is_loop(s)) return true;
  for (const Stmt* c : s->body)
    if (holds_loop(c)) return true;
  return holds_loop(s->init) || holds_loop(s->then_branch) || holds_loop(s->else_branch);
}

}  // namespace

bool has_loop_inside(const Stmt* loop) {
  return holds_loop(loop->then_branch);
}

int decide_iterations_per_pass(const Stmt* loop, int64_t body_units) {
  return has_loop_inside(loop) || body_units >= kHeavyLoopBody ? 1 : kLightLoopIterationsPerPass;
}

}  // namespace lightshop::compiler
