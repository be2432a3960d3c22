// Loops are defined the same on every driver (docs/language.md, "Loops and their limit"): they
// run fully up to the language's limits, whatever the driver's own, and a loop that would run
// past a limit makes the frame an error at that loop. Expected values are worked out by hand.
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "harness.h"

namespace lightshop::test {
namespace {

// Renders `program` at `size`² and returns the top-left pixel, or the error's code and text.
struct Outcome {
  std::vector<float> pixel;
  std::string code, location, message;
};

Outcome run(const std::string& program, int size = 2) {
  rt::Renderer r(context());
  scene::Scene s;
  s.cameras.push_back(scene::Camera{});
  r.set_scene(s);
  DiagnosticList d;
  Outcome o;
  if (!r.set_program_source("loops.lsl", program, d)) {
    ADD_FAILURE() << "the program does not compile";
    return o;
  }
  try {
    rt::Image image = r.render(size, size);
    o.pixel.assign(image.pixel(0, 0), image.pixel(0, 0) + 4);
  } catch (const rt::Error& e) {
    o.code = e.code();
    o.location = e.location();
    o.message = e.message();
  }
  return o;
}

// The top-left pixel of `program`, which must run to its end with no loop stopped (NaN where it
// does not, so that every comparison with it fails too).
std::vector<float> finished_pixel(const std::string& program) {
  Outcome o = run(program);
  EXPECT_TRUE(o.code.empty()) << o.location << ": " << o.message;
  if (o.pixel.empty()) o.pixel.assign(4, std::nanf(""));
  return o.pixel;
}

// The frame was stopped by the loop at `location` (R0006), with a message saying each of `says`.
void expect_stopped_at(const Outcome& o, const std::string& location,
                       std::initializer_list<const char*> says) {
  EXPECT_EQ(o.code, "R0006");
  EXPECT_EQ(o.location, location);
  for (const char* part : says) EXPECT_NE(o.message.find(part), std::string::npos) << o.message;
}

// One loop of more iterations than llvmpipe runs (it stops every loop of a shader after 65 535
// passes in all), up to the language's limit exactly: every iteration runs.
TEST(Loops, ALoopRunsEveryIterationUpToTheLimit) {
  const std::string program =
      "LtColor main(LtVec2 p) {\n"
      "  LtInt k = 0;\n"
      "  for (LtInt i = 0; i < 100000; ++i) { k += 1; }\n"
      "  LtInt m = 0;\n"
      "  while (m < 20000) { m += 1; }\n"
      "  return LtVec4(LtFloat(k) / 200000.0, LtFloat(m) / 80000.0, 0, 1);\n"
      "}\n";
  const std::vector<float> pixel = finished_pixel(program);
  EXPECT_FLOAT_EQ(pixel[0], 0.5f);  // 100 000 iterations
  // Two iterations per pass: 50 001 + 10 001 passes, within the pixel's 65 000.
  EXPECT_FLOAT_EQ(pixel[1], 0.25f);
}

// `continue`, `break` and do-while keep their meaning in the emitted loops (which make two
// iterations per pass: `continue` must not skip the second).
TEST(Loops, ContinueBreakAndDoWhileKeepTheirMeaning) {
  const std::string program =
      "LtColor main(LtVec2 p) {\n"
      "  LtInt k = 0;\n"
      "  for (LtInt i = 0; i < 10; ++i) {\n"
      "    if (i == 3) continue;\n"
      "    if (i == 8) break;\n"
      "    k += i;\n"
      "    for (LtInt j = 0; j < 3; j++) { if (j == 1) continue; k += 10; }\n"
      "  }\n"
      "  LtInt m = 0;\n"
      "  do { m += 1; if (m < 5) continue; m += 100; } while (m < 50);\n"
      "  LtInt w = 0;\n"
      "  while (true) { w += 1; if (w == 7) break; }\n"
      "  return LtVec4(LtFloat(k) / 1000.0, LtFloat(m) / 1000.0, LtFloat(w) / 100.0, 1);\n"
      "}\n";
  const std::vector<float> pixel = finished_pixel(program);
  // i = 0, 1, 2, 4, 5, 6, 7: k = 25 plus 2 × 10 for each of those seven iterations.
  EXPECT_NEAR(pixel[0], 0.165f, 1e-6);
  EXPECT_NEAR(pixel[1], 0.105f, 1e-6);  // m = 1, 2, 3, 4, then 5 + 100
  EXPECT_NEAR(pixel[2], 0.07f, 1e-6);
}

TEST(Loops, AnEndlessLoopIsAnErrorAtTheLoop) {
  Outcome o = run(
      "LtColor main(LtVec2 p) {\n  LtFloat a = 0;\n  while (a >= 0) { a += 1; }\n  return LtVec4(a);\n}\n");
  expect_stopped_at(o, "loops.lsl:3:3", {"did not finish within 100000 iterations", "at 4 of 4 pixels"});
}

// One iteration past the limit, in one pixel only: the error names that pixel.
TEST(Loops, OneIterationPastTheLimitIsAnError) {
  Outcome o =
      run("LtColor main(LtVec2 p) {\n"
          "  LtInt n = p.x > 1.0 && p.y > 1.0 ? 100001 : 100000;\n"
          "  LtInt k = 0;\n"
          "  for (LtInt i = 0; i < n; ++i) { k += 1; }\n"
          "  return LtVec4(LtFloat(k));\n"
          "}\n");
  // Pixel (1.5, 1.5) from the bottom left is x=1, y=0 from the top left of a 2×2 image.
  expect_stopped_at(o, "loops.lsl:4:3", {"at 1 of 4 pixels; the first at x=1, y=0"});
}

// Nested loops: the passes of all the loops of a pixel are bounded together, below what llvmpipe
// runs, so the error comes at the same place on every driver. Each outer iteration is one pass
// of the outer loop and one of the inner (its one iteration; the exit is in the same pass), so
// pass 65 001, the first past the limit, is the outer loop's, at its 32 501st iteration, long
// before either loop's iteration limit.
TEST(Loops, NestedLoopsShareOnePassLimit) {
  Outcome o =
      run("LtColor main(LtVec2 p) {\n"
          "  LtInt k = 0;\n"
          "  for (LtInt i = 0; i < 60000; ++i) {\n"
          "    for (LtInt j = 0; j < 1; ++j) { k += 1; }\n"
          "  }\n"
          "  return LtVec4(LtFloat(k));\n"
          "}\n");
  expect_stopped_at(o, "loops.lsl:3:3", {"did not finish within 65000 passes"});
}

}  // namespace
}  // namespace lightshop::test
