// Golden tests: each golden/*.lsl and paper/*.lsl (but the misprinted *typo* ones) compiles for
// every GLSL target to exactly its NAME.lsl.expected.TARGET.glsl, and glslang accepts every
// expected file. LIGHTSHOP_UPDATE_GOLDEN=1 rewrites the expected files instead of comparing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

struct TargetInfo {
  Target target;
  const char* suffix;
};
constexpr TargetInfo kTargets[] = {{Target::Glsl330, "330"}, {Target::Glsl450, "450"}, {Target::GlslEs300, "es300"}};

std::vector<std::filesystem::path> golden_inputs() {
  std::vector<std::filesystem::path> inputs;
  for (const char* dir : {"golden", "paper"})
    for (const auto& entry : std::filesystem::directory_iterator(test_dir() / dir)) {
      auto p = entry.path();
      if (p.extension() == ".lsl" && p.filename().string().find("typo") == std::string::npos) inputs.push_back(p);
    }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

// The first differing line, not the whole text: expected files are long.
std::string first_difference(const std::string& got, const std::string& want, const std::filesystem::path& file) {
  std::istringstream a(got), b(want);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
    if (!ha && !hb) return "outputs differ only in line endings";
    if (!ha || !hb || la != lb)
      return file.string() + ":" + std::to_string(line) + ": output differs (LIGHTSHOP_UPDATE_GOLDEN=1 rewrites it)\n  expected: " +
             (hb ? lb : "<end of file>") + "\n  actual:   " + (ha ? la : "<end of file>");
  }
}

TEST(Golden, EveryInputMatchesItsExpectedGlslForEveryTarget) {
  bool update = std::getenv("LIGHTSHOP_UPDATE_GOLDEN") != nullptr;
  auto inputs = golden_inputs();
  ASSERT_GE(inputs.size(), 10u);
  for (const auto& input : inputs) {
    std::string text = read_file(input);
    for (const TargetInfo& t : kTargets) {
      SCOPED_TRACE(input.filename().string() + " for " + t.suffix);
      CompileOutput out = compile_text(text, t.target, scene_directive(input, text), input.filename().string());
      ASSERT_TRUE(out.result.ok) << out.human;
      EXPECT_EQ(out.result.diagnostics.all().size(), 0u) << out.human;
      std::filesystem::path expected = input;
      expected += std::string(".expected.") + t.suffix + ".glsl";
      if (update) {
        write_file(expected, out.result.glsl);
        continue;
      }
      ASSERT_TRUE(std::filesystem::exists(expected)) << "missing " << expected << " (run with LIGHTSHOP_UPDATE_GOLDEN=1)";
      std::string want = read_file(expected);
      if (out.result.glsl != want) ADD_FAILURE() << first_difference(out.result.glsl, want, expected);
      std::string log;
      EXPECT_TRUE(glslang_accepts(want, t.target, &log)) << expected << ":\n" << log;
    }
  }
}

TEST(Golden, OutputIsByteIdenticalAcrossRuns) {
  for (const auto& input : golden_inputs()) {
    std::string text = read_file(input);
    auto scene = scene_directive(input, text);
    CompileOutput a = compile_text(text, Target::Glsl450, scene);
    CompileOutput b = compile_text(text, Target::Glsl450, scene);
    EXPECT_EQ(a.result.glsl, b.result.glsl) << input;
  }
}

// SPIR-V targets OpenGL 4.5 with ARB_gl_spirv (docs/glsl-interface.md, "SPIR-V"): spirv-val
// accepts every module for that environment, and glslangValidator -G (OpenGL SPIR-V rules, no
// automatic mapping) accepts the GLSL it was made from, so every uniform has its location and
// every sampler its binding.
TEST(Golden, SpirvIsValidForOpenGl45) {
  auto dir = std::filesystem::temp_directory_path() / ("golden_spirv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& input : golden_inputs()) {
    std::string text = read_file(input);
    CompileOutput out = compile_text(text, Target::SpirV, scene_directive(input, text));
    ASSERT_TRUE(out.result.ok) << input << "\n" << out.human;
    ASSERT_GT(out.result.spirv.size(), 5u);
    EXPECT_EQ(out.result.spirv[0], 0x07230203u) << "SPIR-V magic number";
    auto spv = dir / (input.stem().string() + ".spv");
    write_file(spv, std::string(reinterpret_cast<const char*>(out.result.spirv.data()),
                                out.result.spirv.size() * 4));
    std::string log;
    EXPECT_EQ(run_command("spirv-val --target-env opengl4.5 " + spv.string(), &log), 0) << input << "\n"
                                                                                        << log;
    auto frag = dir / (input.stem().string() + ".frag");
    write_file(frag, out.result.glsl);
    EXPECT_EQ(run_command("glslangValidator -G -o " + (dir / "g.spv").string() + " " + frag.string(), &log),
              0)
        << input << "\n"
        << log;
    EXPECT_FALSE(out.result.interface.spirv_locations.empty()) << input;
    for (const auto& [name, location] : out.result.interface.spirv_locations)
      EXPECT_NE(out.result.glsl.find("layout(location = " + std::to_string(location) + ") uniform "),
                std::string::npos)
          << name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lightshop::compiler::testing

#include "lightshop/compiler/format.h"

namespace lightshop::compiler::testing {
namespace {

// `lsc --format` keeps meaning: the formatted program compiles to the same GLSL (without line
// directives, which move), and formatting twice changes nothing.
TEST(Format, PreservesMeaningAndIsIdempotent) {
  for (const char* dir : {"golden", "paper"}) {
    for (const auto& entry : std::filesystem::directory_iterator(test_dir() / dir)) {
      auto input = entry.path();
      if (input.extension() != ".lsl" || input.filename().string().find("typo") != std::string::npos) continue;
      SCOPED_TRACE(input.filename().string());
      std::string text = read_file(input);
      SourceManager sources;
      FileId id = sources.add(input.string(), text);
      DiagnosticList diagnostics;
      std::string once = format_source(sources.file(id), id, diagnostics);
      ASSERT_FALSE(diagnostics.has_errors());
      FileId id2 = sources.add(input.string(), once);
      std::string twice = format_source(sources.file(id2), id2, diagnostics);
      EXPECT_EQ(once, twice);
      auto glsl = [&](const std::string& source) {
        SourceManager s;
        FileId f = s.add(input.filename().string(), source);
        CompileOptions options;
        options.line_directives = false;
        SceneSymbols symbols;
        return compile(s, f, options).glsl;
      };
      auto scene = scene_directive(input, text);
      if (scene.empty()) {
        EXPECT_EQ(glsl(text), glsl(once));
      }
    }
  }
}

}  // namespace
}  // namespace lightshop::compiler::testing
