// Evaluation order: an expression whose meaning depends on the order of its operands is an error
// (docs/language.md, "Evaluation order"), as Clang's -Wunsequenced warns, because GLSL drivers
// do not agree on an order: Mesa makes a user function's calls before the rest of the expression.
//
// Each body is walked once, after it is checked, into OrderFacts: the pairs of accesses that
// would conflict (definitely, or if a call touches a variable) and the globals the body reads and
// writes. The decision waits for the whole program (check_evaluation_order), because whether a
// call writes a global depends on every function it calls, transitively; analyze_edit replays
// the facts of the bodies it does not check again, so both paths decide from the same facts.
#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <tuple>

#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {
namespace {

using Accesses = std::vector<OrderAccess>;

// The walk of one body. Sequenced: `&&`, `||` and `?:` (their operands are evaluated in order,
// and at most one arm), an assignment's right side before its store, one full expression before
// the next. Unsequenced: the operands of every other operator, the arguments of a call or
// constructor, an index against its array, an assignment's target (its indices, and its value
// for a compound assignment) against the right side. A call's effects (its body's writes of
// globals, its `out` arguments' copies) happen after all its arguments are evaluated.
class OrderWalker {
 public:
  OrderWalker(const std::deque<SymbolInfo>& symbols, OrderFacts& out) : symbols_(symbols), out_(out) {}

  void statement(const Stmt* s) {
    if (does_nothing(s)) return;
    switch (s->kind) {
      case StmtKind::Block:
        for (const Stmt* c : s->body) statement(c);
        break;
      case StmtKind::Declaration:
        for (const Declarator& d : s->declarators) full(d.init);
        break;
      case StmtKind::For:
        statement(s->init);
        full(s->expr);
        full(s->step);
        statement(s->then_branch);
        break;
      default:
        full(s->expr);
        statement(s->then_branch);
        statement(s->else_branch);
        break;
    }
  }

 private:
  void full(const Expr* e) {
    if (!e) return;
    recorded_.clear();
    work_ = 0;
    expr(e);
    if (work_ > limits::kMaxOrderComparisons) {
      // Too large to compare: refused rather than passed unchecked (docs/language.md, "Limits").
      OrderConflict c;
      c.first.span = c.second.span = e->span;
      c.expression = expression_;
      c.too_large = true;
      out_.conflicts.push_back(c);
    }
    ++expression_;
  }
  // Counts comparisons; false once the expression is past the limit (its pairs are not compared).
  bool spend(size_t n) {
    work_ += n;
    return work_ <= limits::kMaxOrderComparisons;
  }

  void global(int symbol, bool write, Span span) {
    for (const GlobalAccess& g : out_.globals)
      if (g.global == symbol && g.write == write) return;
    out_.globals.push_back(GlobalAccess{symbol, write, span});
  }

  // The variable a name reads, when something could write it (constants and uniforms cannot).
  // Every access of a global passes here: the body's own reads and writes of globals.
  std::optional<OrderAccess> variable(const Expr* e, bool write) {
    if (e->kind != ExprKind::Name || e->checked.symbol < 0) return std::nullopt;
    const SymbolInfo& s = symbols_[size_t(e->checked.symbol)];
    if (s.read_only || (s.kind != SymbolKind::Variable && s.kind != SymbolKind::Parameter))
      return std::nullopt;
    OrderAccess a;
    a.variable = s.name;
    a.global = s.function < 0 && s.kind == SymbolKind::Variable ? e->checked.symbol : -1;
    a.write = write;
    a.span = e->span;
    if (a.global >= 0) global(a.global, write, a.span);
    return a;
  }

  static bool same_variable(const OrderAccess& a, const OrderAccess& b) {
    return a.call < 0 && b.call < 0 && a.global == b.global && a.variable == b.variable;
  }

  void add(Accesses& to, const OrderAccess& a) {
    if (!spend(to.size())) return;
    for (const OrderAccess& b : to)
      if (b.call == a.call && b.write == a.write && (a.call >= 0 || same_variable(a, b))) return;
    to.push_back(a);
  }
  void add_all(Accesses& to, const Accesses& from) {
    for (const OrderAccess& a : from) add(to, a);
  }

  // Two accesses in operands with no order between them: recorded when they conflict, or may
  // (a call against a global, or two calls: the call graph decides).
  void pair(const OrderAccess& a, const OrderAccess& b) {
    if (a.call < 0 && b.call < 0) {
      if (!same_variable(a, b) || !(a.write || b.write)) return;
    } else if ((a.call < 0 && a.global < 0) || (b.call < 0 && b.global < 0)) {
      return;  // a call touches no local
    }
    auto key = [](const OrderAccess& x) { return std::make_tuple(x.call, x.global, x.variable, x.write); };
    if (!recorded_.insert({key(a), key(b)}).second) return;
    out_.conflicts.push_back(OrderConflict{a, b, expression_});
  }

  Accesses unsequenced(const std::vector<Accesses>& parts) {
    // Only the parts that access something pair up: a call of 100 000 literal arguments makes no
    // comparison, and one of 100 000 variables stops at the comparison limit (the expression is
    // then refused), so the work is linear in the operands up to that limit.
    std::vector<const Accesses*> accessing;
    for (const Accesses& p : parts)
      if (!p.empty()) accessing.push_back(&p);
    bool within = true;
    for (size_t i = 0; i < accessing.size() && within; ++i)
      for (size_t j = i + 1; j < accessing.size(); ++j) {
        if (!spend(accessing[i]->size() * accessing[j]->size())) {
          within = false;
          break;
        }
        for (const OrderAccess& a : *accessing[i])
          for (const OrderAccess& b : *accessing[j]) pair(a, b);
      }
    Accesses all;
    for (const Accesses* p : accessing) add_all(all, *p);
    return all;
  }

  // A store after the value it stores: it conflicts only with other stores there (`x = x++`),
  // not with reads or with what calls did before returning (`x = f(x)`, `g = f()`).
  void store_after(const OrderAccess& store, const Accesses& before) {
    for (const OrderAccess& a : before)
      if (a.call < 0 && a.write && same_variable(a, store)) pair(a, store);
  }

  // An assignable expression: the variable it stores to (none when it names none), and the
  // accesses of its indices (`a[i++]`), unsequenced against each other.
  std::optional<OrderAccess> lvalue(const Expr* e, std::vector<Accesses>& indices) {
    switch (e->kind) {
      case ExprKind::Name:
        return variable(e, true);
      case ExprKind::Member:
        return lvalue(e->operands[0], indices);
      case ExprKind::Index:
        indices.push_back(expr(e->operands[1]));
        return lvalue(e->operands[0], indices);
      default:
        indices.push_back(expr(e));
        return std::nullopt;
    }
  }

  Accesses expr(const Expr* e) {
    Accesses r;
    switch (e->kind) {
      case ExprKind::Name:
        if (auto a = variable(e, false)) r.push_back(*a);
        return r;
      case ExprKind::Binary:
        if (e->text == "&&" || e->text == "||") {
          for (const Expr* o : e->operands) add_all(r, expr(o));
          return r;
        }
        return unsequenced({expr(e->operands[0]), expr(e->operands[1])});
      case ExprKind::Ternary:
        for (const Expr* o : e->operands) add_all(r, expr(o));
        return r;
      case ExprKind::Index:
        return unsequenced({expr(e->operands[0]), expr(e->operands[1])});
      case ExprKind::Construct: {
        std::vector<Accesses> parts;
        for (const Expr* o : e->operands) parts.push_back(expr(o));
        return unsequenced(parts);
      }
      case ExprKind::Assign:
        return assignment(e->operands[0], e->operands[1], e->text != "=", e->operands[0]->span);
      case ExprKind::PreIncrement:
      case ExprKind::PostIncrement:
        return assignment(e->operands[0], nullptr, true, e->span);
      case ExprKind::Call:
        return call(e);
      default:  // literals, unary operators, fields, swizzles, `.length()`
        for (const Expr* o : e->operands) add_all(r, expr(o));
        return r;
    }
  }

  // `target = value`, `target op= value`, `target++` (no value): the target's indices (and its
  // old value when read) against the value, then the store.
  Accesses assignment(const Expr* target, const Expr* value, bool reads_target, Span at) {
    std::vector<Accesses> indices;
    std::optional<OrderAccess> root = lvalue(target, indices);
    Accesses target_side = unsequenced(indices);
    if (root && reads_target) {
      OrderAccess read = *root;
      read.write = false;
      read.span = target->span;
      add(target_side, read);
    }
    Accesses r = value ? unsequenced({target_side, expr(value)}) : target_side;
    if (root) {
      root->span = at;
      store_after(*root, r);
      add(r, *root);
    }
    return r;
  }

  Accesses call(const Expr* e) {
    const SymbolInfo* f = e->checked.symbol >= 0 ? &symbols_[size_t(e->checked.symbol)] : nullptr;
    std::vector<Accesses> parts;
    Accesses copies;  // the `out` and `inout` arguments' stores, when the call returns
    for (size_t i = 0; i < e->operands.size(); ++i) {
      const Expr* arg = e->operands[i];
      ParamQualifier q = f && i < f->param_qualifiers.size() ? f->param_qualifiers[i] : ParamQualifier::In;
      if (q == ParamQualifier::In) {
        parts.push_back(expr(arg));
        continue;
      }
      std::vector<Accesses> indices;
      std::optional<OrderAccess> root = lvalue(arg, indices);
      Accesses part = unsequenced(indices);
      if (root) {
        root->span = arg->span;
        if (q == ParamQualifier::InOut) {
          OrderAccess read = *root;
          read.write = false;
          add(part, read);
        }
        for (const OrderAccess& c : copies)
          if (same_variable(c, *root)) pair(c, *root);  // `f(x, x)`: which copy is last?
        copies.push_back(*root);
      }
      parts.push_back(std::move(part));
    }
    Accesses r = unsequenced(parts);
    add_all(r, copies);
    if (f) {
      OrderAccess a;
      a.call = e->checked.symbol;
      a.span = e->name_span;
      add(r, a);
    }
    return r;
  }

  const std::deque<SymbolInfo>& symbols_;
  OrderFacts& out_;
  uint32_t expression_ = 0;
  size_t work_ = 0;  // comparisons in the current full expression
  using Key = std::tuple<int, int, std::string, bool>;
  std::set<std::pair<Key, Key>> recorded_;  // the current full expression's pairs
};

}  // namespace

void Checker::collect_evaluation_order(FunctionDecl& f) {
  OrderFacts order;
  OrderWalker(program_->symbols, order).statement(f.body);
  if (facts_) facts_->back().order = order;
  order_bodies_.emplace_back(f.symbol, std::move(order));
}

void Checker::replay_evaluation_order(int function, const OrderFacts& previous) {
  OrderFacts order = previous;
  for (OrderConflict& c : order.conflicts) {
    c.first.span = replay_->shift(c.first.span);
    c.second.span = replay_->shift(c.second.span);
  }
  for (GlobalAccess& g : order.globals) g.span = replay_->shift(g.span);
  if (facts_) facts_->back().order = order;
  order_bodies_.emplace_back(function, std::move(order));
}

void Checker::check_evaluation_order() {
  // Each function's reads and writes of globals, through the functions it calls: where each
  // comes from (the call it is made through, or -1 for the function's own access, and its span).
  struct Origin {
    int through = -1;
    Span span;
  };
  struct Effects {
    std::map<int, Origin> reads, writes;
    bool done = false, visiting = false;
  };
  std::map<int, size_t> body_of;
  for (size_t i = 0; i < order_bodies_.size(); ++i) body_of.emplace(order_bodies_[i].first, i);
  std::map<int, Effects> effects;
  std::function<const Effects&(int)> of = [&](int f) -> const Effects& {
    Effects& e = effects[f];
    if (e.done || e.visiting) return e;  // a recursive call is reported already (E0313)
    e.visiting = true;
    if (auto b = body_of.find(f); b != body_of.end())
      for (const GlobalAccess& g : order_bodies_[b->second].second.globals)
        (g.write ? e.writes : e.reads).emplace(g.global, Origin{-1, g.span});
    if (auto calls = calls_.find(f); calls != calls_.end())
      for (const auto& [callee, at] : calls->second) {
        const Effects& c = of(callee);
        for (const auto& [g, origin] : c.reads) e.reads.emplace(g, Origin{callee, at});
        for (const auto& [g, origin] : c.writes) e.writes.emplace(g, Origin{callee, at});
      }
    e.visiting = false;
    e.done = true;
    return e;
  };
  auto touches = [&](int f, int g, bool write) {
    const Effects& e = of(f);
    return e.writes.count(g) || (!write && e.reads.count(g));
  };
  // "`f1` writes `g0` (through `f0`)", at the access itself.
  auto explain = [&](Diagnostic* d, int f, int g, bool write) {
    std::string through;
    int at = f;
    Span span;
    for (int steps = 0; steps <= int(effects.size()); ++steps) {
      const Effects& e = of(at);
      const auto& map = write ? e.writes : e.reads;
      auto it = map.find(g);
      if (it == map.end()) break;
      span = it->second.span;
      if (it->second.through < 0) break;
      at = it->second.through;
      through += (through.empty() ? "" : ", then ") + q(sym(at).name);
    }
    note(d, span,
         q(sym(f).name) + (write ? " writes " : " reads ") + q(sym(g).name) +
             (through.empty() ? "" : " (through " + through + ")"));
  };
  auto verb = [](bool write) { return write ? "written" : "read"; };

  for (const auto& body : order_bodies_) {
    const OrderFacts& order = body.second;
    std::set<std::pair<uint32_t, std::string>> reported;  // (expression, variable)
    for (const OrderConflict& c : order.conflicts) {
      if (c.too_large) {
        Diagnostic* d =
            error(codes::kUnsequenced, c.first.span,
                  "this expression is too large to check the order of its operands (over " +
                      std::to_string(limits::kMaxOrderComparisons) + " comparisons of their accesses)");
        help(d, "split it into several statements");
        continue;
      }
      OrderAccess a = c.first, b = c.second;
      if (a.call < 0 && b.call >= 0) std::swap(a, b);  // a call first
      if (a.call < 0) {
        // Two accesses of one variable in the body itself: the write first.
        if (!a.write) std::swap(a, b);
        if (!reported.insert({c.expression, a.variable}).second) continue;
        Diagnostic* d = error(codes::kUnsequenced, a.span,
                              q(a.variable) + " is written here and " + (b.write ? "written again" : "read") +
                                  " elsewhere in the same expression, in an order the language does "
                                  "not fix");
        note(d, b.span, q(a.variable) + " is " + verb(b.write) + " here");
        help(d, "make the write a statement of its own, before or after the expression");
        continue;
      }
      if (b.call < 0) {
        // A call against a global the expression reads or writes elsewhere.
        const bool call_writes = touches(a.call, b.global, true);
        if (!call_writes && !(b.write && touches(a.call, b.global, false))) continue;
        if (!reported.insert({c.expression, b.variable}).second) continue;
        if (call_writes) {
          Diagnostic* d =
              error(codes::kUnsequenced, a.span,
                    "the call to " + q(sym(a.call).name) + " writes " + q(b.variable) +
                        ", which another operand of the same expression " + (b.write ? "writes" : "reads") +
                        ", in an order the language does not fix");
          note(d, b.span, q(b.variable) + " is " + verb(b.write) + " here");
          explain(d, a.call, b.global, true);
          help(d, "evaluate the call in a statement of its own first, and use its result in the expression");
        } else {
          Diagnostic* d =
              error(codes::kUnsequenced, b.span,
                    q(b.variable) + " is written here and read by the call to " + q(sym(a.call).name) +
                        " in another operand of the same expression, in an order the "
                        "language does not fix");
          note(d, a.span, "the call to " + q(sym(a.call).name) + " is here");
          explain(d, a.call, b.global, false);
          help(d, "make the write a statement of its own, before or after the expression");
        }
        continue;
      }
      // Two calls: the first global one writes and the other reads or writes.
      const Effects& ea = of(a.call);
      const Effects& eb = of(b.call);
      std::set<int> globals;
      for (const auto* m : {&ea.reads, &ea.writes, &eb.reads, &eb.writes})
        for (const auto& [g, origin] : *m) globals.insert(g);
      for (int g : globals) {
        OrderAccess writer = a, other = b;
        if (!ea.writes.count(g)) std::swap(writer, other);
        if (!touches(writer.call, g, true) || !touches(other.call, g, false)) continue;
        if (!reported.insert({c.expression, sym(g).name}).second) break;
        const bool both_write = touches(other.call, g, true);
        Diagnostic* d = error(
            codes::kUnsequenced, writer.span,
            "the call to " + q(sym(writer.call).name) + " writes " + q(sym(g).name) + ", which the call to " +
                q(sym(other.call).name) + " in another operand of the same expression " +
                (both_write ? "also writes" : "reads") + ", in an order the language does not fix");
        note(d, other.span, "the call to " + q(sym(other.call).name) + " is here");
        explain(d, writer.call, g, true);
        explain(d, other.call, g, both_write);
        help(d,
             "evaluate one of the calls in a statement of its own first, and use its result in the "
             "expression");
        break;
      }
    }
  }
}

}  // namespace lightshop::compiler
