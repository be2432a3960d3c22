// Generated expressions: literals, variable references, exact (integer-valued) arithmetic,
// swizzles, colours, rays, conditions and calls of pure helpers.
#include "generator_impl.h"

namespace lightshop::difftest::generate {

std::string Generator::float_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

E Generator::float_literal() {
  const int k = rng_.range(-24, 24);
  E e{float_text(k / 4.0), true, std::abs(k / 4.0), 2};
  if (k % 4 == 0 && rng_.chance(15)) {
    e.s = std::to_string(k / 4);  // an integer literal where a float is expected
    note("implicit int to float");
  } else if (rng_.chance(10)) {
    e.s += "f";
    note("float literal suffix");
  }
  return e;
}

E Generator::literal(Ty t) {
  if (t.base == 'f' && t.n == 1) return float_literal();
  if (t.base == 'i' && t.n == 1) {
    const int v = rng_.range(-9, 9);
    if (v >= 0 && rng_.chance(10)) {
      note("hex literal");
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%X", v);
      return {buf, true, 9, 0};
    }
    return {v < 0 ? "-" + std::to_string(-v) : std::to_string(v), true, 9, 0};
  }
  if (t.base == 'b' && t.n == 1) return {rng_.chance(50) ? "true" : "false", true, 1, 0};
  // Vectors: a constructor of literals (or one broadcast scalar).
  Ty s{t.base, 1};
  if (rng_.chance(25)) {
    E one = literal(s);
    note("constructor broadcast");
    return {type_name(t) + "(" + one.s + ")", true, one.bound, one.frac};
  }
  E all{type_name(t) + "(", true, 0, 0};
  for (int k = 0; k < t.n; ++k) {
    E c = literal(s);
    all.s += (k ? ", " : "") + c.s;
    all.bound = std::max(all.bound, c.bound);
    all.frac = std::max(all.frac, c.frac);
  }
  all.s += ")";
  return all;
}

std::vector<const Var*> Generator::visible(std::function<bool(const Var&)> ok) const {
  std::vector<const Var*> out;
  for (const auto& scope : scopes_)
    for (const Var& v : scope)
      if (ok(v)) out.push_back(&v);
  return out;
}

E Generator::gen(Ty t, bool exact, int depth) {
  if (t.base == 'i') return gen_int(t, depth);
  if (t.base == 'b') return gen_bool(t, depth);
  if (t.base == 'm') return gen_matrix(t.n, depth);
  if (t.base == 'r') return gen_ray(depth);
  return exact ? gen_exact(t, depth) : gen_float(t, depth);
}

E Generator::bounded(E e, double limit) {
  if (e.bound <= limit) return e;
  note("clamp (bound)");
  return {"clamp(" + e.s + ", " + float_text(-limit) + ", " + float_text(limit) + ")", e.exact, limit,
          e.frac};
}

E Generator::var_ref(Ty t, bool exact) {
  auto vars = visible([&](const Var& v) { return v.type == t && (!exact || v.exact); });
  if (vars.empty()) return {"", false, 0, 0};
  const Var* v = rng_.pick(vars);
  note("variable read");
  if (v->name.find('.') != std::string::npos) note("struct field");
  E e{v->name, v->exact, 64.0, v->exact ? 4 : 0};
  if (t.base != 'f') e.bound = t.base == 'i' ? 2147483648.0 : 1;
  if (v->array) {
    const int i = rng_.range(0, v->array - 1);
    if (rng_.chance(50)) {
      e.s += "[" + std::to_string(i) + "]";
    } else {
      E idx = gen_int({'i', 1}, 1);
      e.s += "[clamp(" + idx.s + ", 0, " + std::to_string(v->array - 1) + ")]";
      note("run-time index");
    }
    note("array index");
  }
  return e;
}

E Generator::var_or_literal(Ty t) {
  E v = var_ref(t, true);
  return v.s.empty() ? literal(t) : v;
}

// Exact float scalars and vectors.
E Generator::gen_exact(Ty t, int depth) {
  if (t.n > 1) {
    const int choice = rng_.range(0, depth > 0 ? 7 : 2);
    switch (choice) {
      case 0:
        return literal(t);
      case 1: {
        E v = var_ref(t, true);
        if (!v.s.empty()) return v;
        if (t.n == 2 && rng_.chance(25)) {
          // Lens cells: centres (2k + 1) / 2^b - 1, b <= 6.
          note("LiLensSample");
          return {
              "LiLensSample(" + gen_int({'i', 1}, depth - 1).s + ", " + gen_int({'i', 1}, depth - 1).s + ")",
              true, 1, 7};
        }
        if (t.n == 2 && rng_.chance(25)) {
          // 24-bit fractions in [0, 1): exact floats, the same bits everywhere.
          note("LiRandom2");
          return {"LiRandom2(" + pixel() + ", " + gen_int({'i', 1}, depth - 1).s + ")", true, 1, 24};
        }
        if (t.n == 2) {
          note("currentPixel");
          return {pixel(), true, 16.5, 2};
        }
        return literal(t);
      }
      case 2: {  // swizzle of a wider or equal exact vector
        const int from = rng_.range(std::max(2, t.n), 4);
        E base = from == 2 && rng_.chance(60) ? E{pixel(), true, 16.5, 2} : gen_exact({'f', from}, depth - 1);
        note("swizzle");
        return {"(" + base.s + ")." + swizzle(from, t.n, true), true, base.bound, base.frac};
      }
      case 3: {  // constructor from parts
        std::string s = type_name(t) + "(";
        E all{"", true, 0, 0};
        int k = 0;
        while (k < t.n) {
          const int part = rng_.range(1, t.n - k);
          E c = gen_exact({'f', part}, depth - 1);
          s += (k ? ", " : "") + c.s;
          all.bound = std::max(all.bound, c.bound);
          all.frac = std::max(all.frac, c.frac);
          k += part;
        }
        note("constructor");
        all.s = s + ")";
        return all;
      }
      case 4: {  // conversion from an integer vector
        E i = gen_int({'i', t.n}, depth - 1);
        note("ivec to vec");
        return {type_name(t) + "(clamp(" + i.s + ", -64, 64))", true, 64, 0};
      }
      default:
        break;
    }
  }
  const int choice = rng_.range(0, depth > 0 ? 14 : 3);
  switch (choice) {
    case 0:
      return t.n == 1 ? float_literal() : literal(t);
    case 1: {
      E v = var_ref(t, true);
      return v.s.empty() ? (t.n == 1 ? float_literal() : literal(t)) : v;
    }
    case 2:
      if (t.n == 1 && rng_.chance(20)) {
        note("LiRandom");
        return {"LiRandom(" + pixel() + ", " + gen_int({'i', 1}, depth - 1).s + ")", true, 1, 24};
      }
      if (t.n == 1) {
        note("currentPixel");
        return {"(" + pixel() + ")." + (rng_.chance(50) ? "x" : "y"), true, 16.5, 2};
      }
      return literal(t);
    case 3:
      if (t.n == 1 && rng_.chance(50)) {
        note("LiResolution");
        return {std::string("LiResolution().") + (rng_.chance(50) ? "x" : "y"), true, 16, 0};
      }
      if (t.n == 1 && rng_.chance(50)) {
        note("LiTime");
        return {"LiTime()", true, 2, 2};
      }
      if (t.n == 1) {
        note("LiMouse");
        return {"LiMouse()." + std::string(1, "xyzw"[rng_.range(0, 3)]), true, 16, 1};
      }
      return literal(t);
    case 4:
    case 5:
    case 6: {  // + - *
      E a = gen_exact(t, depth - 1);
      E b = rng_.chance(30) && t.n > 1 ? gen_exact({'f', 1}, depth - 1) : gen_exact(t, depth - 1);
      const char* op = rng_.pick(std::vector<const char*>{"+", "-", "*"});
      E r{"(" + a.s + " " + op + " " + b.s + ")", true, 0, 0};
      if (op[0] == '*') {
        r.bound = a.bound * b.bound;
        r.frac = a.frac + b.frac;
      } else {
        r.bound = a.bound + b.bound;
        r.frac = std::max(a.frac, b.frac);
      }
      note(std::string("operator ") + op);
      if (bits(r) > 22 || r.bound > 4096) return a;
      return r;
    }
    case 7: {  // rounding functions
      E a = gen_exact(t, depth - 1);
      const char* f = rng_.pick(
          std::vector<const char*>{"floor", "ceil", "trunc", "round", "roundEven", "fract", "abs", "sign"});
      note(f);
      E r{std::string(f) + "(" + a.s + ")", true, a.bound + 1, 0};
      if (std::string(f) == "fract") r = {r.s, true, 1, a.frac};
      if (std::string(f) == "abs") r.frac = a.frac;
      if (std::string(f) == "sign") r.bound = 1;
      return r;
    }
    case 8: {  // min / max / clamp
      E a = gen_exact(t, depth - 1);
      E b = gen_exact(rng_.chance(30) ? Ty{'f', 1} : t, depth - 1);
      if (rng_.chance(40)) {
        note("clamp");
        return {"clamp(" + a.s + ", -2.5, 3.75)", true, 3.75, std::max(a.frac, 2)};
      }
      const char* f = rng_.chance(50) ? "min" : "max";
      note(f);
      return {std::string(f) + "(" + a.s + ", " + b.s + ")", true, std::max(a.bound, b.bound),
              std::max(a.frac, b.frac)};
    }
    case 9: {  // mod by a power of two
      E a = gen_exact(t, depth - 1);
      const char* m = rng_.pick(std::vector<const char*>{"0.5", "1.0", "2.0", "4.0"});
      note("mod");
      E r{"mod(" + a.s + ", " + m + ")", true, 4, a.frac + 1};
      return bits(r) > 22 ? a : r;
    }
    case 10: {  // step and a boolean select
      E a = gen_exact(t, depth - 1);
      E edge = gen_exact(rng_.chance(50) ? Ty{'f', 1} : t, depth - 1);
      note("step");
      return {"step(" + edge.s + ", " + a.s + ")", true, 1, 0};
    }
    case 11: {
      E c = gen_bool({'b', 1}, depth - 1);
      E a = gen_exact(t, depth - 1), b = gen_exact(t, depth - 1);
      note("ternary");
      return {"(" + c.s + " ? " + a.s + " : " + b.s + ")", true, std::max(a.bound, b.bound),
              std::max(a.frac, b.frac)};
    }
    case 12: {
      if (t.n == 1) {
        E i = gen_int({'i', 1}, depth - 1);
        note("int to float");
        return {"LtFloat(clamp(" + i.s + ", -100, 100))", true, 100, 0};
      }
      E a = gen_exact(t, depth - 1), b = gen_exact(t, depth - 1);
      E c = gen_bool({'b', t.n}, depth - 1);
      note("mix");
      return {"mix(" + a.s + ", " + b.s + ", " + c.s + ")", true, std::max(a.bound, b.bound),
              std::max(a.frac, b.frac)};
    }
    case 13: {
      E a = gen_exact(t, depth - 1);
      note("unary -");
      return {"-" + paren(a.s), true, a.bound, a.frac};
    }
    default: {
      if (t.n == 1) {  // a component of an exact vector
        E v = gen_exact({'f', rng_.range(2, 4)}, depth - 1);
        note("vector index");
        return {"(" + v.s + ")[" + std::to_string(rng_.range(0, 1)) + "]", true, v.bound, v.frac};
      }
      return literal(t);
    }
  }
}

std::string Generator::swizzle(int from, int n, bool allow_repeat) {
  const char* set = kSwizzle[rng_.range(0, 2)];
  std::string s;
  std::vector<int> order = {0, 1, 2, 3};
  for (int k = 0; k < n; ++k) {
    int c = allow_repeat ? rng_.range(0, from - 1) : order[size_t(k)];
    s += set[c];
  }
  if (!allow_repeat) {
    // a permutation of distinct components within `from`
    std::vector<int> pool;
    for (int c = 0; c < from; ++c) pool.push_back(c);
    for (int k = 0; k < static_cast<int>(pool.size()); ++k)
      std::swap(pool[size_t(k)], pool[size_t(rng_.range(k, static_cast<int>(pool.size()) - 1))]);
    s.clear();
    for (int k = 0; k < n; ++k) s += set[pool[size_t(k)]];
  }
  return s;
}

// LtColor / LtVec4 from the library: samples and compositing.
E Generator::gen_color(int depth) {
  if (depth > 0 && rng_.chance(40)) {
    const char* f =
        rng_.pick(std::vector<const char*>{"LiOver", "LiIn", "LiOut", "LiAtop", "LiXor", "LiPlus"});
    note(f);
    E a = gen_color(depth - 1), b = gen_color(depth - 1);
    return {std::string(f) + "(" + a.s + ", " + b.s + ")", false, 4, 0};
  }
  if (depth > 0 && rng_.chance(10)) {
    // Depths exact, so that both sides sort alike (equal ones keep their order on both).
    note("LiOverByDepth");
    const int n = rng_.range(2, 4);
    std::string s = "LiOverByDepth(";
    for (int k = 0; k < n; ++k)
      s += (k ? ", " : "") + gen_color(depth - 1).s + ", " + gen_exact({'f', 1}, 0).s;
    return {s + ")", false, 4, 0};
  }
  note("LiSampleLF");
  return {"LiSampleLF(" + std::string(rng_.chance(50) ? "cards" : "0") + ", " + sampling_ray(depth) + ")",
          false, 1, 0};
}

// Rays that meet the cards' planes well away from parallel.
std::string Generator::sampling_ray(int depth) {
  note("LiGetRay");
  E lens = gen_exact({'f', 2}, 1);
  std::string ray = "LiGetRay(" + std::string(rng_.chance(50) ? "view" : "0") + ", " + pixel() + ", clamp(" +
                    lens.s + ", -1.0, 1.0))";
  if (depth > 0 && rng_.chance(30)) {
    note("LiWarpRay");
    E m = gen_matrix(3, depth - 1);
    ray = "LiWarpRay(LtMat4(LtMat3(1.0) + 0.0625 * " + m.s + "), " + ray + ")";
  }
  return ray;
}

E Generator::gen_ray(int depth) {
  const int choice = rng_.range(0, 4);
  if (choice == 0) {
    E v = var_ref({'r', 1}, false);
    if (!v.s.empty()) return v;
  }
  if (choice == 1) {
    note("ray constructor");
    E p = gen_float({'f', 3}, depth - 1), d = gen_float({'f', 3}, depth - 1);
    return {"LtRay(" + p.s + ", " + d.s + ")", false, std::max(p.bound, d.bound), 0};
  }
  if (choice == 2) {
    note("LiWarpRayLookup");
    return {"LiWarpRayLookup(" + std::string(rng_.chance(50) ? "ball" : "1") + ", LiGetRay(ballcam, " +
                pixel() + ", LtVec2(0.0)))",
            false, 4, 0};
  }
  return {sampling_ray(depth), false, 2, 0};
}

E Generator::gen_bool(Ty t, int depth) {
  if (t.n > 1) {
    const int choice = rng_.range(0, depth > 0 ? 4 : 0);
    switch (choice) {
      case 1: {
        E a = gen_exact({'f', t.n}, depth - 1), b = gen_exact({'f', t.n}, depth - 1);
        const char* f = rng_.pick(std::vector<const char*>{"lessThan", "lessThanEqual", "greaterThan",
                                                           "greaterThanEqual", "equal", "notEqual"});
        note(f);
        return {std::string(f) + "(" + a.s + ", " + b.s + ")", true, 1, 0};
      }
      case 2: {
        E a = gen_int({'i', t.n}, depth - 1), b = gen_int({'i', t.n}, depth - 1);
        const char* f =
            rng_.pick(std::vector<const char*>{"lessThan", "equal", "notEqual", "greaterThanEqual"});
        note(f);
        return {std::string(f) + "(" + a.s + ", " + b.s + ")", true, 1, 0};
      }
      case 3: {
        E a = gen_bool(t, depth - 1);
        note("not");
        return {"not(" + a.s + ")", true, 1, 0};
      }
      case 4: {
        E a = gen_float({'f', t.n}, depth - 1);
        const char* f = rng_.chance(50) ? "isnan" : "isinf";
        note(f);
        return {std::string(f) + "(" + a.s + ")", true, 1, 0};
      }
      default:
        return var_or_literal(t);
    }
  }
  const int choice = rng_.range(0, depth > 0 ? 11 : 1);
  switch (choice) {
    case 0:
      return literal(t);
    case 1:
      return var_or_literal(t);
    case 2:
    case 3: {
      E a = gen_exact({'f', 1}, depth - 1), b = gen_exact({'f', 1}, depth - 1);
      const char* op = rng_.pick(std::vector<const char*>{"<", ">", "<=", ">=", "==", "!="});
      note(std::string("comparison ") + op);
      return {"(" + a.s + " " + op + " " + b.s + ")", true, 1, 0};
    }
    case 4: {
      E a = gen_int({'i', 1}, depth - 1), b = gen_int({'i', 1}, depth - 1);
      const char* op = rng_.pick(std::vector<const char*>{"<", ">", "<=", ">=", "==", "!="});
      note(std::string("int comparison ") + op);
      return {"(" + a.s + " " + op + " " + b.s + ")", true, 1, 0};
    }
    case 5: {
      E a = gen_bool(t, depth - 1), b = gen_bool(t, depth - 1);
      const char* op = rng_.pick(std::vector<const char*>{"&&", "||", "^^"});
      note(std::string("operator ") + op);
      return {"(" + a.s + " " + op + " " + b.s + ")", true, 1, 0};
    }
    case 6: {
      E a = gen_bool(t, depth - 1);
      note("operator !");
      return {"!" + paren(a.s), true, 1, 0};
    }
    case 7: {
      const int n = rng_.range(2, 4);
      E v = gen_bool({'b', n}, depth - 1);
      const char* f = rng_.chance(50) ? "any" : "all";
      note(f);
      return {std::string(f) + "(" + v.s + ")", true, 1, 0};
    }
    case 8: {
      const int n = rng_.range(2, 4);
      E a = gen_exact({'f', n}, depth - 1);
      note("vector == scalar");
      return {"(" + a.s + (rng_.chance(50) ? " == " : " != ") + gen_exact({'f', 1}, depth - 1).s + ")", true,
              1, 0};
    }
    case 9: {
      note("LiKeyDown");
      return {"LiKeyDown(" + std::string(rng_.chance(50) ? "LI_KEY_A" : "66") + ")", true, 1, 0};
    }
    case 10: {
      E a = gen_int({'i', 1}, depth - 1);
      note("int to bool");
      return {"LtBool(" + a.s + ")", true, 1, 0};
    }
    default: {
      E call = call_pure(t, depth);
      if (!call.s.empty()) return call;
      E a = gen_int({'i', 2}, depth - 1), b = gen_int({'i', 2}, depth - 1);
      note("vector == vector");
      return {"(" + a.s + " == " + b.s + ")", true, 1, 0};
    }
  }
}

// A call of a pure helper function returning `t` (empty when none does).
E Generator::call_pure(Ty t, int depth) {
  std::vector<const Function*> fs;
  for (const Function& f : functions_)
    if (f.pure && !f.is_void && f.result == t) fs.push_back(&f);
  if (fs.empty()) return {"", false, 0, 0};
  const Function* f = rng_.pick(fs);
  note("user function call");
  std::string s = f->name + "(";
  for (size_t i = 0; i < f->params.size(); ++i) s += (i ? ", " : "") + gen(f->params[i], true, depth - 1).s;
  return {s + ")", t.base != 'f', 64, 0};
}

}  // namespace lightshop::difftest::generate
