// Integer division and remainder are defined for every operand (docs/language.md, "Operators"),
// the same in the generated GLSL on llvmpipe and in the reference interpreter: `x / 0` and
// `x % 0` are 0, `-2147483648 / -1` wraps to -2147483648 and `x % -1` is 0, with constant
// operands (which the driver folds, and once trapped on with SIGFPE) and run-time ones alike.
// Expected values are worked out by hand from the rule.
#include <string>
#include <vector>

#include "harness.h"
#include "lightshop/runtime/cpu_renderer.h"

namespace lightshop::test {
namespace {

// The bottom-left pixel of `program` at 1×1, from GL and from the interpreter.
struct Pixels {
  std::vector<float> gl, cpu;
};

Pixels both(const std::string& program) {
  Pixels out;
  scene::Scene s;
  s.cameras.push_back(scene::Camera{});
  {
    rt::Renderer r(context());
    r.set_scene(s);
    DiagnosticList d;
    EXPECT_TRUE(r.set_program_source("division.lsl", program, d)) << "GL: the program does not compile";
    if (r.has_program()) {
      rt::Image image = r.render(1, 1);
      out.gl.assign(image.pixel(0, 0), image.pixel(0, 0) + 4);
    }
  }
  rt::CpuRenderer c;
  c.set_scene(s);
  DiagnosticList d;
  EXPECT_TRUE(c.set_program_source("division.lsl", program, d)) << "CPU: the program does not compile";
  if (c.has_program()) {
    rt::Image image = c.render(1, 1);
    out.cpu.assign(image.pixel(0, 0), image.pixel(0, 0) + 4);
  }
  return out;
}

void expect_both(const std::string& program, const std::vector<float>& expected) {
  const Pixels p = both(program);
  EXPECT_EQ(p.gl, expected) << "GL";
  EXPECT_EQ(p.cpu, expected) << "interpreter";
}

TEST(IntegerDivision, ConstantOperandsThatGlslLeavesUndefinedFollowTheRule) {
  // Locals with constant values: the driver propagates them into the division and folds it.
  expect_both(
      "LtColor main(LtVec2 p) {\n"
      "  LtInt lo = -2147483647 - 1;\n"
      "  LtInt zero = 0;\n"
      "  return LtVec4(LtFloat(lo / -1), LtFloat(lo % -1), LtFloat(7 / zero), LtFloat(7 % zero));\n"
      "}\n",
      {-2147483648.0f, 0.0f, 0.0f, 0.0f});
  // Constants the compiler folds by the same rule (an array size is one).
  expect_both(
      "const LtInt kLo = -2147483647 - 1;\n"
      "const LtInt kQuotient = kLo / -1;\n"
      "LtColor main(LtVec2 p) {\n"
      "  LtFloat sized[5 / 0 + 5 % 0 + 1];\n"
      "  sized[0] = LtFloat(kQuotient);\n"
      "  return LtVec4(sized[0], LtFloat(kLo % -1), LtFloat(sized.length()), LtFloat(-7 % 2));\n"
      "}\n",
      {-2147483648.0f, 0.0f, 1.0f, -1.0f});
  // Globals whose initialisers divide vectors, which the generated code sets in main().
  expect_both(
      "const LtIVec2 kHalf = LtIVec2(7, -9) / 2;\n"
      "const LtIVec2 kRest = kHalf % LtIVec2(2, 0);\n"
      "LtColor main(LtVec2 p) { return LtVec4(LtFloat(kHalf.x), LtFloat(kHalf.y), LtFloat(kRest.x), "
      "LtFloat(kRest.y)); }\n",
      {3.0f, -4.0f, 1.0f, 0.0f});
}

TEST(IntegerDivision, RunTimeOperandsVectorsAndCompoundAssignmentsFollowTheRule) {
  // Uniforms are not constant to any compiler: these divisions run in the pixel.
  const std::string program =
      "uniform LtInt one = 1;\n"
      "uniform LtInt zero = 0;\n"
      "LtColor main(LtVec2 p) {\n"
      "  LtIVec4 n = LtIVec4(7, -7, -2147483647 - one, 5);\n"
      "  LtIVec4 d = LtIVec4(2, 2, -1, 0) * one;\n"
      "  LtIVec4 q = n / d;\n"
      "  LtIVec4 r = n % d;\n"
      "  LtIVec4 c = n;\n"
      "  c /= d;\n"
      "  LtIVec4 m = n;\n"
      "  m %= d;\n"
      "  LtIVec4 z = n / zero;\n"
      "  LtInt s = 9;\n"
      "  s %= zero - one;\n"
      "  LtBool same = q == c && r == m && z == LtIVec4(0) && s == 0;\n"
      "  return same ? LtVec4(q.x * 10 + q.w, q.y, q.z, r.x * 10 + r.y * 100 + r.z + r.w) : LtVec4(-1);\n"
      "}\n";
  // q = (3, -3, -2147483648, 0), r = (1, -1, 0, 0).
  expect_both(program, {30.0f, -3.0f, -2147483648.0f, -90.0f});
}

}  // namespace
}  // namespace lightshop::test
