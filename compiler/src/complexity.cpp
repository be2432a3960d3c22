#include "complexity.h"

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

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

// How the loops of each function lie once every call is inlined (docs/language.md, "Loops one
// after another and nested"): those it runs outside every loop that have no loop inside, and how
// deep its loops nest. llvmpipe's compile time grows by a factor per loop in both.
struct LoopLayout {
  int64_t in_a_row = 0;  // loops with no loop inside that run outside every loop, once inlined
  int depth = 0;         // the deepest nesting of loops, once inlined
};

class LoopLayouts {
 public:
  explicit LoopLayouts(const CheckedProgram& program) : program_(program) {
    // Callees come before callers, so each call finds its callee's layout already known.
    for (int f : program.function_order) {
      const FunctionDecl* d = program.symbols[size_t(f)].decl;
      if (d && d->body) layouts_[f] = layout(d->body);
    }
  }
  LoopLayout of(int function) const {
    auto it = layouts_.find(function);
    return it == layouts_.end() ? LoopLayout{} : it->second;
  }
  // The loops inside a loop statement (its body, condition and step), once inlined.
  LoopLayout inside(const Stmt* loop) const {
    return combine({layout(loop->then_branch), layout(loop->expr), layout(loop->step)});
  }
  const FunctionDecl* declaration(int function) const { return program_.symbols[size_t(function)].decl; }

 private:
  LoopLayout layout(const Stmt* s) const {
    if (does_nothing(s)) return {};
    if (is_loop(s)) {
      const LoopLayout in = inside(s);
      const LoopLayout before = layout(s->init);  // a `for` initialiser runs once, before the loop
      return {before.in_a_row + (in.depth == 0 ? 1 : 0), std::max(before.depth, 1 + in.depth)};
    }
    std::vector<LoopLayout> parts;
    for (const Stmt* c : s->body) parts.push_back(layout(c));
    for (const Declarator& d : s->declarators) parts.push_back(layout(d.init));
    for (const Stmt* c : {s->init, s->then_branch, s->else_branch}) parts.push_back(layout(c));
    for (const Expr* e : {s->expr, s->step}) parts.push_back(layout(e));
    return combine(parts);
  }
  LoopLayout layout(const Expr* e) const {
    if (!e) return {};
    std::vector<LoopLayout> parts;
    for (const Expr* o : e->operands) parts.push_back(layout(o));
    if (e->kind == ExprKind::Call && e->checked.symbol >= 0) parts.push_back(of(e->checked.symbol));
    return combine(parts);
  }
  static LoopLayout combine(const std::vector<LoopLayout>& parts) {
    LoopLayout all;
    for (const LoopLayout& p : parts) {
      all.in_a_row = std::min<int64_t>(all.in_a_row + p.in_a_row, int64_t(1) << 50);
      all.depth = std::max(all.depth, p.depth);
    }
    return all;
  }

  const CheckedProgram& program_;
  std::map<int, LoopLayout> layouts_;
};

// The statements and calls of a function body that run outside every loop, in source order, for
// finding the loop that goes past a limit: `loop` sees each loop statement outside loops, `call`
// each call of a user function outside loops; either returns true to stop the walk.
struct OutsideLoops {
  std::function<bool(const Stmt*)> loop;
  std::function<bool(const Expr*)> call;

  bool walk(const Stmt* s) const {
    if (does_nothing(s)) return false;
    if (is_loop(s)) return walk(s->init) || loop(s);
    for (const Stmt* c : s->body)
      if (walk(c)) return true;
    for (const Declarator& d : s->declarators)
      if (walk(d.init)) return true;
    return walk(s->init) || walk(s->expr) || walk(s->step) || walk(s->then_branch) || walk(s->else_branch);
  }
  bool walk(const Expr* e) const {
    if (!e) return false;
    for (const Expr* o : e->operands)
      if (walk(o)) return true;
    return e->kind == ExprKind::Call && e->checked.symbol >= 0 && call(e);
  }
};

// What each function holds once its calls are made, as drivers inline them: how many functions
// are active at once (itself included) and how many scalars its variables and those of the
// deepest-holding chain of calls below it take, with the call that leads down each.
struct CallChain {
  int depth = 1;
  const Expr* deepest_call = nullptr;
  int64_t scalars = 0;
  const Expr* heaviest_call = nullptr;
};

int64_t scalars_of(const Type* t) {
  if (!t) return 0;
  if (t->kind == TypeKind::Array) return int64_t(t->size) * scalars_of(t->element);
  if (t->kind == TypeKind::Ray) return 6;  // pos and dir
  if (t->kind == TypeKind::Struct) {
    int64_t n = 0;
    for (const StructField& f : t->fields) n += scalars_of(f.type);
    return n;
  }
  return t->components();
}

class CallChains {
 public:
  explicit CallChains(const CheckedProgram& program) {
    std::map<int, int64_t> own;  // each function's parameters and locals
    for (const SymbolInfo& s : program.symbols)
      if (s.kind == SymbolKind::Variable || s.kind == SymbolKind::Constant ||
          s.kind == SymbolKind::Parameter) {
        if (s.function >= 0)
          own[s.function] += scalars_of(s.type);
        else
          globals_ += scalars_of(s.type);
      }
    // Callees come before callers, so each call finds its callee's chain already known.
    for (int f : program.function_order) {
      CallChain& chain = chains_[f];
      chain.scalars = own[f];
      const FunctionDecl* d = program.symbols[size_t(f)].decl;
      if (d && d->body) calls_in(d->body, chain, own[f]);
    }
  }
  CallChain of(int function) const {
    auto it = chains_.find(function);
    return it == chains_.end() ? CallChain{} : it->second;
  }
  int64_t globals() const { return globals_; }

 private:
  void calls_in(const Stmt* s, CallChain& chain, int64_t own) {
    if (!s) return;
    for (const Stmt* c : s->body) calls_in(c, chain, own);
    for (const Declarator& d : s->declarators) calls_in(d.init, chain, own);
    for (const Stmt* c : {s->init, s->then_branch, s->else_branch}) calls_in(c, chain, own);
    for (const Expr* e : {s->expr, s->step}) calls_in(e, chain, own);
  }
  void calls_in(const Expr* e, CallChain& chain, int64_t own) {
    if (!e) return;
    for (const Expr* o : e->operands) calls_in(o, chain, own);
    if (e->kind != ExprKind::Call || e->checked.symbol < 0) return;
    const CallChain callee = of(e->checked.symbol);
    if (1 + callee.depth > chain.depth) {
      chain.depth = 1 + callee.depth;
      chain.deepest_call = e;
    }
    // Saturated far past the limit, so that a long chain of heavy functions cannot overflow.
    const int64_t held = std::min<int64_t>(own + callee.scalars, int64_t(1) << 50);
    if (held > chain.scalars) {
      chain.scalars = held;
      chain.heaviest_call = e;
    }
  }

  std::map<int, CallChain> chains_;
  int64_t globals_ = 0;
};

// The calls from `main` down the chain that `next` follows, for the notes of a diagnostic;
// at most `shown` of them, since a chain past the limit may be thousands long.
std::vector<const Expr*> chain_from_main(const CheckedProgram& program, const CallChains& chains,
                                         const Expr* CallChain::*next, size_t shown) {
  std::vector<const Expr*> calls;
  for (const Expr* call = chains.of(program.main->symbol).*next; call && calls.size() < shown;
       call = chains.of(call->checked.symbol).*next)
    calls.push_back(call);
  return calls;
}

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

bool check_loop_limits(const CheckedProgram& program, DiagnosticList& diagnostics) {
  if (!program.main || program.main->symbol < 0) return true;
  const LoopLayouts layouts(program);
  const LoopLayout all = layouts.of(program.main->symbol);
  if (all.in_a_row <= kLoopsInSequenceLimit && all.depth <= kLoopNestingLimit) return true;
  // The loop to point at, found by walking the program as the driver sees it (every call
  // inlined) outside loops; `calls` are the calls, from main inwards, that lead to it.
  const bool too_many = all.in_a_row > kLoopsInSequenceLimit;
  int64_t before = 0;  // loops with no loop inside met so far
  const Stmt* culprit = nullptr;
  std::vector<const Expr*> calls;
  std::function<bool(const Stmt*)> search = [&](const Stmt* body) {
    OutsideLoops walker;
    walker.loop = [&](const Stmt* loop) {
      const LoopLayout inside = layouts.inside(loop);
      if (too_many ? inside.depth == 0 && ++before > kLoopsInSequenceLimit
                   : 1 + inside.depth > kLoopNestingLimit)
        culprit = loop;
      return culprit != nullptr;
    };
    walker.call = [&](const Expr* call) {
      const LoopLayout callee = layouts.of(call->checked.symbol);
      if (too_many ? before + callee.in_a_row <= kLoopsInSequenceLimit : callee.depth <= kLoopNestingLimit) {
        before += callee.in_a_row;
        return false;
      }
      calls.push_back(call);
      return search(layouts.declaration(call->checked.symbol)->body);
    };
    return walker.walk(body);
  };
  search(program.main->body);
  Span at = culprit ? culprit->span : program.main->name_span;
  Diagnostic& d =
      too_many
          ? diagnostics.error(codes::kTooManyLoops, at,
                              "this program has " + thousands(all.in_a_row) +
                                  " loops outside any other loop once every call is inlined (counting only "
                                  "loops with no loop inside), over the limit of " +
                                  std::to_string(kLoopsInSequenceLimit) + "; this is the first past it")
          : diagnostics.error(codes::kTooManyLoops, at,
                              "this loop nests loops " + std::to_string(all.depth) +
                                  " deep once every call is inlined, over the limit of " +
                                  std::to_string(kLoopNestingLimit));
  for (const Expr* call : calls)
    d.notes.push_back(DiagnosticNote{call->span, true, "in the function called here"});
  d.notes.push_back(DiagnosticNote{
      Span{}, false,
      too_many ? "a GL driver's compile time grows by a factor for each loop one after another; put them "
                 "in one loop, or inside a loop (docs/language.md, \"Loops one after another and nested\")"
               : "a GL driver's compile time grows by a factor for each level of loop nesting "
                 "(docs/language.md, \"Loops one after another and nested\")"});
  return false;
}

bool check_call_chains(const CheckedProgram& program, DiagnosticList& diagnostics) {
  if (!program.main || program.main->symbol < 0) return true;
  const CallChains chains(program);
  const CallChain all = chains.of(program.main->symbol);
  bool within = true;
  // Enough calls to see where the chain goes; its length is in the message.
  constexpr size_t kCallsShown = 8;
  if (all.depth > kCallDepthLimit) {
    within = false;
    Diagnostic& d = diagnostics.error(codes::kCallsTooDeep, all.deepest_call->span,
                                      "this call starts a chain of " + thousands(all.depth) +
                                          " functions active at once, `main` included, "
                                          "over the limit of " +
                                          std::to_string(kCallDepthLimit));
    for (const Expr* call : chain_from_main(program, chains, &CallChain::deepest_call, kCallsShown + 1))
      if (call != all.deepest_call)
        d.notes.push_back(DiagnosticNote{call->span, true, "which makes this call"});
    d.notes.push_back(DiagnosticNote{
        Span{}, false,
        "a GL driver inlines every call into its caller and the interpreter recurses per call; "
        "do the work in fewer levels of calls (docs/language.md, \"Limits\")"});
  }
  const int64_t scalars = std::min<int64_t>(chains.globals() + all.scalars, int64_t(1) << 50);
  // A chain past the depth limit holds its parameters too: one mistake, one message.
  if (within && scalars > kVariableScalarLimit) {
    within = false;
    Diagnostic& d = diagnostics.error(
        codes::kTooManyScalars, program.main->name_span,
        "the variables of one pixel hold " + thousands(scalars) +
            " scalars at once (the globals, and the parameters and locals of each function along the "
            "chain of calls that holds most), over the limit of " +
            thousands(kVariableScalarLimit));
    for (const Expr* call : chain_from_main(program, chains, &CallChain::heaviest_call, kCallsShown))
      d.notes.push_back(DiagnosticNote{call->span, true, "in the function called here"});
    d.notes.push_back(DiagnosticNote{
        Span{}, false,
        "an array counts every element; a GL driver keeps every pixel's variables in registers and "
        "scratch memory (docs/language.md, \"Limits\")"});
  }
  return within;
}

int64_t check_budgets(CheckedProgram& program, const CompileOptions& options, DiagnosticList& diagnostics) {
  // Call chains first: finding the loop past a loop limit follows calls recursively, which a
  // chain past the depth limit would take past the stack, and such a program gets that one error.
  if (!check_call_chains(program, diagnostics)) return 0;
  const int64_t estimate = check_complexity(program, diagnostics);
  if (options.loop_limits) check_loop_limits(program, diagnostics);
  return estimate;
}

}  // namespace lightshop::compiler
