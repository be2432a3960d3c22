// Golden tests: each golden/*.lsl and paper/*.lsl (but the misprinted *typo* ones) compiles for
// every GLSL target to exactly its NAME.lsl.expected.TARGET.glsl, glslang accepts every expected
// file, SPIR-V is valid for OpenGL 4.5, output is deterministic and `lsc --format` keeps meaning. Each input
// is its own test (ctest lists one per file), so one failing input does not hide the others.
// LIGHTSHOP_UPDATE_GOLDEN=1 rewrites the expected files instead of comparing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "lightshop/compiler/format.h"
#include "support.h"

namespace lightshop::compiler::testing {
namespace {

struct TargetInfo {
  Target target;
  const char* suffix;
};
constexpr TargetInfo kTargets[] = {
    {Target::Glsl330, "330"}, {Target::Glsl450, "450"}, {Target::GlslEs300, "es300"}};

std::vector<std::filesystem::path> golden_inputs() {
  return lsl_inputs({"golden", "paper"}, Misprints::Exclude);
}

// The first differing line, not the whole text: expected files are long.
std::string first_difference(const std::string& got, const std::string& want,
                             const std::filesystem::path& file) {
  std::istringstream a(got), b(want);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
    if (!ha && !hb) return "outputs differ only in line endings";
    if (!ha || !hb || la != lb)
      return file.string() + ":" + std::to_string(line) +
             ": output differs (LIGHTSHOP_UPDATE_GOLDEN=1 rewrites it)\n  expected: " +
             (hb ? lb : "<end of file>") + "\n  actual:   " + (ha ? la : "<end of file>");
  }
}

class Golden : public ::testing::TestWithParam<std::filesystem::path> {};

TEST(GoldenInputs, AreThere) {
  EXPECT_GE(golden_inputs().size(), 10u);
}

TEST_P(Golden, MatchesItsExpectedGlslForEveryTarget) {
  const std::filesystem::path& input = GetParam();
  bool update = std::getenv("LIGHTSHOP_UPDATE_GOLDEN") != nullptr;
  std::string text = read_file(input);
  for (const TargetInfo& t : kTargets) {
    SCOPED_TRACE(std::string("target ") + t.suffix);
    CompileOutput out = compile_text(text, t.target, scene_directive(input, text), input.filename().string());
    ASSERT_TRUE(out.result.ok) << out.human;
    EXPECT_EQ(out.result.diagnostics.all().size(), 0u) << out.human;
    std::filesystem::path expected = input;
    expected += std::string(".expected.") + t.suffix + ".glsl";
    if (update) {
      write_file(expected, out.result.glsl);
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(expected))
        << "missing " << expected << " (run with LIGHTSHOP_UPDATE_GOLDEN=1)";
    std::string want = read_file(expected);
    if (out.result.glsl != want) ADD_FAILURE() << first_difference(out.result.glsl, want, expected);
    std::string log;
    EXPECT_TRUE(glslang_accepts(want, t.target, &log)) << expected << ":\n" << log;
  }
}

TEST_P(Golden, OutputIsByteIdenticalAcrossRuns) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_file(input);
  auto scene = scene_directive(input, text);
  CompileOutput a = compile_text(text, Target::Glsl450, scene);
  CompileOutput b = compile_text(text, Target::Glsl450, scene);
  ASSERT_TRUE(a.result.ok) << a.human;
  EXPECT_EQ(a.result.glsl, b.result.glsl);
}

// SPIR-V targets OpenGL 4.5 with ARB_gl_spirv (docs/glsl-interface.md, "SPIR-V"): spirv-val
// accepts every module for that environment, and glslangValidator -G (OpenGL SPIR-V rules, no
// automatic mapping) accepts the GLSL it was made from, so every uniform has its location and
// every sampler its binding.
TEST_P(Golden, SpirvIsValidForOpenGl45) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_file(input);
  CompileOutput out = compile_text(text, Target::SpirV, scene_directive(input, text));
  ASSERT_TRUE(out.result.ok) << out.human;
  ASSERT_GT(out.result.spirv.size(), 5u);
  EXPECT_EQ(out.result.spirv[0], 0x07230203u) << "SPIR-V magic number";
  auto dir = std::filesystem::temp_directory_path() /
             ("golden_spirv_" + std::to_string(::getpid()) + "_" + test_name_for(input));
  std::filesystem::create_directories(dir);
  auto spv = dir / "module.spv";
  write_file(
      spv, std::string(reinterpret_cast<const char*>(out.result.spirv.data()), out.result.spirv.size() * 4));
  std::string log;
  EXPECT_EQ(run_command("spirv-val --target-env opengl4.5 " + spv.string(), &log), 0) << log;
  auto frag = dir / "module.frag";
  write_file(frag, out.result.glsl);
  EXPECT_EQ(run_command("glslangValidator -G -o " + (dir / "g.spv").string() + " " + frag.string(), &log), 0)
      << log;
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(out.result.interface.spirv_locations.empty());
  for (const auto& [name, location] : out.result.interface.spirv_locations)
    EXPECT_NE(out.result.glsl.find("layout(location = " + std::to_string(location) + ") uniform "),
              std::string::npos)
        << name;
}

// `lsc --format` keeps meaning: the formatted program compiles, against the input's scene, to the
// same GLSL (without line directives, which move), and formatting twice changes nothing.
TEST_P(Golden, FormattingPreservesMeaningAndIsIdempotent) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_file(input);
  SourceManager sources;
  FileId id = sources.add(input.string(), text);
  DiagnosticList diagnostics;
  std::string once = format_source(sources.file(id), id, diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  FileId id2 = sources.add(input.string(), once);
  std::string twice = format_source(sources.file(id2), id2, diagnostics);
  EXPECT_EQ(once, twice);
  CompileOptions options;
  options.line_directives = false;
  auto scene = scene_directive(input, text);
  CompileOutput before = compile_text_with(text, options, scene, input.filename().string());
  CompileOutput after = compile_text_with(once, options, scene, input.filename().string());
  ASSERT_TRUE(before.result.ok) << before.human;
  ASSERT_TRUE(after.result.ok) << after.human;
  ASSERT_FALSE(before.result.glsl.empty());
  EXPECT_EQ(before.result.glsl, after.result.glsl);
}

INSTANTIATE_TEST_SUITE_P(Inputs, Golden, ::testing::ValuesIn(golden_inputs()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& input) {
                           return test_name_for(input.param);
                         });

}  // namespace
}  // namespace lightshop::compiler::testing
