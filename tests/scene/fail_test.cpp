// Failing scene files: fail/*.toml, each with the diagnostics it must give written beside the
// lines they refer to, as `#~ error[CODE]@COL: message fragment` (tests/common/expectations.h).
// One test per file; every diagnostic and note must be expected and every expectation met.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "expectations.h"
#include "lightshop/scene/scene.h"

namespace lightshop::scene {

namespace {

std::vector<std::filesystem::path> scene_fail_inputs() {
  return test_support::files_in(LIGHTSHOP_SCENE_FAIL_DIR, ".toml");
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

class SceneFail : public ::testing::TestWithParam<std::filesystem::path> {};

TEST(SceneFailInputs, AreThere) {
  EXPECT_GE(scene_fail_inputs().size(), 10u);
}

TEST_P(SceneFail, EveryDiagnosticIsExpectedAndEveryExpectationMet) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_text(input);
  std::vector<test_support::Expectation> expected = test_support::parse_expectations(text, "#");
  ASSERT_FALSE(expected.empty()) << input << " has no `#~` expectations";
  SourceManager sources;
  DiagnosticList diagnostics;
  FileId file = sources.add(input.string(), text);
  std::optional<Scene> scene = parse_scene(sources, file, input, diagnostics);
  for (const std::string& problem :
       test_support::mismatches(expected, test_support::produced_in(diagnostics, sources, file)))
    ADD_FAILURE() << problem << "\n" << render_human(diagnostics.all(), sources);
  // Every file here expects an error: the scene must be refused.
  EXPECT_FALSE(scene.has_value());
}

INSTANTIATE_TEST_SUITE_P(Files, SceneFail, ::testing::ValuesIn(scene_fail_inputs()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& input) {
                           std::string name = input.param.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace

}  // namespace lightshop::scene
