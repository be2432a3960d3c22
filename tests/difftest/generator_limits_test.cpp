// The generated programs stay within the language's limits that the compiler checks before any
// driver sees a program (docs/language.md, "Limits"): the complexity budget (E0500) and loops one
// after another and nested (E0501). The seeded runs compile 500 programs; this covers many more
// seeds, without GL, so that a long run of lsdiff never spends its programs on a limit.
#include <gtest/gtest.h>

#include <string>

#include "lightshop/compiler/compiler.h"
#include "lightshop/difftest/generator.h"

namespace lightshop::difftest {
namespace {

// The names of the scene generated programs are written against (generator.h).
compiler::SceneSymbols generator_scene() {
  using compiler::LightFieldContent;
  using compiler::SceneObjectKind;
  compiler::SceneSymbols scene;
  scene.objects = {{"view", SceneObjectKind::Camera, 0, LightFieldContent::Unknown, {}},
                   {"ballcam", SceneObjectKind::Camera, 1, LightFieldContent::Unknown, {}},
                   {"cards", SceneObjectKind::LightField, 0, LightFieldContent::Color, {}},
                   {"ball", SceneObjectKind::LightField, 1, LightFieldContent::RayTable, {}},
                   {"flat", SceneObjectKind::LightField, 2, LightFieldContent::Color, {}}};
  scene.camera_count = 2;
  scene.lightfield_count = 3;
  return scene;
}

// What the compiler says of `text` against the generator's scene: "" or the first error.
std::string first_error(const std::string& text) {
  static const compiler::SceneSymbols scene = generator_scene();
  compiler::CompileOptions options;
  options.validate = false;
  options.check_only = true;
  options.scene = &scene;
  SourceManager sources;
  const compiler::CompileResult result = compiler::compile(sources, sources.add("seed.lsl", text), options);
  for (const Diagnostic& d : result.diagnostics.all())
    if (d.severity == Severity::Error) return d.code + ": " + d.message;
  return "";
}

// Without `accept`, some seeds give programs past the loop limit (one had 27 loops one after
// another once inlined: 8 s of llvmpipe compile); with the compiler's budgets as `accept`, as lsdiff
// generates, every program is within them, and a seed that needed no retry keeps its program.
TEST(GeneratorLimits, ProgramsPastTheBudgetsAreGeneratedAgain) {
  GeneratorOptions within;
  within.accept = [](const std::string& text) { return first_error(text).rfind("E05", 0) != 0; };
  int regenerated = 0;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    const GeneratedProgram first = generate_program(seed);
    const GeneratedProgram kept = generate_program(seed, within);
    const std::string error = first_error(kept.text);
    ASSERT_EQ(error, "") << "seed " << seed << ":\n" << kept.text;
    if (first_error(first.text).empty())
      ASSERT_EQ(kept.text, first.text) << "seed " << seed;
    else
      ++regenerated;
  }
  EXPECT_GT(regenerated, 0);  // the limit is met, so the retry is exercised
}

}  // namespace
}  // namespace lightshop::difftest
