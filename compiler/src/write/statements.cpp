// Writing statements: blocks, `if` chains (by a loop, so 1 024 arms need no deep stack), loops
// with their iteration and pass limits, and hoisted rays.
#include "writer_impl.h"

namespace lightshop::compiler {

void Writer::stmt(const Stmt* s) {
  if (does_nothing(s)) return;
  switch (s->kind) {
    case StmtKind::Block:
      map_to_source(s->span);
      line("{");
      ++indent_;
      statements(s->body);
      --indent_;
      line("}");
      return;
    case StmtKind::Declaration:
      for (const Declarator& d : s->declarators) {
        if (d.symbol < 0) continue;
        const SymbolInfo& sym = program_.symbols[size_t(d.symbol)];
        map_to_source(d.name_span);
        bool constant = s->is_const && d.init && d.init->checked.is_constant && glsl_constant(d.init);
        std::string text = (constant ? "const " : "") + declaration(sym.type, names_[d.symbol]);
        if (d.init) text += " = " + expr(d.init);
        line(text + ";");
      }
      return;
    case StmtKind::Expression:
      map_to_source(s->span);
      line(expr(s->expr) + ";");
      return;
    case StmtKind::If: {
      // An `else if` chain is written as nested blocks, one arm a level, by a loop rather than
      // by recursion: a chain may have kMaxElseIfArms arms, deeper than the stack allows frames.
      int depth = 0;
      for (const Stmt* arm = s;; arm = arm->else_branch, ++depth, ++indent_) {
        map_to_source(arm->span);
        line("if (" + expr(arm->expr) + ") {");
        body(arm->then_branch);
        if (!arm->else_branch) break;
        line("} else {");
        if (arm->else_branch->kind == StmtKind::If) continue;
        body(arm->else_branch);
        break;
      }
      line("}");
      for (; depth > 0; --depth) {
        --indent_;
        line("}");
      }
      return;
    }
    case StmtKind::While:
    case StmtKind::DoWhile:
    case StmtKind::For:
      loop(s);
      return;
    case StmtKind::Break:
      map_to_source(s->span);
      line("break;");
      return;
    case StmtKind::Continue:
      map_to_source(s->span);
      line("ls_next" + std::to_string(loops_.back().id) + " = true;");
      return;
    case StmtKind::Return:
      map_to_source(s->span);
      line(s->expr ? "return " + expr(s->expr) + ";" : "return;");
      return;
    case StmtKind::Error:
    case StmtKind::Empty:
      return;  // does_nothing(s): not reached
  }
}

void Writer::body(const Stmt* s) {
  ++indent_;
  if (s && s->kind == StmtKind::Block) {
    statements(s->body);
  } else if (s) {
    const Stmt* one[] = {s};
    statements(one);
  }
  --indent_;
}

// A statement list. Inside a loop whose body has a `continue`, the statements after one that
// may continue run only while the loop's continue flag is clear (see loop()).
void Writer::statements(std::span<const Stmt* const> list) {
  int guards = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    stmt(list[i]);
    if (i + 1 < list.size() && !loops_.empty() && loops_.back().has_continue && may_continue(list[i])) {
      line("if (!ls_next" + std::to_string(loops_.back().id) + ") {");
      ++indent_;
      ++guards;
    }
  }
  for (; guards > 0; --guards) {
    --indent_;
    line("}");
  }
}

int Writer::count_loops(const Stmt* s) {
  if (!s) return 0;
  int n = is_loop(s) ? 1 : 0;
  for (const Stmt* c : s->body) n += count_loops(c);
  return n + count_loops(s->init) + count_loops(s->then_branch) + count_loops(s->else_branch);
}

void Writer::emit_loop_state() {
  for (int f : program_.function_order) loop_count_ += count_loops(program_.symbols[size_t(f)].decl->body);
  if (loop_count_ == 0) return;
  map_to_generated();
  line("int ls_loop_status = 0;");
  line("int ls_loop_passes = 0;");
  std::string counters;
  for (int i = 0; i < loop_count_; ++i) counters += (i ? ", ls_n" : "int ls_n") + std::to_string(i) + " = 0";
  line(counters + ";");
  // A stop also spends the pixel's passes, so that every loop still running ends at its next
  // pass by the pass check alone (one comparison a pass, not two).
  line("void ls_loop_stop(int status) {");
  line("  if (ls_loop_status == 0) ls_loop_status = status;");
  line("  ls_loop_passes = " + std::to_string(kLoopPassLimit) + ";");
  line("}");
}

void Writer::loop(const Stmt* s) {
  const int id = int(loops_emitted_.size());
  loops_emitted_.push_back(s->span);
  const std::string n = std::to_string(id);
  const bool has_continue = any_statement(s->then_branch, false, is_continue);
  const int per_pass = iterations_per_pass(program_, s);
  map_to_source(s->span);
  line("{");
  ++indent_;
  if (loops_.empty()) hoist_rays(s);
  if (s->kind == StmtKind::For && s->init) stmt(s->init);
  map_to_source(s->span);
  if (has_continue) line("bool ls_next" + n + " = false;");
  line("while (true) {");
  ++indent_;
  // Counted before the condition: the driver counts the pass that ends the loop too. After a
  // stop (ls_loop_stop) the count is at the limit, so this ends every loop still running.
  line("if (++ls_loop_passes > " + std::to_string(kLoopPassLimit) + ") { ls_loop_stop(" +
       std::to_string(loop_status_code(id, LoopStop::Passes)) + "); break; }");
  // A loop of one iteration a pass (a loop inside, or a heavy body) is ended by the pass check
  // above, which comes first, before it could reach its iteration limit (loop_shape.h): it needs
  // no iteration counter.
  for (int copy = 0; copy < per_pass; ++copy) {
    map_to_source(s->span);
    if (s->kind != StmtKind::DoWhile && s->expr) line("if (!" + paren(s->expr) + ") break;");
    if (per_pass > 1)
      line("if (++ls_n" + n + " > " + std::to_string(kLoopIterationLimit) + ") { ls_loop_stop(" +
           std::to_string(loop_status_code(id, LoopStop::Limit)) + "); break; }");
    if (has_continue) line("ls_next" + n + " = false;");
    loops_.push_back({id, has_continue});
    line("{");
    body(s->then_branch);
    line("}");
    loops_.pop_back();
    map_to_source(s->span);
    if (s->kind == StmtKind::For && s->step) line(expr(s->step) + ";");
    if (s->kind == StmtKind::DoWhile) line("if (!" + paren(s->expr) + ") break;");
  }
  --indent_;
  line("}");
  --indent_;
  line("}");
}

// An expression in parentheses, once.
// The per-pixel halves of the loop's camera rays, computed once before it (ray_hoisting.h).
void Writer::hoist_rays(const Stmt* s) {
  HoistedRays rays =
      find_hoistable_rays(program_, s, [&](const Expr* a, const Expr* b) { return expr(a) == expr(b); });
  std::vector<std::string> names;
  for (const Expr* call : rays.pairs) {
    names.push_back("ls_focal" + std::to_string(focal_count_++));
    line("vec3 " + names.back() + " = ls_camera_focal(" + expr(call->operands[0]) + ", " +
         expr(call->operands[1]) + ");");
  }
  for (const auto& [call, pair] : rays.pair_of) hoisted_focal_[call] = names[size_t(pair)];
}

// LiGetRay: whole, or its lens half after a hoisted focal point; a ray that goes straight into
// LiSampleLF keeps a direction of any length (docs/glsl-interface.md, "Camera rays in loops").
std::string Writer::get_ray(const Expr* e) {
  const bool unit = !sampled_rays_.count(e);
  const Expr* camera = e->operands[0];
  if (auto h = hoisted_focal_.find(e); h != hoisted_focal_.end())
    return "ls_lens_ray(" + expr(camera) + ", " + h->second + ", " + expr(e->operands[2]) + ", " +
           (unit ? "true" : "false") + ")";
  // Unhoisted, the camera is written twice: only a name that nothing can write, or a literal.
  const bool fixed_camera = camera->kind == ExprKind::IntLiteral ||
                            (camera->kind == ExprKind::Name && camera->checked.symbol >= 0 &&
                             program_.symbols[size_t(camera->checked.symbol)].kind != SymbolKind::Variable &&
                             program_.symbols[size_t(camera->checked.symbol)].kind != SymbolKind::Parameter);
  if (unit || !fixed_camera) return "ls_get_ray(" + args(e->operands) + ")";
  return "ls_lens_ray(" + expr(camera) + ", ls_camera_focal(" + expr(camera) + ", " + expr(e->operands[1]) +
         "), " + expr(e->operands[2]) + ", false)";
}

}  // namespace lightshop::compiler
