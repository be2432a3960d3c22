// Generated float, matrix and int expressions, each with a bound on its value.
#include "generator_impl.h"

namespace lightshop::difftest::generate {

// Approximate floats: anything continuous, on a domain where it is defined.
E Generator::gen_float(Ty t, int depth) {
  if (depth <= 0 || rng_.chance(15)) {
    if (rng_.chance(50)) {
      E v = var_ref(t, false);
      if (!v.s.empty()) return v;
    }
    return gen_exact(t, 0);
  }
  const int choice = rng_.range(0, 19);
  E a = gen_float(t, depth - 1);
  switch (choice) {
    case 0: {
      const char* f = rng_.pick(std::vector<const char*>{"sin", "cos", "tanh", "atan"});
      note(f);
      // A periodic function passes its argument's absolute error on whole: an approximate
      // argument as large as 43 (pow's few ulps are 1e-5 of it) would come out 0.004 apart
      // (seed 336). Its arguments stay within ±4, where the error stays that of a small value.
      if (f[0] == 's' || f[0] == 'c') a = bounded(a, 4);
      return {std::string(f) + "(" + a.s + ")", false, 1.6, 0};
    }
    case 1: {
      const char* f = rng_.pick(std::vector<const char*>{"asin", "acos"});
      note(f);
      note("clamp");
      // Within ±0.875, where the slope is at most 2.1: near ±1 it grows without bound, and an
      // approximate argument (a sample's 8-bit filtering) 0.001 below 1 took acos 0.045 away
      // from the exact result (seed 306564).
      return {std::string(f) + "(clamp(" + a.s + ", -0.875, 0.875))", false, 2.7, 0};
    }
    case 2: {
      note("tan");
      return {"tan(clamp(" + a.s + ", -1.25, 1.25))", false, 3.1, 0};
    }
    case 3: {
      const char* f = rng_.pick(std::vector<const char*>{"sinh", "cosh", "exp", "exp2"});
      note(f);
      return {std::string(f) + "(clamp(" + a.s + ", -3.0, 3.0))", false, 20.1, 0};
    }
    case 4: {
      const char* f = rng_.pick(std::vector<const char*>{"log", "log2", "sqrt", "inversesqrt"});
      note(f);
      note("abs");
      return {std::string(f) + "(abs(" + a.s + ") + 0.5)", false, 8, 0};
    }
    case 5: {
      const char* f = rng_.pick(std::vector<const char*>{"asinh", "acosh", "atanh"});
      note(f);
      // acosh from 1.125, atanh within ±0.875: where their slopes stay below 2.1 (at 1 and ±1
      // they grow without bound, as asin's and acos's do).
      std::string arg = std::string(f) == "acosh"   ? "abs(" + a.s + ") + 1.125"
                        : std::string(f) == "atanh" ? "clamp(" + a.s + ", -0.875, 0.875)"
                                                    : a.s;
      return {std::string(f) + "(" + arg + ")", false, 5.2, 0};
    }
    case 6: {
      note("pow");
      // The exponent is exact: an approximate one passes its error on multiplied by the
      // result and log(base) (llvmpipe's asin is 2e-4 off; pow(4.75, asin(x)) took it to 3e-3
      // after a few sums, seed 336 before this rule). The base's relative error only doubles.
      E b = gen_exact(t, depth - 1);
      return {"pow(abs(" + a.s + ") + 0.5, clamp(" + b.s + ", -2.0, 2.0))", false, 4500, 0};
    }
    case 7:
    case 8: {
      E b = rng_.chance(30) && t.n > 1 ? gen_float({'f', 1}, depth - 1) : gen_float(t, depth - 1);
      const char* op = rng_.pick(std::vector<const char*>{"+", "-", "*", "/"});
      note(std::string("operator ") + op);
      if (op[0] == '/') return bounded({"(" + a.s + " / (abs(" + b.s + ") + 1.0))", false, a.bound, 0});
      return bounded({"(" + a.s + " " + op + " " + b.s + ")", false,
                      op[0] == '*' ? a.bound * b.bound : a.bound + b.bound, 0});
    }
    case 9: {
      const char* f = rng_.pick(std::vector<const char*>{"radians", "degrees"});
      note(f);
      return bounded({std::string(f) + "(" + a.s + ")", false, a.bound * 57.3, 0});
    }
    case 10: {
      E b = gen_float(t, depth - 1);
      note("mix");
      return {"mix(" + a.s + ", " + b.s + ", " +
                  (rng_.chance(50) ? "0.25" : "clamp(" + gen_float({'f', 1}, depth - 1).s + ", 0.0, 1.0)") +
                  ")",
              false, std::max(a.bound, b.bound), 0};
    }
    case 11: {
      note("smoothstep");
      if (rng_.chance(50)) return {"smoothstep(-1.0, 2.0, " + a.s + ")", false, 1, 0};
      note("vector smoothstep edges");
      return {"smoothstep(" + type_name(t) + "(-2.0), " + type_name(t) + "(1.5), " + a.s + ")", false, 1, 0};
    }
    case 12: {  // geometric functions to a scalar
      if (t.n != 1) break;
      const int n = rng_.range(2, 4);
      E v = gen_float({'f', n}, depth - 1), w = gen_float({'f', n}, depth - 1);
      const char* f = rng_.pick(std::vector<const char*>{"length", "distance", "dot"});
      note(f);
      std::string args = std::string(f) == "length" ? v.s : v.s + ", " + w.s;
      return bounded({std::string(f) + "(" + args + ")", false, 4 * v.bound * std::max(1.0, w.bound), 0});
    }
    case 13: {  // geometric functions to a vector
      if (t.n == 1) break;
      E b = gen_float(t, depth - 1), c = gen_float(t, depth - 1);
      const std::string na = "normalize(abs(" + a.s + ") + 0.5)";
      const std::string nb = "normalize(abs(" + b.s + ") + 0.25)";
      switch (rng_.range(0, 4)) {
        case 0:
          note("normalize");
          return {na, false, 1, 0};
        case 1:
          note("reflect");
          return {"reflect(" + na + ", " + nb + ")", false, 3, 0};
        case 2:
          note("refract");
          return {"refract(" + na + ", " + nb + ", 0.625)", false, 3, 0};
        case 3: {
          // faceforward is discontinuous where dot(Nref, I) is 0: both come exact, so that the
          // sign of the dot product is the same everywhere (seed 310470 had a camera ray for I).
          note("faceforward");
          E i = gen_exact(t, depth - 1), nref = gen_exact(t, depth - 1);
          return {"faceforward(" + a.s + ", " + i.s + ", " + nref.s + ")", false, a.bound, 0};
        }
        default:
          if (t.n == 3) {
            note("cross");
            return bounded({"cross(" + a.s + ", " + b.s + ")", false, 2 * a.bound * b.bound, 0});
          }
          note("normalize");
          return {na, false, 1, 0};
      }
    }
    case 14: {  // matrices
      if (t.n == 3 || t.n == 4) {
        E m = gen_matrix(t.n, depth - 1);
        note(rng_.chance(50) ? "matrix * vector" : "vector * matrix");
        const bool left = coverage_["matrix * vector"] >= coverage_["vector * matrix"];
        std::string s = left ? "(" + m.s + " * " + a.s + ")" : "(" + a.s + " * " + m.s + ")";
        return bounded({s, false, m.bound * a.bound * t.n, 0});
      }
      if (t.n == 1) {
        E m = gen_matrix(rng_.range(3, 4), depth - 1);
        note("determinant");
        return {"determinant(" + m.s + ")", false, 30, 0};
      }
      break;
    }
    case 15: {  // user functions
      E call = call_pure(t, depth);
      if (!call.s.empty()) return call;
      break;
    }
    case 16: {  // ray fields, library results
      if (t.n == 3) {
        E r = gen_ray(depth - 1);
        note("ray field");
        return {"(" + r.s + ")." + (rng_.chance(50) ? "pos" : "dir"), false, 8, 0};
      }
      if (t.n == 4) return gen_color(depth);
      if (t.n == 1 && rng_.chance(25)) {
        // The flat light field's depth: a plane 1 from the cameras, met by every such ray within
        // a few units.
        note("LiSampleDepth");
        return {
            "LiSampleDepth(" + std::string(rng_.chance(50) ? "flat" : "2") + ", " + sampling_ray(depth) + ")",
            false, 8, 0};
      }
      if (t.n == 1) {
        E c = gen_color(depth);
        note("swizzle");
        return {"(" + c.s + ")." + swizzle(4, 1, true), false, c.bound, 0};
      }
      break;
    }
    case 17: {  // swizzle of an approximate vector
      const int from = rng_.range(std::max(2, t.n), 4);
      E v = gen_float({'f', from}, depth - 1);
      note("swizzle");
      return {"(" + v.s + ")." + swizzle(from, t.n, true), false, v.bound, 0};
    }
    case 18: {
      E c = gen_bool({'b', 1}, depth - 1);
      E b = gen_float(t, depth - 1);
      note("ternary");
      return {"(" + c.s + " ? " + a.s + " : " + b.s + ")", false, std::max(a.bound, b.bound), 0};
    }
    default: {
      if (t.n > 1) {  // constructor from approximate parts
        std::string s = type_name(t) + "(";
        double bound = 0;
        int k = 0;
        while (k < t.n) {
          const int part = rng_.range(1, t.n - k);
          E c = gen_float({'f', part}, depth - 1);
          s += (k ? ", " : "") + c.s;
          bound = std::max(bound, c.bound);
          k += part;
        }
        note("constructor");
        return {s + ")", false, bound, 0};
      }
      note("unary -");
      return {"-" + paren(a.s), false, a.bound, 0};
    }
  }
  return a;
}

// Matrices with entries bounded by 1 (or small multiples).
E Generator::gen_matrix(int n, int depth) {
  const std::string name = n == 3 ? "LtMat3" : "LtMat4";
  const int choice = depth > 0 ? rng_.range(0, 9) : rng_.range(0, 1);
  switch (choice) {
    case 0: {
      E v = var_ref({'m', n}, false);
      if (!v.s.empty()) return v;
      note("matrix diagonal constructor");
      return {name + "(" + float_text(rng_.range(-4, 4) / 4.0) + ")", false, 1, 0};
    }
    case 1: {  // columns from sin/cos of vectors
      std::string s = name + "(";
      for (int c = 0; c < n; ++c) {
        E v = bounded(gen_float({'f', n}, depth - 1), 4);  // see sin and cos in gen_float
        s += (c ? ", " : "") + std::string(rng_.chance(50) ? "sin(" : "cos(") + v.s + ")";
      }
      note("matrix constructor");
      return {s + ")", false, 1, 0};
    }
    case 2: {
      E a = gen_matrix(n, depth - 1), b = gen_matrix(n, depth - 1);
      note("matrix * matrix");
      E r{"(" + a.s + " * " + b.s + ")", false, a.bound * b.bound * n, 0};
      return r.bound > 16 ? a : r;
    }
    case 3: {
      E a = gen_matrix(n, depth - 1);
      note("transpose");
      return {"transpose(" + a.s + ")", false, a.bound, 0};
    }
    case 4: {
      E a = gen_matrix(n, depth - 1);
      note("inverse");
      // diagonally dominant: 4 on the diagonal against off-diagonal sums of at most 3
      if (a.bound > 1) return a;
      return {"inverse(" + name + "(4.0) + " + a.s + ")", false, 1, 0};
    }
    case 5: {
      E a = gen_matrix(n, depth - 1), b = gen_matrix(n, depth - 1);
      note("matrixCompMult");
      return {"matrixCompMult(" + a.s + ", " + b.s + ")", false, a.bound * b.bound, 0};
    }
    case 6: {
      E a = bounded(gen_float({'f', n}, depth - 1), 4), b = bounded(gen_float({'f', n}, depth - 1), 4);
      note("outerProduct");
      return {"outerProduct(sin(" + a.s + "), cos(" + b.s + "))", false, 1, 0};
    }
    case 7: {
      E a = gen_matrix(n == 3 ? 4 : 3, depth - 1);
      note(n == 3 ? "mat3 from mat4" : "mat4 from mat3");
      return {name + "(" + a.s + ")", false, a.bound, 0};
    }
    case 8: {
      E a = gen_matrix(n, depth - 1), b = gen_matrix(n, depth - 1);
      const char* op = rng_.chance(50) ? "+" : "-";
      note(std::string("matrix ") + op);
      return {"(" + a.s + " " + op + " " + b.s + ")", false, a.bound + b.bound, 0};
    }
    default: {
      E a = gen_matrix(n, depth - 1);
      note("matrix * scalar");
      return {"(" + a.s + " * 0.5)", false, a.bound * 0.5, 0};
    }
  }
}

// abs, sign, min, max or clamp of int operands of type `t`.
E Generator::int_function(Ty t, int depth) {
  E a = gen_int(t, depth - 1);
  const char* f = rng_.pick(std::vector<const char*>{"abs", "sign", "min", "max", "clamp"});
  note(std::string("int ") + f);
  std::string s = std::string(f) == "min" || std::string(f) == "max"
                      ? std::string(f) + "(" + a.s + ", " + gen_int(t, depth - 1).s + ")"
                  : std::string(f) == "clamp" ? "clamp(" + a.s + ", -5, 7)"
                                              : std::string(f) + "(" + a.s + ")";
  return {s, true, 2147483648.0, 0};
}

// An arithmetic or bitwise operator over two int operands (wrapping, so unbounded).
E Generator::int_operator(const E& a, const E& b) {
  const char* op = rng_.pick(std::vector<const char*>{"+", "-", "*", "&", "|", "^"});
  note(std::string("int operator ") + op);
  return {"(" + a.s + " " + op + " " + b.s + ")", true, 2147483648.0, 0};
}

E Generator::gen_int(Ty t, int depth) {
  // Choices 0 and 1 (a literal, a variable) are open to every shape; at depth 0 nothing else is.
  const int choice = t.n > 1 ? rng_.range(0, depth > 0 ? 5 : 1) : rng_.range(0, depth > 0 ? 15 : 2);
  if (choice == 0) return literal(t);
  if (choice == 1) return var_or_literal(t);
  if (t.n > 1) {
    switch (choice) {
      case 2: {
        E f = gen_exact({'f', t.n}, depth - 1);
        note("vec to ivec");
        return {type_name(t) + "(" + f.s + ")", true, f.bound, 0};
      }
      case 3: {
        E a = gen_int(t, depth - 1), b = gen_int(rng_.chance(30) ? Ty{'i', 1} : t, depth - 1);
        return int_operator(a, b);
      }
      case 4:
        return int_function(t, depth);
      default: {
        E a = gen_int({'i', std::min(4, t.n + rng_.range(0, 4 - t.n))}, depth - 1);
        note("swizzle");
        return {"(" + a.s + ")." + swizzle(4 > t.n ? t.n + 0 : t.n, t.n, true), true, a.bound, 0};
      }
    }
  }
  switch (choice) {
    case 2: {
      const std::string what =
          rng_.pick(std::vector<std::string>{"LI_KEY_A", "LI_KEY_SPACE", "cards", "ball", "view", "ballcam",
                                             "LiFrameIndex()", "LiFrameCount()"});
      if (what.back() == ')')
        note(what.substr(0, what.size() - 2));
      else
        note(what.rfind("LI_", 0) == 0 ? "library constant" : "scene name");
      return {what, true, 100, 0};
    }
    case 3:
    case 4: {
      E a = gen_int(t, depth - 1), b = gen_int(t, depth - 1);
      return int_operator(a, b);
    }
    case 5: {
      E a = gen_int(t, depth - 1), b = gen_int(t, depth - 1);
      const char* op = rng_.chance(50) ? "<<" : ">>";
      note(std::string("int operator ") + op);
      return {"(" + a.s + " " + op + " (" + b.s + " & 31))", true, 2147483648.0, 0};
    }
    case 6: {
      E a = gen_int(t, depth - 1), b = gen_int(t, depth - 1);
      const char* op = rng_.chance(50) ? "/" : "%";
      note(std::string("int operator ") + op);
      return {"((" + a.s + " & 65535) " + op + " ((" + b.s + " & 7) + 1))", true, 65535, 0};
    }
    case 7: {
      E a = gen_int(t, depth - 1);
      const char* op = rng_.chance(50) ? "-" : "~";
      note(std::string("int unary ") + op);
      return {op + paren(a.s), true, 2147483648.0, 0};
    }
    case 8: {
      E f = gen_exact({'f', 1}, depth - 1);
      note("float to int");
      return {"LtInt(" + f.s + ")", true, f.bound, 0};
    }
    case 9:
      return int_function(t, depth);
    case 10: {
      E b = gen_bool({'b', 1}, depth - 1);
      note("bool to int");
      return {"LtInt(" + b.s + ")", true, 1, 0};
    }
    case 11: {
      auto arrays = visible([](const Var& v) { return v.array > 0; });
      if (!arrays.empty() && rng_.chance(50)) {
        note("array length");
        return {rng_.pick(arrays)->name + ".length()", true, 8, 0};
      }
      E v = gen_exact({'f', rng_.range(2, 4)}, 0);
      note("vector length");
      return {"(" + v.s + ").length()", true, 4, 0};
    }
    case 12: {
      E c = gen_bool({'b', 1}, depth - 1);
      E a = gen_int(t, depth - 1), b = gen_int(t, depth - 1);
      note("ternary");
      return {"(" + c.s + " ? " + a.s + " : " + b.s + ")", true, 2147483648.0, 0};
    }
    case 13: {
      E call = call_pure(t, depth);
      if (!call.s.empty()) return call;
      return literal(t);
    }
    case 14: {
      E v = gen_int({'i', rng_.range(2, 4)}, depth - 1);
      note("swizzle");
      return {"(" + v.s + ").x", true, v.bound, 0};
    }
    default: {
      if (rng_.chance(5)) {
        note("large int literal");
        return {"2147483647", true, 2147483648.0, 0};
      }
      return literal(t);
    }
  }
}

}  // namespace lightshop::difftest::generate
