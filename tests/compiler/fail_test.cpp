// Failing inputs: fail/*.lsl and paper/*typo*.lsl, one test each. Each expected diagnostic is
// written on the line it refers to, as `//~ error[CODE]@COL: message fragment` (or `//~^` for
// the line above, `//~v` for the line below; `warning[...]` for warnings; `//~ note@COL: fragment`
// where a note points, `//~ note: fragment` on its diagnostic's line when it has no place;
// tests/common/expectations.h). The check is exhaustive: every diagnostic and note must be
// expected, at its line and column, and every expectation met, so a cascade of follow-up errors
// fails the test, and a file that expects an error must fail to compile (one that expects only
// warnings must compile).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "expectations.h"
#include "support.h"

namespace lightshop::compiler::testing {

std::vector<std::filesystem::path> fail_inputs() {
  std::vector<std::filesystem::path> inputs = lsl_inputs({"fail"}, Misprints::Exclude);
  for (const auto& misprint : lsl_inputs({"paper"}, Misprints::Only)) inputs.push_back(misprint);
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

// The codes the fail suite produced (used by codes_test.cpp).
std::set<std::string> codes_exercised_by_fail_tests() {
  std::set<std::string> codes;
  for (const auto& input : fail_inputs()) {
    std::string text = read_file(input);
    CompileOutput out = compile_text(text, Target::Glsl450, scene_directive(input, text), input.string());
    for (const Diagnostic& d : out.result.diagnostics.all()) codes.insert(d.code);
  }
  return codes;
}

namespace {

class Fail : public ::testing::TestWithParam<std::filesystem::path> {};

TEST(FailInputs, AreThere) {
  EXPECT_GE(fail_inputs().size(), 20u);
}

TEST_P(Fail, EveryDiagnosticIsExpectedAndEveryExpectationMet) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_file(input);
  std::vector<test_support::Expectation> expected = test_support::parse_expectations(text, "//");
  ASSERT_FALSE(expected.empty()) << input << " has no `//~` expectations";
  CompileOutput out = compile_text(text, Target::Glsl450, scene_directive(input, text), input.string());
  // File 0 is the program; a scene's own diagnostics are the scene fail suite's.
  for (const std::string& problem :
       test_support::mismatches(expected, test_support::produced_in(out.result.diagnostics, out.sources, 0)))
    ADD_FAILURE() << problem << "\n" << out.human;
  bool expects_error = std::any_of(expected.begin(), expected.end(),
                                   [](const test_support::Expectation& e) { return e.severity == "error"; });
  // A file that expects an error must not compile; one that expects only warnings must.
  EXPECT_EQ(out.result.ok, !expects_error) << out.human;
  EXPECT_EQ(out.result.ok, !out.result.diagnostics.has_errors());
  if (expects_error) {
    EXPECT_TRUE(out.result.glsl.empty()) << "GLSL produced for a failing program";
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, Fail, ::testing::ValuesIn(fail_inputs()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& input) {
                           return test_name_for(input.param);
                         });

TEST(FailMisprints, GiveOneErrorWithASuggestion) {
  auto misprints = lsl_inputs({"paper"}, Misprints::Only);
  ASSERT_GE(misprints.size(), 2u);
  for (const auto& input : misprints) {
    SCOPED_TRACE(input.filename().string());
    std::string text = read_file(input);
    CompileOutput out = compile_text(text, Target::Glsl450, scene_directive(input, text), input.string());
    ASSERT_EQ(out.result.diagnostics.all().size(), 1u) << out.human;
    EXPECT_NE(out.human.find("did you mean"), std::string::npos) << out.human;
  }
}

}  // namespace
}  // namespace lightshop::compiler::testing
