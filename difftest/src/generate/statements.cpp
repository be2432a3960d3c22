// Generated statements: declarations, assignments, blocks, ifs, loops and their exits, calls.
#include "generator_impl.h"

namespace lightshop::difftest::generate {

Ty Generator::random_type() {
  const int r = rng_.range(0, 99);
  if (r < 35) return {'f', rng_.range(1, 4)};
  if (r < 60) return {'i', rng_.range(1, 4)};
  if (r < 72) return {'b', rng_.range(1, 4)};
  if (r < 84) return {'m', rng_.range(3, 4)};
  return {'r', 1};
}

// The value assigned to `v`: exact floats stay within ±64 with at most 4 fractional bits.
std::string Generator::value_for(const Var& v, int depth) {
  if (v.type.base == 'f' && v.exact) {
    E e = gen_exact(v.type, depth);
    std::string s = e.frac > 4 ? "floor(" + e.s + ")" : e.s;
    return e.bound > 64 ? "clamp(" + s + ", -64.0, 64.0)" : s;
  }
  if (v.type.base == 'f') return bounded(gen_float(v.type, depth)).s;
  if (v.type.base == 'm') {
    // A matrix variable is read as bounded by 1 (var_ref), so what is stored in one must be:
    // otherwise `m = m + m` in nested loops doubles it on every pass and magnifies the last
    // bits of an approximate value beyond any tolerance (seed 210238 of the long run). A power
    // of two scales exactly.
    E e = gen_matrix(v.type.n, depth);
    double scale = 1;
    while (e.bound * scale > 1) scale /= 2;
    return scale == 1 ? e.s : "(" + e.s + " * " + float_text(scale) + ")";
  }
  return gen(v.type, true, depth).s;
}

// A local of the program's struct (generator.cpp declares `S0`), built by its constructor. Its
// fields then serve as variables of their own (`s3.a`): read, assigned, swizzled, passed as `out`
// arguments and folded into the result like any other.
std::string Generator::struct_declaration(int depth) {
  const std::string name = fresh("s");
  std::vector<Var> fields = {{name + ".a", {'f', 3}, rng_.chance(50), true, 0},
                             {name + ".b", {'f', 1}, rng_.chance(50), true, 0},
                             {name + ".c", {'i', 1}, true, true, 0}};
  std::string s = indent() + "S0 " + name + " = S0(";
  for (size_t k = 0; k < fields.size(); ++k) s += (k ? ", " : "") + value_for(fields[k], depth);
  note("struct constructor");
  for (Var& f : fields) scopes_.back().push_back(std::move(f));
  return s + ");\n";
}

std::string Generator::declaration(int depth) {
  if (rng_.chance(8)) return struct_declaration(depth);
  Ty t = random_type();
  Var v{fresh("v"), t, t.base != 'f' || rng_.chance(50), true, 0};
  if (t.base == 'm' || t.base == 'r') v.exact = false;
  std::string tn = type_name(t);
  if (t.base == 'f' && t.n == 4 && rng_.chance(30)) {
    tn = "LtColor";
    note("LtColor");
  }
  if ((t.base == 'f' || t.base == 'i') && t.n == 1 && rng_.chance(15)) {
    v.array = rng_.range(2, 4);
    std::string s = indent() + tn + " " + v.name + "[" + std::to_string(v.array) + "] = " + tn + "[" +
                    std::to_string(v.array) + "](";
    for (int k = 0; k < v.array; ++k) s += (k ? ", " : "") + value_for(v, depth);
    note("array");
    scopes_.back().push_back(v);
    return s + ");\n";
  }
  std::string s = indent();
  if (rng_.chance(10)) {
    s += "const ";
    v.writable = false;
    note("local const");
  }
  s += tn + " " + v.name + " = " + value_for(v, depth);
  scopes_.back().push_back(v);
  if (rng_.chance(15) && v.writable) {
    Var w{fresh("v"), t, v.exact, true, 0};
    s += ", " + w.name + " = " + value_for(w, depth);
    scopes_.back().push_back(w);
    note("several declarators");
  }
  note("declaration");
  return s + ";\n";
}

const Var* Generator::writable_var(std::function<bool(const Var&)> ok) {
  auto vars = visible([&](const Var& v) { return v.writable && (!ok || ok(v)); });
  if (vars.empty()) return nullptr;
  const Var* v = rng_.pick(vars);
  // The globals are the first scope (conservatively: the caller may not use `v` after all).
  for (const Var& g : scopes_[0])
    if (&g == v) writes_global_ = true;
  return v;
}

std::string Generator::target_of(const Var& v) {
  if (!v.array) return v.name;
  note("array element assignment");
  return v.name + "[" +
         (rng_.chance(50) ? std::to_string(rng_.range(0, v.array - 1))
                          : "clamp(" + gen_int({'i', 1}, 1).s + ", 0, " + std::to_string(v.array - 1) + ")") +
         "]";
}

std::string Generator::assignment(int depth) {
  const Var* v = writable_var();
  if (!v) return declaration(depth);
  Var element = *v;
  element.array = 0;
  const std::string target = target_of(*v);
  const Ty t = v->type;
  // Partial writes: swizzles, vector components, matrix columns, ray fields.
  if (t.base != 'm' && t.base != 'r' && t.n > 1 && rng_.chance(30)) {
    const int n = rng_.range(1, t.n);
    const std::string sw = swizzle(t.n, n, false);
    Var part{v->name, {t.base, n}, v->exact, true, 0};
    note("swizzle assignment");
    return indent() + target + "." + sw + " = " + value_for(part, depth) + ";\n";
  }
  if (t.base != 'm' && t.base != 'r' && t.n > 1 && rng_.chance(15)) {
    Var part{v->name, {t.base, 1}, v->exact, true, 0};
    note("vector component assignment");
    return indent() + target + "[" + std::to_string(rng_.range(0, t.n - 1)) +
           "] = " + value_for(part, depth) + ";\n";
  }
  if (t.base == 'm' && rng_.chance(40)) {
    note("matrix column assignment");
    return indent() + target + "[" + std::to_string(rng_.range(0, t.n - 1)) + "] = sin(" +
           bounded(gen_float({'f', t.n}, depth), 4).s + ");\n";
  }
  if (t.base == 'r' && rng_.chance(50)) {
    note("ray field assignment");
    return indent() + target + "." + (rng_.chance(50) ? "pos" : "dir") + " = " +
           bounded(gen_float({'f', 3}, depth), 8).s + ";\n";
  }
  if (t.base == 'i') {
    if (rng_.chance(20)) {
      note(rng_.chance(50) ? "increment" : "decrement");
      const bool pre = rng_.chance(50);
      const char* op = coverage_["increment"] >= coverage_["decrement"] ? "--" : "++";
      return indent() + (pre ? op + target : target + op) + ";\n";
    }
    const char* op = rng_.pick(
        std::vector<const char*>{"=", "+=", "-=", "*=", "&=", "|=", "^=", "<<=", ">>=", "%=", "/="});
    note(std::string("assignment ") + op);
    E e = gen_int(t, depth);
    std::string rhs = e.s;
    if (std::string(op) == "<<=" || std::string(op) == ">>=") rhs = "(" + e.s + " & 31)";
    if (std::string(op) == "%=" || std::string(op) == "/=") {
      // positive operands only: the target is masked first
      return indent() + target + " &= 65535;\n" + indent() + target + " " + op + " ((" + e.s +
             " & 7) + 1);\n";
    }
    return indent() + target + " " + op + " " + rhs + ";\n";
  }
  if (t.base == 'f' && !v->exact && loop_depth_ == 0 && rng_.chance(40)) {
    const char* op = rng_.pick(std::vector<const char*>{"+=", "-=", "*=", "/="});
    note(std::string("assignment ") + op);
    E e = bounded(gen_float(t.n > 1 && rng_.chance(30) ? Ty{'f', 1} : t, depth),
                  std::string(op) == "*=" ? 1 : 4);
    if (std::string(op) == "/=") return indent() + target + " /= abs(" + e.s + ") + 1.0;\n";
    return indent() + target + " " + op + " " + e.s + ";\n";
  }
  if (t.base == 'f' && rng_.chance(10)) {
    // a chained assignment to two variables of the same kind
    const Var* w = writable_var(
        [&](const Var& o) { return o.type == t && o.exact == v->exact && !o.array && o.name != v->name; });
    if (w && !v->array) {
      note("chained assignment");
      return indent() + v->name + " = " + w->name + " = " + value_for(*v, depth) + ";\n";
    }
  }
  note("assignment =");
  return indent() + target + " = " + value_for(element, depth) + ";\n";
}

std::string Generator::block(int depth, int statements) {
  std::string s;
  scopes_.emplace_back();
  ++indent_;
  for (int i = 0; i < statements; ++i) s += statement(depth);
  s += fold_scope();
  --indent_;
  scopes_.pop_back();
  return s;
}

// Adds what the innermost scope declared into the accumulator, so that every value matters.
std::string Generator::fold_scope() {
  if (!accumulating_) return "";
  std::string s;
  for (const Var& v : scopes_.back()) s += indent() + "acc += " + fold(v) + ";\n";
  return s;
}

std::string Generator::fold(const Var& v) {
  std::string x = v.array ? v.name + "[" + std::to_string(v.array - 1) + "]" : v.name;
  switch (v.type.base) {
    case 'f':
      if (v.type.n == 4) return "0.125 * " + x;
      if (v.type.n == 1) return "LtVec4(0.125 * " + x + ")";
      return "LtVec4(0.125 * " + x + (v.type.n == 2 ? ", 0.0, 1.0)" : ", 1.0)");
    case 'i': {
      std::string f = v.type.n == 1 ? "LtFloat(" + x + " & 255)"
                                    : "LtVec" + std::to_string(v.type.n) + "(" + x + " & 255)";
      return v.type.n == 1   ? "LtVec4(0.01 * " + f + ")"
             : v.type.n == 4 ? "0.01 * " + f
                             : "LtVec4(0.01 * " + f + (v.type.n == 2 ? ", 0.0, 0.0)" : ", 0.0)");
    }
    case 'b':
      if (v.type.n == 1) return "(" + x + " ? LtVec4(0.5) : LtVec4(-0.25))";
      return "LtVec4(" + std::string("LtVec") + std::to_string(v.type.n) + "(" + x + ")" +
             (v.type.n == 2   ? ", 0.0, 0.0)"
              : v.type.n == 3 ? ", 0.0)"
                              : ")");
    case 'm':
      return "LtVec4(" + x + "[0].xyz, " + x + "[1][1])";
    default:
      return "LtVec4(" + x + ".dir, " + x + ".pos.x)";
  }
}

std::string Generator::statement(int depth) {
  const int choice = rng_.range(0, depth < o_.max_block_depth ? 12 : 5);
  switch (choice) {
    case 0:
    case 1:
      return declaration(o_.max_expression_depth);
    case 2:
    case 3:
    case 4:
      return assignment(o_.max_expression_depth);
    case 5:
      return call_statement();
    case 6:
    case 7: {
      E c = gen_bool({'b', 1}, 2);
      note("if");
      std::string s = indent() + "if (" + c.s + ") {\n" + block(depth + 1, rng_.range(1, 3)) + indent() + "}";
      if (rng_.chance(50)) {
        note("else");
        s += " else {\n" + block(depth + 1, rng_.range(1, 3)) + indent() + "}";
      }
      return s + "\n";
    }
    case 8:
    case 9: {
      const std::string i = fresh("i");
      const int n = rng_.range(1, 4);
      note("for");
      std::string s = indent() + "for (LtInt " + i + " = 0; " + i + " < " + std::to_string(n) + "; " +
                      (rng_.chance(50) ? "++" + i : i + "++") + ") {\n";
      scopes_.emplace_back();
      scopes_.back().push_back({i, {'i', 1}, true, false, 0});
      ++loop_depth_;
      s += loop_exit() + block(depth + 1, rng_.range(1, 3));
      --loop_depth_;
      scopes_.pop_back();
      return s + indent() + "}\n";
    }
    case 10: {
      const std::string w = fresh("w");
      const int n = rng_.range(1, 3);
      const bool dowhile = rng_.chance(40);
      note(dowhile ? "do-while" : "while");
      std::string s = indent() + "LtInt " + w + " = 0;\n";
      s += indent() + (dowhile ? std::string("do {\n") : "while (" + w + " < " + std::to_string(n) + ") {\n");
      s += indent() + "  " + w + " += 1;\n";
      scopes_.emplace_back();
      scopes_.back().push_back({w, {'i', 1}, true, false, 0});
      ++loop_depth_;
      s += loop_exit() + block(depth + 1, rng_.range(1, 2));
      --loop_depth_;
      scopes_.pop_back();
      s += indent() + "}" + (dowhile ? " while (" + w + " < " + std::to_string(n) + ");\n" : "\n");
      return s;
    }
    case 11: {
      note("block");
      return indent() + "{\n" + block(depth + 1, rng_.range(1, 3)) + indent() + "}\n";
    }
    default: {
      if (early_return_.empty()) return assignment(o_.max_expression_depth);
      E c = gen_bool({'b', 1}, 2);
      note("early return");
      return indent() + "if (" + c.s + ") return " + early_return_ + ";\n";
    }
  }
}

std::string Generator::loop_exit() {
  if (!rng_.chance(40)) return "";
  E c = gen_bool({'b', 1}, 1);
  const bool brk = rng_.chance(50);
  note(brk ? "break" : "continue");
  return indent() + "  if (" + c.s + ") " + (brk ? "break" : "continue") + ";\n";
}

// A call of a helper with out/inout parameters or side effects, as a statement.
std::string Generator::call_statement() {
  std::vector<const Function*> fs;
  for (const Function& f : functions_) fs.push_back(&f);
  if (fs.empty()) return assignment(o_.max_expression_depth);
  const Function* f = rng_.pick(fs);
  if (!f->pure) writes_global_ = true;  // perhaps only an `out` argument: conservatively
  std::string args;
  for (size_t i = 0; i < f->params.size(); ++i) {
    std::string a;
    if (f->qualifiers[i] == 0) {
      a = gen(f->params[i], true, 2).s;
    } else {
      // out/inout: a variable of exactly the parameter's type that may take any value of it
      const Var* v = writable_var([&](const Var& o) {
        return o.type == f->params[i] && !o.array && (o.type.base != 'f' || !o.exact);
      });
      if (!v) return assignment(o_.max_expression_depth);
      a = v->name;
      // A field stands for its whole struct in the evaluation-order rule (docs/language.md).
      for (size_t j = 0; j < i; ++j)
        if (args.find(root_name(v->name)) != std::string::npos) return assignment(o_.max_expression_depth);
    }
    args += (i ? ", " : "") + a;
  }
  note("call statement");
  if (!f->is_void) {
    const Var* v = writable_var(
        [&](const Var& o) { return o.type == f->result && !o.array && (o.type.base != 'f' || !o.exact); });
    if (v && args.find(root_name(v->name)) == std::string::npos)
      return indent() + v->name + " = " + f->name + "(" + args + ");\n";
  }
  return indent() + f->name + "(" + args + ");\n";
}

}  // namespace lightshop::difftest::generate
