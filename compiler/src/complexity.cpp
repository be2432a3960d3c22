#include "complexity.h"

#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>

#include "diagnostic_codes.h"
#include "loop_shape.h"

namespace lightshop::compiler {
namespace {

class Estimator {
 public:
  // Records each loop's iterations per pass in `shapes`.
  Estimator(const CheckedProgram& program, std::unordered_map<const Stmt*, int>& shapes)
      : program_(program), shapes_(shapes) {
    // Callees come before callers, so each call finds its callee's cost already known.
    for (int f : program.function_order) {
      const FunctionDecl* d = program.symbols[size_t(f)].decl;
      cost_[f] = d && d->body ? statement(d->body) : 1;
    }
  }
  int64_t of(int function) const {
    auto it = cost_.find(function);
    return it == cost_.end() ? 0 : it->second;
  }

 private:
  int64_t statement(const Stmt* s) {
    if (!s) return 0;
    int64_t n = 1;
    for (const Stmt* c : s->body) n += statement(c);
    for (const Declarator& d : s->declarators) n += expression(d.init);
    n += expression(s->expr) + expression(s->step) + statement(s->init) + statement(s->else_branch);
    int64_t body = statement(s->then_branch);
    // The writer emits a light loop's body, condition and step twice (loop_shape.h).
    if (is_loop(s)) {
      const int64_t pass = body + expression(s->expr) + expression(s->step);
      const int per_pass = decide_iterations_per_pass(s, pass);
      shapes_[s] = per_pass;
      if (per_pass > 1) body = saturate(per_pass * pass);
    }
    return saturate(n + body);
  }

  int64_t expression(const Expr* e) {
    if (!e) return 0;
    int64_t n = 1;
    for (const Expr* o : e->operands) n += expression(o);
    if (e->kind == ExprKind::Call) {
      if (e->checked.symbol >= 0) {
        n += of(e->checked.symbol);
      } else if (e->checked.builtin >= 0) {
        const BuiltinOverload& o = program_.library.overloads[size_t(e->checked.builtin)];
        // A run-time light-field id dispatches over every light field of the scene.
        const bool constant_id = !e->operands.empty() && e->operands[0]->checked.has_value;
        const int64_t fields = o.lowering != BuiltinLowering::PerLightField || constant_id
                                   ? 1
                                   : std::max(1, program_.num_lightfields);
        n += o.cost * fields;
      }
    }
    return saturate(n);
  }

  // Far past the budget is as good as infinite; keeps deep call chains from overflowing.
  static int64_t saturate(int64_t v) { return std::min<int64_t>(v, int64_t(1) << 50); }

  const CheckedProgram& program_;
  std::unordered_map<const Stmt*, int>& shapes_;
  std::map<int, int64_t> cost_;
};

std::string thousands(int64_t v) {
  std::string digits = std::to_string(v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

}  // namespace

int64_t estimate_complexity(CheckedProgram& program) {
  program.iterations_per_pass.clear();
  const Estimator estimator(program, program.iterations_per_pass);
  if (!program.main || program.main->symbol < 0) return 0;
  return estimator.of(program.main->symbol);
}

int64_t check_complexity(CheckedProgram& program, DiagnosticList& diagnostics) {
  const int64_t estimate = estimate_complexity(program);
  if (estimate <= kComplexityBudget) return estimate;
  Diagnostic& d = diagnostics.error(
      codes::kTooComplex, program.main->name_span,
      "this program is too large for a GL driver to compile: about " + thousands(estimate) +
          " units once every call is inlined, over the budget of " + thousands(kComplexityBudget));
  d.notes.push_back(
      DiagnosticNote{Span{}, false,
                     "each LiSampleLF call counts " + thousands(program.library.lookup_cost) +
                         " (per light field when its id is computed at run time), a call to your own "
                         "function its whole body; sample in a loop instead of writing calls out "
                         "(docs/language.md, \"Complexity budget\")"});
  return estimate;
}

}  // namespace lightshop::compiler
