#pragma once
// The program generator's state, shared by the files that write one part of a program each:
// generator.cpp (the program: uniforms, globals, helper functions, main), generate/expressions.cpp,
// generate/numeric_expressions.cpp and generate/statements.cpp. Every choice comes from one
// splitmix64 stream in a fixed order, so a seed gives the same program everywhere.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/difftest/generator.h"

namespace lightshop::difftest::generate {

// splitmix64: small, fast and the same everywhere.
struct Rng {
  uint64_t state;
  explicit Rng(uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int range(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
  bool chance(int percent) { return range(1, 100) <= percent; }
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(range(0, static_cast<int>(v.size()) - 1))];
  }
};

// f: float scalar/vector, i: int, b: bool, m: matrix, r: ray.
struct Ty {
  char base = 'f';
  int n = 1;
  bool operator==(const Ty& o) const { return base == o.base && n == o.n; }
};

inline std::string type_name(Ty t) {
  switch (t.base) {
    case 'f':
      return t.n == 1 ? "LtFloat" : "LtVec" + std::to_string(t.n);
    case 'i':
      return t.n == 1 ? "LtInt" : "LtIVec" + std::to_string(t.n);
    case 'b':
      return t.n == 1 ? "LtBool" : "LtBVec" + std::to_string(t.n);
    case 'm':
      return "LtMat" + std::to_string(t.n);
    default:
      return "LtRay";
  }
}

// A generated expression: its text and what is known of its value.
struct E {
  std::string s;
  bool exact = true;  // no implementation rounds it (see the header)
  double bound = 1;   // |value| <= bound, per component
  int frac = 0;       // exact floats: fractional bits
};

inline int bits(const E& e) {
  return static_cast<int>(std::ceil(std::log2(e.bound + 1))) + e.frac;
}

struct Var {
  std::string name;  // a struct's field is `s3.a`
  Ty type;
  bool exact = true;
  bool writable = true;
  int array = 0;  // element count, 0: not an array
};

struct Function {
  std::string name;
  Ty result;
  bool is_void = false;
  std::vector<Ty> params;
  std::vector<int> qualifiers;  // 0 in, 1 out, 2 inout
  bool pure = true;             // no out parameters, no writes to globals, none through calls
};

// The variable an access names: `s3` for the field `s3.a`, which the evaluation-order rule
// counts as its whole struct.
inline std::string root_name(const std::string& name) {
  return name.substr(0, name.find('.'));
}

inline const char* kSwizzle[3] = {"xyzw", "rgba", "stpq"};
class Generator {
 public:
  Generator(uint64_t seed, const GeneratorOptions& o) : rng_(seed), o_(o) {}
  GeneratedProgram run(uint64_t seed);

 private:
  void note(const std::string& what) { ++coverage_[what]; }

  std::string indent() const { return std::string(static_cast<size_t>(2 * indent_), ' '); }

  // ------------------------------------------------------------------ literals, variables, expressions
  // (generate/expressions.cpp)
  static std::string float_text(double v);
  E float_literal();
  E literal(Ty t);
  std::vector<const Var*> visible(std::function<bool(const Var&)> ok) const;

  std::string fresh(const char* prefix) { return prefix + std::to_string(counter_++); }
  E gen(Ty t, bool exact, int depth);
  E bounded(E e, double limit = 64);
  E var_ref(Ty t, bool exact);
  // An exact variable of type `t` that is in scope, else a literal.
  E var_or_literal(Ty t);
  E gen_exact(Ty t, int depth);

  // The pixel: main's parameter, or in helpers a point derived from the frame state.
  std::string pixel() const { return accumulating_ ? "currentPixel" : "(LiResolution() * 0.25)"; }

  static std::string paren(const std::string& s) { return s.front() == '(' ? s : "(" + s + ")"; }
  std::string swizzle(int from, int n, bool allow_repeat);

  // ------------------------------------------------------------------ float, matrix and int expressions
  // (generate/numeric_expressions.cpp); the rest
  E gen_float(Ty t, int depth);
  E gen_color(int depth);
  std::string sampling_ray(int depth);
  E gen_ray(int depth);
  E gen_matrix(int n, int depth);
  E gen_int(Ty t, int depth);
  E int_function(Ty t, int depth);
  E int_operator(const E& a, const E& b);
  E gen_bool(Ty t, int depth);
  E call_pure(Ty t, int depth);

  // ------------------------------------------------------------------ statements (generate/statements.cpp)
  Ty random_type();
  std::string value_for(const Var& v, int depth);
  std::string declaration(int depth);
  std::string struct_declaration(int depth);
  const Var* writable_var(std::function<bool(const Var&)> ok = {});
  std::string target_of(const Var& v);
  std::string assignment(int depth);
  std::string block(int depth, int statements);
  std::string fold_scope();
  std::string fold(const Var& v);
  std::string statement(int depth);
  std::string loop_exit();
  std::string call_statement();

  // ------------------------------------------------------------------ the program: helpers and main
  // (generator.cpp)
  std::string function(int index);
  std::string main_function();

  Rng rng_;
  GeneratorOptions o_;
  std::map<std::string, int> coverage_;
  std::vector<std::vector<Var>> scopes_;
  std::vector<Function> functions_;
  size_t globals_ = 0;
  int counter_ = 0;
  int indent_ = 0;
  int loop_depth_ = 0;
  bool accumulating_ = false;
  // The helper being written may write a global: it assigns one, passes one as an `out` argument
  // or calls a helper that is not pure. Such a helper is not pure, and so never called inside an
  // expression, where its write would meet the expression's reads in an order the language does
  // not fix (docs/language.md, "Evaluation order").
  bool writes_global_ = false;
  std::string early_return_;
};

}  // namespace lightshop::difftest::generate
