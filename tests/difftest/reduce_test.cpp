// The test-case reducer (difftest/include/lightshop/difftest/reduce.h) against predicates whose
// smallest answers are known, without GL: what it keeps must still compile and still satisfy
// the predicate, and what it removes must be everything that does not matter.
#include "lightshop/difftest/reduce.h"

#include <gtest/gtest.h>

#include <algorithm>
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
                   {"ball", SceneObjectKind::LightField, 1, LightFieldContent::RayTable, {}}};
  scene.camera_count = 2;
  scene.lightfield_count = 2;
  return scene;
}

compiler::CompileOptions unvalidated() {
  static const compiler::SceneSymbols scene = generator_scene();
  compiler::CompileOptions options;
  options.validate = false;
  options.scene = &scene;
  return options;
}

bool compiles(const std::string& text) {
  SourceManager sources;
  FileId file = sources.add("t.lsl", text);
  return compiler::compile(sources, file, unvalidated()).ok;
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Reduce, KeepsOnlyWhatThePredicateNeeds) {
  const std::string program = R"(uniform LtFloat gain = 2.0;
LtFloat helper(LtFloat x) {
  return x * 3.0 + 1.0;
}
LtColor main(LtVec2 currentPixel) {
  LtFloat a = helper(currentPixel.x);
  LtFloat b = sin(a) * gain;
  LtVec3 c = LtVec3(a, b, 1.0);
  for (LtInt i = 0; i < 3; ++i) {
    c += LtVec3(0.25);
  }
  if (a > 2.0) {
    b = exp(b) + cos(a);
  }
  return LtVec4(c, b + LiTime());
}
)";
  // "Interesting": it compiles and still calls exp.
  ReduceStats stats;
  const compiler::CompileOptions options = unvalidated();
  const std::string small = reduce_program(
      program, options,
      [](const std::string& t) { return t.find("exp(") != std::string::npos && compiles(t); }, &stats);
  EXPECT_TRUE(compiles(small)) << small;
  EXPECT_NE(small.find("exp("), std::string::npos) << small;
  EXPECT_LT(lines(small), lines(program) / 2) << small;
  // The loop, the helper and the uniform do not matter.
  EXPECT_EQ(small.find("for ("), std::string::npos) << small;
  EXPECT_EQ(small.find("helper"), std::string::npos) << small;
  EXPECT_EQ(small.find("gain"), std::string::npos) << small;
  EXPECT_GT(stats.accepted, 0);
  EXPECT_LE(stats.trials, 3000);
}

TEST(Reduce, ShrinksAGeneratedProgramAndStopsAtTheBudget) {
  const std::string program = generate_program(7).text;
  ASSERT_TRUE(compiles(program));
  const compiler::CompileOptions options = unvalidated();
  ReduceStats stats;
  // Any compiling program that still returns from main: everything else can go.
  const std::string small = reduce_program(program, options, compiles, &stats);
  EXPECT_TRUE(compiles(small));
  EXPECT_LE(lines(small), 6) << small;
  ReduceStats limited;
  reduce_program(program, options, compiles, &limited, 10);
  EXPECT_EQ(limited.trials, 10);
}

}  // namespace
}  // namespace lightshop::difftest
