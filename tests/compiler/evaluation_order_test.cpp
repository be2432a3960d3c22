// The evaluation-order rule (docs/language.md, "Evaluation order"): each form the language
// sequences is accepted, each form it does not is refused with E0320 when its operands conflict
// (tests/compiler/fail/types_unsequenced*.lsl check the messages and their places).
#include <gtest/gtest.h>

#include <functional>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

// Helpers the snippets call: `setG` writes the global `g` (`viaTwo` through two calls), `readG`
// reads it, `pure` touches no global, `bothOut` has two `out` parameters, `bumped` one `inout`.
const char* kHelpers =
    "LtFloat g = 1.0;\n"
    "LtFloat h = 1.0;\n"
    "LtFloat ga[2];\n"
    "LtFloat setG() { g = 2.0; return 1.0; }\n"
    "LtFloat viaOne() { return setG(); }\n"
    "LtFloat viaTwo() { return viaOne(); }\n"
    "LtFloat readG() { return g * 2.0; }\n"
    "LtFloat setH() { h = 2.0; return 1.0; }\n"
    "LtFloat pure(LtFloat v) { return v * 2.0; }\n"
    "LtFloat writesArgument(LtFloat v) { g = v; return v; }\n"
    "LtInt nextIndex() { ga[0] = 3.0; return 1; }\n"
    "LtVoid bothOut(out LtFloat a, out LtFloat b) { a = 1.0; b = 2.0; }\n"
    "LtFloat copyOut(out LtFloat a, LtFloat b) { a = b; return b; }\n"
    "LtFloat bumped(inout LtFloat a) { a += 1.0; return a; }\n";

CompileOutput compile_body(const std::string& body) {
  return compile_text(
      std::string(kHelpers) +
      "LtColor main(LtVec2 currentPixel) {\n"
      "  LtInt i = 0; LtFloat x = 1.0, y = 0.0, z = 0.0; LtVec2 v = LtVec2(0.0);\n"
      "  LtFloat a[3]; LtBool b = false;\n" +
      body +
      "\n  return LtVec4(x + y + z + g + h + a[0] + ga[0] + v.x + LtFloat(i) + (b ? 1.0 : 0.0));\n"
      "}\n");
}

TEST(EvaluationOrder, AcceptsTheFormsTheLanguageSequences) {
  const char* accepted[] = {
      // && || ?: evaluate their left operand (the condition) first
      "b = i++ > 0 && i < 4;",
      "b = i++ > 0 || i < 4;",
      "y = i++ > 0 ? LtFloat(i) : -LtFloat(i);",
      "b = setG() > 0.0 && readG() > 1.0;",
      "y = g > 0.0 ? setG() : g;",
      // an assignment's right side before its store
      "x = pure(x);",
      "x = x + 1.0;",
      "x += 1.0;",
      "x += x;",
      "g = setG();",
      "g = viaTwo() + 1.0;",
      "g += readG();",
      "x = y = 2.0;",
      "a[i] = a[i] + 1.0;",
      // a call's arguments before its body, its out copies after
      "y = writesArgument(g);",
      "y = copyOut(x, x + 1.0);",
      "bothOut(x, y);",
      "y = bumped(x);",
      // statements, declarators and for headers, one after the other
      "x++; y = x;",
      "LtInt j = i++, k = i;",
      "for (i = 0; i < 3; i++) { y += LtFloat(i); }",
      "y = setG(); z = g + y;",
      // no conflict: different variables, or only reads
      "y = x++ + z++;",
      "y = readG() + readG() + g;",
      "y = setH() + g;",
      "y = setG() + h;",
      "y = v.x + v.y;",
      "y = pure(x) + x;",
      "y = LtVec2(i, i).x;",
  };
  for (const char* body : accepted) {
    CompileOutput out = compile_body(body);
    EXPECT_TRUE(out.result.ok) << body << "\n" << out.human;
  }
}

TEST(EvaluationOrder, RefusesConflictsBetweenUnsequencedOperands) {
  const char* refused[] = {
      // the operands of other operators
      "y = LtFloat(i++ + i);",
      "y = x * x++;",
      "b = (i = 1) == i;",
      // the arguments of calls and constructors
      "v = LtVec2(x++, x);",
      "y = max(x, x++);",
      "bothOut(x, x);",
      "y = pure(g) + pure(setG());",
      // an index against its array, array elements and vector components as their variable
      "y = ga[nextIndex()];",
      "y = a[0]++ + a[1];",
      "a[i] = a[i++];",
      "y = v.x++ + v.y;",
      // two stores without an order
      "x = x++;",
      "x = (x = 2.0) + 1.0;",
      "x = copyOut(x, 1.0);",
      // a compound assignment's target against its right side
      "g += setG();",
      "g /= mix(g, setG(), 0.25);",
      // calls: direct, through two calls, against another call, an inout argument
      "y = g + setG();",
      "y = g + viaTwo();",
      "y = setG() + readG();",
      "y = setG() + viaTwo();",
      "y = (g = 3.0) + readG();",
      "y = bumped(x) + x;",
  };
  for (const char* body : refused) {
    CompileOutput out = compile_body(body);
    EXPECT_EQ(codes_of(out), std::vector<std::string>{"E0320"}) << body << "\n" << out.human;
  }
}

TEST(EvaluationOrder, NamesTheVariableBothPlacesAndTheWriteInsideTheCall) {
  CompileOutput out = compile_body("y = g + viaTwo();");
  ASSERT_EQ(codes_of(out), std::vector<std::string>{"E0320"}) << out.human;
  EXPECT_NE(
      out.human.find("the call to `viaTwo` writes `g`, which another operand of the same expression reads"),
      std::string::npos)
      << out.human;
  EXPECT_NE(out.human.find("note: `g` is read here"), std::string::npos) << out.human;
  EXPECT_NE(out.human.find("note: `viaTwo` writes `g` (through `viaOne`, then `setG`)"), std::string::npos)
      << out.human;
  EXPECT_NE(out.human.find("evaluate the call in a statement of its own first"), std::string::npos)
      << out.human;
}

// One error per variable and expression, however many pairs of its operands conflict.
TEST(EvaluationOrder, ReportsAVariableOncePerExpression) {
  CompileOutput out = compile_body("y = g + setG() + g * setG() + viaTwo();\n  z = x++ + x + x;");
  EXPECT_EQ(codes_of(out), (std::vector<std::string>{"E0320", "E0320"})) << out.human;
}

// An expression too large to compare all its accesses is refused, not passed unchecked, and
// quickly: a balanced sum of 4 096 distinct variables.
TEST(EvaluationOrder, RefusesAnExpressionTooLargeToCheck) {
  std::string declarations, sum;
  std::function<std::string(int, int)> balanced = [&](int from, int to) -> std::string {
    if (to - from == 1) return "v" + std::to_string(from);
    int middle = (from + to) / 2;
    return "(" + balanced(from, middle) + " + " + balanced(middle, to) + ")";
  };
  for (int i = 0; i < 4096; ++i) declarations += "  LtFloat v" + std::to_string(i) + " = 1.0;\n";
  CompileOutput out = compile_text("LtColor main(LtVec2 currentPixel) {\n" + declarations +
                                   "  return LtVec4(" + balanced(0, 4096) + ");\n}\n");
  ASSERT_EQ(codes_of(out), std::vector<std::string>{"E0320"}) << out.human;
  EXPECT_NE(out.human.find("this expression is too large to check the order of its operands"),
            std::string::npos)
      << out.human;
  // An eighth as many compare within the limit.
  declarations.clear();
  for (int i = 0; i < 512; ++i) declarations += "  LtFloat v" + std::to_string(i) + " = 1.0;\n";
  out = compile_text("LtColor main(LtVec2 currentPixel) {\n" + declarations + "  return LtVec4(" +
                     balanced(0, 512) + ");\n}\n");
  EXPECT_TRUE(out.result.ok) << out.human;
}

}  // namespace
}  // namespace lightshop::compiler::testing
