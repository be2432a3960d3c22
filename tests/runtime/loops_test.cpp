// Loops are defined the same on every driver (docs/language.md, "Loops and their limit"): they
// run fully up to the language's limits, whatever the driver's own, and a loop that would run
// past a limit makes the frame an error at that loop. Expected values are worked out by hand.
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <optional>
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

// `output` chooses where the loops report; by default the renderer's own choice.
Outcome run(const std::string& program, int size = 2,
            std::optional<compiler::LoopStatusOutput> output = std::nullopt) {
  rt::Renderer r(context());
  if (output) r.set_loop_status_output(*output);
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
  // Pixel (1.5, 1.5): x=1, y=1 counted from the lower left, as currentPixel counts.
  expect_stopped_at(o, "loops.lsl:4:3", {"at 1 of 4 pixels; the first at x=1, y=1 from the lower left"});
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

// A heavy loop (a body of at least kHeavyLoopBody units of the complexity estimate, here about
// 1 200 of arithmetic in a function) makes one iteration a pass: 64 999 iterations and the pass
// that ends the loop are the pixel's 65 000 passes; one more iteration is past the pass limit.
TEST(Loops, AHeavyLoopMakesOneIterationAPass) {
  std::string work = "LtFloat work(LtFloat x) {\n";
  for (int i = 0; i < 100; ++i) work += "  x = x * 0.5 + x * 0.25 + 0.125;\n";
  work += "  return x;\n}\n";
  auto with = [&](const char* n) {
    return work + "LtColor main(LtVec2 p) {\n  LtFloat x = 0;\n  LtInt k = 0;\n  for (LtInt i = 0; i < " + n +
           "; ++i) { x = work(x); k++; }\n  return LtVec4(LtFloat(k) / 65536.0, x, 0, 1);\n}\n";
  };
  Outcome finished = run(with("64999"), 1);
  ASSERT_TRUE(finished.code.empty()) << finished.location << ": " << finished.message;
  EXPECT_FLOAT_EQ(finished.pixel[0], 64999.0f / 65536.0f);
  // `work` takes lines 1-103; the loop is line 107.
  expect_stopped_at(run(with("65000"), 1), "loops.lsl:107:3",
                    {"did not finish within 65000 passes", "at 1 of 1 pixels"});
}

// The renderer's own frames report through a storage buffer where the context has one, else
// through the R32I attachment: each runaway loop is reported the same either way (the loop, the
// first pixel read, the count).
TEST(Loops, BothStatusOutputsReportTheSame) {
  const std::string endless_in_one_pixel =
      "LtColor main(LtVec2 p) {\n"
      "  LtFloat a = 0;\n"
      "  for (LtInt i = 0; i < 3; ++i) { a += 1; }\n"
      "  while (p.x > 2.0 && p.y < 1.0 && a >= 0) { a += 1; }\n"
      "  return LtVec4(a);\n"
      "}\n";
  const std::string nested_runaway_in_some =
      "LtColor main(LtVec2 p) {\n"
      "  LtInt k = 0;\n"
      "  LtInt n = p.y > 1.0 ? 60000 : 10;\n"
      "  for (LtInt i = 0; i < n; ++i) {\n"
      "    for (LtInt j = 0; j < 1; ++j) { k += 1; }\n"
      "  }\n"
      "  return LtVec4(LtFloat(k));\n"
      "}\n";
  for (const std::string& program : {endless_in_one_pixel, nested_runaway_in_some}) {
    const Outcome attachment = run(program, 3, compiler::LoopStatusOutput::Attachment);
    const Outcome buffer = run(program, 3, compiler::LoopStatusOutput::StorageBuffer);
    EXPECT_EQ(attachment.code, "R0006");
    EXPECT_EQ(buffer.code, attachment.code);
    EXPECT_EQ(buffer.location, attachment.location);
    EXPECT_EQ(buffer.message, attachment.message);
  }
  // Worked out: pixel (2.5, 0.5) alone, x=2, y=0 from the lower left; the rows y > 1 (two of
  // three), the first read being the top one, y=2.
  expect_stopped_at(run(endless_in_one_pixel, 3), "loops.lsl:4:3",
                    {"at 1 of 9 pixels; the first at x=2, y=0 from the lower left"});
  expect_stopped_at(run(nested_runaway_in_some, 3), "loops.lsl:4:3",
                    {"65000 passes", "at 6 of 9 pixels; the first at x=0, y=2 from the lower left"});
}

// LIGHTSHOP_LOOP_STATUS=attachment forces the attachment; any other value is an error.
TEST(Loops, TheEnvironmentForcesTheAttachment) {
  EXPECT_EQ(rt::Renderer(context()).loop_status_output(), compiler::LoopStatusOutput::StorageBuffer)
      << "the test context has OpenGL 4.5";
  ::setenv("LIGHTSHOP_LOOP_STATUS", "attachment", 1);
  EXPECT_EQ(rt::Renderer(context()).loop_status_output(), compiler::LoopStatusOutput::Attachment);
  ::setenv("LIGHTSHOP_LOOP_STATUS", "ssbo", 1);
  EXPECT_THROW(rt::Renderer r(context()), rt::Error);
  ::unsetenv("LIGHTSHOP_LOOP_STATUS");
}

}  // namespace
}  // namespace lightshop::test
