// The reference interpreter against what docs/language.md and GLSL say programs mean: expected
// values are worked out by hand (float32 where it matters), never taken from the interpreter.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lightshop/compiler/analysis.h"
#include "lightshop/interp/interpreter.h"
#include "lightshop/interp/trace.h"

namespace lightshop::interp {
namespace {

struct Run {
  SourceManager sources;
  std::unique_ptr<Program> program;
  std::string errors;
};

std::unique_ptr<Run> compile(const std::string& text) {
  auto r = std::make_unique<Run>();
  FileId file = r->sources.add("test.lsl", text);
  DiagnosticList diagnostics;
  r->program = Program::compile(r->sources, file, compiler::CompileOptions{}, diagnostics);
  r->errors = render_human(diagnostics.all(), r->sources, 5, false);
  return r;
}

Color pixel(const std::string& text, int x = 0, int y = 0, Inputs inputs = {}) {
  auto r = compile(text);
  EXPECT_TRUE(r->program) << r->errors;
  if (!r->program) return {};
  Machine m(*r->program, inputs);
  return m.run_pixel(x, y);
}

void expect(const Color& c, float r, float g, float b, float a) {
  EXPECT_EQ(c.r, r);
  EXPECT_EQ(c.g, g);
  EXPECT_EQ(c.b, b);
  EXPECT_EQ(c.a, a);
}

TEST(Interpreter, FloatArithmeticIsSinglePrecision) {
  // 2^24 + 1 is not a float: the sum rounds back to 2^24 (double arithmetic would give 1).
  expect(pixel("LtColor main(LtVec2 p) { LtFloat x = 16777216.0; x += 1.0; return LtVec4(x - 16777216.0, 0.1 "
               "+ 0.2, 1.0 / 3.0, 0); }"),
         0.0f, 0.1f + 0.2f, 1.0f / 3.0f, 0.0f);
}

TEST(Interpreter, IntegersWrapAndConvertAsGlslSays) {
  expect(pixel(R"(LtColor main(LtVec2 p) {
  LtInt a = 2147483647;
  a += 1;                       // wraps to -2147483648
  LtInt t = LtInt(-2.7);        // truncation toward zero
  LtInt s = -7 / 2;             // -3
  LtInt h = 0x10 << 2 | 1;      // 65
  return LtVec4(a < 0 ? 1.0 : 0.0, LtFloat(t), LtFloat(s), LtFloat(h ^ 1) + LtFloat(LtBool(0.0)) + LtFloat(true));
})"),
         1.0f, -2.0f, -3.0f, 65.0f);
}

// Division by the language's rule (docs/language.md, "Operators"), not C++'s, which traps.
TEST(Interpreter, IntegerDivisionIsDefinedForEveryOperand) {
  expect(pixel(R"(uniform LtInt zero = 0;
LtColor main(LtVec2 p) {
  LtInt lo = -2147483647 - 1 + zero;
  LtIVec2 v = LtIVec2(lo, 7);
  v /= LtIVec2(-1, zero);       // (-2147483648, 0)
  LtInt r = lo % (zero - 1);    // 0
  return LtVec4(LtFloat(v.x), LtFloat(v.y), LtFloat(r + 9 % zero), LtFloat(-7 % 2));
})"),
         -2147483648.0f, 0.0f, 0.0f, -1.0f);
}

// The interpreter refuses, before running anything, what the front end's budgets refuse for GL
// (docs/language.md, "Limits"): a chain of calls that would recurse past the limit on its stack
// (E0502), and variables past the scalar limit (E0503).
TEST(Interpreter, ProgramsPastTheBudgetsAreRefusedBeforeRunning) {
  std::string chain = "LtFloat f0(LtFloat x) { return x; }\n";
  for (int i = 1; i < 5000; ++i)
    chain += "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x); }\n";
  auto deep = compile(chain + "LtColor main(LtVec2 p) { return LtVec4(f4999(p.x)); }\n");
  EXPECT_FALSE(deep->program);
  EXPECT_NE(deep->errors.find("error[E0502]"), std::string::npos) << deep->errors;
  auto big = compile("const LtFloat kTable[65536] = LtFloat[65536](" + [] {
    std::string zeros = "0.0";
    for (int i = 1; i < 65536; ++i) zeros += ", 0.0";
    return zeros;
  }() + ");\nLtColor main(LtVec2 p) { return LtVec4(kTable[1]); }\n");
  EXPECT_FALSE(big->program);
  EXPECT_NE(big->errors.find("error[E0503]"), std::string::npos) << big->errors;
  // At the limit, 64 functions active at once, the program runs.
  std::string limit = "LtFloat f0(LtFloat x) { return x + 1.0; }\n";
  for (int i = 1; i < 63; ++i)
    limit +=
        "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x) + 1.0; }\n";
  expect(pixel(limit + "LtColor main(LtVec2 p) { return LtVec4(f62(0.0)); }\n"), 63.0f, 63.0f, 63.0f, 63.0f);
}

TEST(Interpreter, SwizzlesReadAndWrite) {
  expect(pixel(R"(LtColor main(LtVec2 p) {
  LtVec4 v = LtVec4(1, 2, 3, 4);
  v.zx = LtVec2(10, 20);        // v = (20, 2, 10, 4)
  v.w += v.r;                   // 24
  LtFloat two = 2.0;
  LtVec3 s = two.xxx;           // a scalar swizzle broadcasts
  return LtVec4(v.x, v.z, v.w, s.y + v.bgra.a);
})"),
         20.0f, 10.0f, 24.0f, 26.0f);
}

TEST(Interpreter, OutAndInoutParametersAreCopiedBackAtReturn) {
  expect(pixel(R"(
LtFloat g = 1.0;
LtVoid split(LtFloat x, out LtFloat a, inout LtFloat b) {
  a = x * 2.0;
  b = b + a;
  if (x > 0.0) return;          // early return still copies back
  a = -1.0;
}
LtColor main(LtVec2 p) {
  LtFloat a = 100.0, b = 1.0;
  split(3.0, a, b);
  g += 1.0;
  return LtVec4(a, b, g, 0);
})"),
         6.0f, 7.0f, 2.0f, 0.0f);
}

TEST(Interpreter, LoopsBreakContinueAndEarlyReturn) {
  expect(pixel(R"(
LtInt first_square_above(LtInt n) {
  for (LtInt i = 0; i < 100; ++i) {
    if (i * i > n) return i;
  }
  return -1;
}
LtColor main(LtVec2 p) {
  LtInt sum = 0;
  for (LtInt i = 0; i < 10; i++) {
    if (i == 2) continue;
    if (i == 6) break;
    sum += i;                   // 0 + 1 + 3 + 4 + 5
  }
  LtInt w = 0;
  while (w < 5) w += 2;         // 6
  LtInt d = 0;
  do { d++; } while (false);    // the body runs once
  return LtVec4(LtFloat(sum), LtFloat(w), LtFloat(d), LtFloat(first_square_above(50)));
})"),
         13.0f, 6.0f, 1.0f, 8.0f);
}

// The loop limits of docs/language.md ("Loops and their limit"), counted by hand from its rules:
// a pass is one iteration of a loop with a loop inside and two of one without, the pass that
// finds the condition false counts too, and loops are numbered in source order.
int loop_status(const std::string& text, Color* out = nullptr) {
  auto r = compile(text);
  EXPECT_TRUE(r->program) << r->errors;
  if (!r->program) return -1;
  Inputs inputs;
  Machine m(*r->program, inputs);
  const Color c = m.run_pixel(0, 0);
  if (out) *out = c;
  return m.loop_status();
}

TEST(Interpreter, LoopsStopAtTheLimitsGlHas) {
  Color c;
  // A lone loop runs its 100 000 iterations in 50 001 passes.
  EXPECT_EQ(loop_status("LtColor main(LtVec2 p) { LtInt n = 0; for (LtInt i = 0; i < 100000; ++i) n++; "
                        "return LtVec4(LtFloat(n)); }",
                        &c),
            0);
  EXPECT_EQ(c.r, 100000.0f);
  // The 100 001st iteration ends the pixel: loop 0, its iteration limit (status 2·0 + 1).
  EXPECT_EQ(
      loop_status("LtColor main(LtVec2 p) { LtInt n = 0; while (n >= 0) { n++; } return LtVec4(1); }", &c),
      1);
  expect(c, 0, 0, 0, 0);
  EXPECT_EQ(
      loop_status("LtColor main(LtVec2 p) { LtInt n = 0; do { n++; } while (true); return LtVec4(1); }"), 1);
  // 300 × 300: 301 outer passes and 300 × 151 inner ones, 45 601 in all, within 65 000.
  const std::string nested = R"(LtColor main(LtVec2 p) {
  LtFloat n = 0.0;
  for (LtInt i = 0; i < OUTER; ++i) {
    for (LtInt j = 0; j < INNER; ++j) { n += 1.0; }
  }
  return LtVec4(n);
})";
  auto with = [&](const std::string& outer, const std::string& inner) {
    std::string t = nested;
    t.replace(t.find("OUTER"), 5, outer);
    t.replace(t.find("INNER"), 5, inner);
    return t;
  };
  EXPECT_EQ(loop_status(with("300", "300"), &c), 0);
  EXPECT_EQ(c.r, 90000.0f);
  // 30 000 × 2: each outer iteration is 3 passes (its own, the inner pass of two iterations, the
  // inner pass that ends it); after 21 666 of them (64 998 passes) and one more outer pass, pass
  // 65 001 is the inner loop's second: loop 1, the pass limit (status 2·1 + 2).
  EXPECT_EQ(loop_status(with("30000", "2")), 4);
  // 40 000 × 1: 2 passes per outer iteration (one inner pass runs the iteration and ends the
  // loop); pass 65 001 is the outer loop's 32 501st: loop 0, the pass limit (2·0 + 2).
  EXPECT_EQ(loop_status(with("40000", "1")), 2);
  // 400 × 300 is 120 000 inner iterations: loop 1, its iteration limit (2·1 + 1).
  EXPECT_EQ(loop_status(with("400", "300")), 3);
  // The inner loop's iterations count over all its entries: 2 000 × 60 reaches iteration 100 001
  // in the 1 667th entry, after 53 334 passes: loop 1, its iteration limit (2·1 + 1).
  EXPECT_EQ(loop_status(R"(LtColor main(LtVec2 p) {
  LtFloat n = 0.0;
  for (LtInt i = 0; i < 2000; ++i) {
    for (LtInt j = 0; j < 60; ++j) { n += 1.0; }
  }
  return LtVec4(n);
})"),
            3);
  // A loop in a function is one loop statement however often it is called; a later pixel
  // starts its counters over.
  auto r =
      compile(R"(LtFloat count(LtInt k) { LtFloat n = 0.0; for (LtInt i = 0; i < k; ++i) n += 1.0; return n; }
LtColor main(LtVec2 p) {
  LtFloat a = count(60000);
  return LtVec4(a + count(p.x < 1.0 ? 60000 : 1));
})");
  ASSERT_TRUE(r->program) << r->errors;
  Machine m(*r->program, Inputs{});
  expect(m.run_pixel(0, 0), 0, 0, 0, 0);
  EXPECT_EQ(m.loop_status(), 1);
  EXPECT_EQ(m.run_pixel(1, 0).r, 60001.0f);
  EXPECT_EQ(m.loop_status(), 0);
}

// A heavy loop (a body of kHeavyLoopBody units or more: any LiSampleLF) makes one iteration a
// pass, as GL's does: 64 999 iterations and the pass that ends the loop are 65 000 passes; one
// more iteration reaches pass 65 001, loop 0's pass limit (2·0 + 2). The same light loop runs
// two iterations a pass and finishes. (Light field 0 is absent: it samples transparent black.)
TEST(Interpreter, AHeavyLoopMakesOneIterationAPass) {
  auto with = [](const std::string& n, const std::string& body) {
    return "LtColor main(LtVec2 p) { LtColor c = LtVec4(0); LtInt n = 0; for (LtInt i = 0; i < " + n +
           "; ++i) { " + body + " n++; } return c + LtVec4(LtFloat(n)); }";
  };
  const std::string sample = "c += LiSampleLF(0, LiGetRay(0, p, LtVec2(0)));";
  Color c;
  EXPECT_EQ(loop_status(with("64999", sample), &c), 0);
  EXPECT_EQ(c.r, 64999.0f);
  EXPECT_EQ(loop_status(with("65000", sample)), 2);
  EXPECT_EQ(loop_status(with("65000", "c += LtVec4(0);"), &c), 0);
  EXPECT_EQ(c.r, 65000.0f);
}

TEST(Interpreter, MatricesAreColumnMajor) {
  expect(pixel(R"(LtColor main(LtVec2 p) {
  LtMat3 m = LtMat3(1, 2, 3, 4, 5, 6, 7, 8, 9);   // columns (1,2,3), (4,5,6), (7,8,9)
  LtVec3 a = m * LtVec3(1, 0, 0);                  // the first column
  LtVec3 b = LtVec3(1, 0, 0) * m;                  // the first row
  LtMat4 e = LtMat4(LtMat3(2.0));                  // diag(2, 2, 2, 1)
  return LtVec4(a.y, b.y, m[2][0], e[3][3] + e[1][1] + determinant(LtMat3(2.0)));
})"),
         2.0f, 4.0f, 7.0f, 11.0f);
}

TEST(Interpreter, ConstructorsAndArrays) {
  expect(pixel(R"(LtColor main(LtVec2 p) {
  LtFloat w[3] = LtFloat[3](0.5, 1.5, 2.5);
  w[1] = w[0] + w[2];
  LtVec4 v = LtVec4(LtVec2(1, 2), 3, 4);
  LtIVec3 i = LtIVec3(LtVec3(1.9, -1.9, 0.5));
  LtBVec2 b = LtBVec2(LtVec2(0, 2));
  return LtVec4(w[1] + LtFloat(w.length()), v.w, LtFloat(i.x + i.y), LtFloat(b.y && !b.x));
})"),
         6.0f, 4.0f, 0.0f, 1.0f);
}

// Structs are values: copied on assignment and when passed, fields converted on construction,
// compared field by field (arrays inside included).
TEST(Interpreter, StructsAreValuesWithFields) {
  expect(pixel(R"(struct Layer { LtColor color; LtFloat weight; };
struct Stack { Layer layers[2]; LtInt count; };
const Layer kClear = Layer(LtVec4(0.0), 0.0);
Layer scaled(Layer l, LtFloat k) {
  Layer r = l;
  r.weight = l.weight * k;
  r.color.rgb *= k;
  return r;
}
void bump(inout Stack s) {
  s.count += 1;
  s.layers[1].weight = 4.0;
}
LtColor main(LtVec2 p) {
  Stack s;
  s.count = 1;
  s.layers[0] = Layer(LtVec4(1.0, 0.5, 0.25, 1.0), 2);
  s.layers[1] = scaled(s.layers[0], 0.5);
  Stack copy = s;
  bump(s);
  copy.layers[0].color.r = 9.0;
  LtBool eq = s.layers[0] == Layer(LtVec4(1.0, 0.5, 0.25, 1.0), 2.0) && copy != s && kClear.weight == 0.0;
  return LtVec4(s.layers[1].color.g + s.layers[0].color.r, s.layers[1].weight,
                LtFloat(s.count) + (eq ? 0.5 : 0.0), copy.layers[0].color.r);
})"),
         1.25f, 4.0f, 2.5f, 9.0f);
  // Arrays of structs built whole, indexed at run time, and an `out` struct.
  expect(pixel(R"(struct P { LtVec2 at; LtInt id[2]; };
void make(out P p, LtInt k) { p = P(LtVec2(LtFloat(k)), LtInt[2](k, 2 * k)); }
LtColor main(LtVec2 q) {
  P ps[3] = P[3](P(LtVec2(0.0), LtInt[2](0, 0)), P(LtVec2(1.0), LtInt[2](1, 2)), P(LtVec2(2.0), LtInt[2](2, 4)));
  P made;
  make(made, 5);
  return LtVec4(ps[1].at.y, LtFloat(ps[2].id[1]), made.at.x, LtFloat(made.id[1] + (made == ps[0] ? 100 : 0)));
})"),
         1.0f, 4.0f, 5.0f, 10.0f);
}

TEST(Interpreter, GlobalsStartOverAtEveryPixelAndThePixelIsItsCentre) {
  const std::string text =
      "LtFloat calls = 0.0;\nLtColor main(LtVec2 p) { calls += 1.0; return LtVec4(p, calls, 0); }";
  auto r = compile(text);
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  m.run_pixel(0, 0);
  expect(m.run_pixel(3, 5), 3.5f, 5.5f, 1.0f, 0.0f);
}

TEST(Interpreter, UniformsTakeDefaultsThenInputs) {
  const std::string text =
      "uniform LtFloat a = 0.25;\nuniform LtIVec2 b;\nLtColor main(LtVec2 p) { return LtVec4(a, "
      "LtFloat(b.x), LtFloat(b.y), 0); }";
  expect(pixel(text), 0.25f, 0.0f, 0.0f, 0.0f);
  Inputs in;
  in.uniforms["a"] = {0.75};
  in.uniforms["b"] = {3, -4};
  expect(pixel(text, 0, 0, in), 0.75f, 3.0f, -4.0f, 0.0f);
}

TEST(Interpreter, LibraryFunctionsFollowTheirDefinitions) {
  Color c = pixel(R"(LtColor main(LtVec2 p) {
  LtMat3 m = LtMat3(2, 1, 0, 0, 3, 1, 1, 0, 4);
  LtMat3 i = inverse(m) * m;
  LtVec2 r = refract(LtVec2(0.6, -0.8), LtVec2(0, 1), 0.5);
  return LtVec4(i[0][0] + i[1][0], mod(-1.5, 1.0) + smoothstep(0.0, 2.0, 1.0), atan(1.0, -1.0), r.x);
})");
  EXPECT_NEAR(c.r, 1.0f, 1e-6);
  EXPECT_EQ(c.g, 0.5f + 0.5f);
  EXPECT_NEAR(c.b, 3 * M_PI / 4, 1e-6);
  EXPECT_NEAR(c.a, 0.3f, 1e-6);
  expect(pixel("LtColor main(LtVec2 p) { return LiOver(LtVec4(0.5, 0, 0, 0.5), LtVec4(0, 1, 0, 1)) + "
               "LiPlus(LtVec4(0.75), LtVec4(0.5)); }"),
         1.5f, 1.5f, 1.0f, 2.0f);
}

TEST(Interpreter, EveryLibraryFunctionIsImplemented) {
  for (const compiler::BuiltinInfo& b : compiler::builtin_info())
    if (!b.is_constant) {
      EXPECT_TRUE(implements_library_function(b.name)) << b.name;
    }
}

TEST(Interpreter, CamerasGiveTheRaysOfTheInterfaceContract) {
  // docs/glsl-interface.md: P = lowerLeft + x/W right + y/H up, a pinhole at the position.
  Inputs in;
  in.width = in.height = 2;
  in.cameras.push_back(CameraInput{});
  Color c =
      pixel("LtColor main(LtVec2 p) { LtRay r = LiGetRay(0, p, LtVec2(0)); return LtVec4(r.dir, r.pos.x); }",
            1, 1, in);
  const float d = 1.0f / std::sqrt(0.25f + 0.25f + 1.0f);  // toward (0.5, 0.5, -1)
  EXPECT_NEAR(c.r, 0.5f * d, 1e-6);
  EXPECT_NEAR(c.g, 0.5f * d, 1e-6);
  EXPECT_NEAR(c.b, -d, 1e-6);
  EXPECT_EQ(c.a, 0.0f);
  // An id outside the cameras gives the zero ray.
  expect(pixel("uniform LtInt cam = -1;\nLtColor main(LtVec2 p) { LtRay r = LiGetRay(cam, p, LtVec2(0)); "
               "return LtVec4(r.dir, 1); }",
               0, 0, in),
         0, 0, 0, 1);
}

TEST(Trace, LoopsAreCondensedAndValuesKeptInSourceOrder) {
  auto r = compile(R"(LtColor main(LtVec2 p) {
  LtFloat s = 0.0;
  for (LtInt i = 0; i < 4; ++i) {
    s += 0.5;
  }
  if (s > 1.0) s = 1.0;
  return LtVec4(s);
})");
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  Tracer t;
  m.run_pixel(0, 0, &t);
  std::vector<TraceEntry> e = t.entries();
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(e[0].kind, TraceKind::Declaration);
  EXPECT_EQ(e[1].kind, TraceKind::Loop);
  EXPECT_EQ(e[1].iterations, 4);
  EXPECT_EQ(e[2].count, 4);  // s += 0.5
  ASSERT_EQ(e[2].values.size(), 1u);
  EXPECT_EQ(e[2].values[0].label, "s");
  EXPECT_EQ(e[2].values[0].first.lanes[0].f, 0.5f);
  EXPECT_EQ(e[2].values[0].last.lanes[0].f, 2.0f);
  EXPECT_EQ(e[3].kind, TraceKind::If);
  EXPECT_EQ(e[3].taken, 1);
  EXPECT_EQ(e[5].kind, TraceKind::Return);
  EXPECT_EQ(t.result.r, 1.0f);
  const std::string text = trace_text(t, r->sources);
  EXPECT_NE(text.find("test.lsl:3"), std::string::npos) << text;
  EXPECT_NE(text.find("4 iterations"), std::string::npos) << text;
  EXPECT_NE(text.find("s = 0.5  …  last 2"), std::string::npos) << text;
  const std::string json = trace_json(t, r->sources);
  EXPECT_NE(json.find("\"iterations\": 4"), std::string::npos) << json;
}

// A struct is traced by its fields: `Name(field, ...)` in the text, an object of its fields in
// the JSON.
TEST(Trace, AStructIsRecordedByItsFields) {
  auto r = compile(R"(struct Layer { LtVec2 at; LtInt id; };
LtColor main(LtVec2 p) {
  Layer l = Layer(LtVec2(0.5, 2.0), 3);
  l.id = 4;
  return LtVec4(l.at, LtFloat(l.id), 1.0);
})");
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  Tracer t;
  m.run_pixel(0, 0, &t);
  EXPECT_EQ(t.result.b, 4.0f);
  const std::string text = trace_text(t, r->sources);
  EXPECT_NE(text.find("l = Layer((0.5, 2), 3)"), std::string::npos) << text;
  EXPECT_NE(text.find("l.id = 4\n"), std::string::npos) << text;
  const std::string json = trace_json(t, r->sources);
  EXPECT_NE(json.find("\"id\": 3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"at\": ["), std::string::npos) << json;
}

// A recorded value keeps at most kTraceValueScalars scalars: filling a large local array in a loop
// records its first elements (the last value is what they hold at the end), not the array per
// step; the pixel's result is the program's, and the outputs say the value is cut.
TEST(Trace, ALargeArrayIsRecordedByItsFirstElements) {
  auto r = compile(R"(LtColor main(LtVec2 p) {
  LtVec4 a[2048];
  for (LtInt i = 0; i < 2048; ++i) {
    a[i] = LtVec4(LtFloat(i));
  }
  return a[2047] / 2047.0;
})");
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  Tracer t;
  m.run_pixel(0, 0, &t);
  EXPECT_EQ(t.result.r, 1.0f);
  EXPECT_FALSE(t.truncated());
  std::vector<TraceEntry> e = t.entries();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[2].count, 2048);  // a[i] = ...
  ASSERT_EQ(e[2].values.size(), 1u);
  const TracedValue& v = e[2].values[0];
  EXPECT_EQ(v.label, "a[i]");
  EXPECT_TRUE(v.truncated);
  ASSERT_EQ(v.last.elements.size(), size_t(kTraceValueScalars / 4));
  EXPECT_EQ(v.first.elements[1].lanes[0].f, 0.0f);  // after the first step, a[1] is still 0
  EXPECT_EQ(v.last.elements[1].lanes[0].f, 1.0f);
  EXPECT_TRUE(v.differs);
  EXPECT_NE(trace_json(t, r->sources).find("\"truncated\": true"), std::string::npos);
  EXPECT_NE(trace_text(t, r->sources).find("(7, 7, 7, 7), …]"), std::string::npos)
      << trace_text(t, r->sources);
}

// A pixel within every budget can still run for very long (loops within their limits, each a
// long body): the traced run stops after kTraceStepLimit steps and the record says so, in text
// and JSON alike; the same pixel untraced runs to its end.
TEST(Trace, ATracedRunStopsAtTheStepLimit) {
  std::string body;
  for (int i = 0; i < 100; ++i) body += "    s += 1.0;\n";
  auto r = compile("LtColor main(LtVec2 p) {\n  LtFloat s = 0.0;\n  for (LtInt i = 0; i < 60000; ++i) {\n" +
                   body + "  }\n  return LtVec4(s / 6000000.0);\n}\n");
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  Tracer t;
  const Color traced = m.run_pixel(0, 0, &t);
  EXPECT_TRUE(t.steps_truncated);
  EXPECT_EQ(traced.a, 0.0f);
  std::vector<TraceEntry> e = t.entries();
  ASSERT_GE(e.size(), 3u);
  EXPECT_GT(e[1].iterations, 0);
  EXPECT_LT(e[1].iterations, 60000);
  EXPECT_NE(
      trace_text(t, r->sources).find("trace truncated: the pixel's program was stopped after 10000000 steps"),
      std::string::npos);
  EXPECT_NE(trace_json(t, r->sources).find("\"steps\": true"), std::string::npos);
  EXPECT_EQ(m.run_pixel(0, 0).a, 1.0f);
}

// The record holds at most kTraceRecordedValues statements and values: a long program's later
// statements are left out, and the record says so.
TEST(Trace, TheRecordIsBounded) {
  std::string text = "LtColor main(LtVec2 p) {\n";
  for (int i = 0; i < 5000; ++i) text += "  LtFloat v" + std::to_string(i) + " = p.x;\n";
  auto r = compile(text + "  return LtVec4(v4999);\n}\n");
  ASSERT_TRUE(r->program) << r->errors;
  Inputs in;
  Machine m(*r->program, in);
  Tracer t;
  EXPECT_EQ(m.run_pixel(0, 0, &t).r, 0.5f);
  EXPECT_TRUE(t.values_truncated);
  size_t recorded = 0;
  for (const TraceEntry& e : t.entries()) recorded += 1 + e.values.size();
  EXPECT_EQ(recorded, size_t(kTraceRecordedValues));
  EXPECT_NE(trace_text(t, r->sources).find("trace truncated: the record holds its first 4096"),
            std::string::npos);
}

}  // namespace
}  // namespace lightshop::interp
