// Failing inputs: fail/*.lsl and paper/*typo*.lsl. Each expected diagnostic is written on the line
// it refers to, as `//~ error[CODE]: message fragment` (or `//~^` for the line above, `//~v` for the
// line below; `warning[...]` for warnings; `//~ note: fragment` on the line a note points to, or on
// its diagnostic's line when it has no place). The check is exhaustive: every diagnostic and note
// must be expected and every expectation met, so a cascade of follow-up errors fails the test, and
// a file that expects an error must fail to compile (one that expects only warnings must compile).
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "support.h"

namespace lightshop::compiler::testing {

struct Expectation {
  uint32_t line = 0;
  std::string severity;  // error, warning or note
  std::string code;      // empty for notes
  std::string fragment;
};

std::vector<Expectation> parse_expectations(const std::string& text) {
  std::vector<Expectation> out;
  std::istringstream lines(text);
  std::string line;
  uint32_t number = 0;
  static const std::regex pattern(
      R"(^//~(\^*|v?)\s*(?:(error|warning)\[([A-Z][0-9]{4})\]|(note)):?\s*(.*)$)");
  while (std::getline(lines, line)) {
    ++number;
    // A line may hold several expectations (a diagnostic and its notes), each starting at `//~`.
    for (size_t at = line.find("//~"); at != std::string::npos;) {
      size_t next = line.find("//~", at + 3);
      std::string piece = line.substr(at, next == std::string::npos ? std::string::npos : next - at);
      at = next;
      std::smatch m;
      if (!std::regex_search(piece, m, pattern)) continue;
      Expectation e;
      std::string shift = m[1];
      if (shift == "v")
        e.line = number + 1;
      else
        e.line = number - uint32_t(shift.size());
      e.severity = m[4].matched ? std::string(m[4]) : std::string(m[2]);
      e.code = m[3];
      e.fragment = m[5];
      while (!e.fragment.empty() && (e.fragment.back() == ' ' || e.fragment.back() == '\r'))
        e.fragment.pop_back();
      out.push_back(e);
    }
  }
  return out;
}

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

// One produced diagnostic or note, reduced to what an expectation states.
struct Produced {
  uint32_t line = 0;
  std::string severity;
  std::string code;
  std::string message;
};

std::vector<Produced> produced_in_program(const CompileOutput& out) {
  std::vector<Produced> produced;
  for (const Diagnostic& d : out.result.diagnostics.all()) {
    if (d.span.file != 0) continue;  // scene-file diagnostics are checked by the scene tests
    uint32_t line = out.sources.file(0).position(d.span.begin).line;
    produced.push_back({line, d.severity == Severity::Error ? "error" : "warning", d.code, d.message});
    for (const DiagnosticNote& note : d.notes) {
      // A note without a place of its own belongs to its diagnostic's line.
      uint32_t note_line = line;
      if (note.has_span && note.span.file == 0)
        note_line = out.sources.file(0).position(note.span.begin).line;
      if (note.has_span && note.span.file != 0) continue;
      produced.push_back({note_line, "note", "", note.message});
    }
  }
  return produced;
}

class Fail : public ::testing::TestWithParam<std::filesystem::path> {};

TEST(FailInputs, AreThere) {
  EXPECT_GE(fail_inputs().size(), 20u);
}

TEST_P(Fail, EveryDiagnosticIsExpectedAndEveryExpectationMet) {
  const std::filesystem::path& input = GetParam();
  std::string text = read_file(input);
  std::vector<Expectation> expected = parse_expectations(text);
  ASSERT_FALSE(expected.empty()) << input << " has no `//~` expectations";
  CompileOutput out = compile_text(text, Target::Glsl450, scene_directive(input, text), input.string());
  std::vector<bool> matched(expected.size(), false);
  for (const Produced& p : produced_in_program(out)) {
    bool found = false;
    for (size_t i = 0; i < expected.size(); ++i) {
      const Expectation& e = expected[i];
      if (matched[i] || e.line != p.line || e.code != p.code || e.severity != p.severity) continue;
      if (p.message.find(e.fragment) == std::string::npos) continue;
      matched[i] = true;
      found = true;
      break;
    }
    EXPECT_TRUE(found) << "unexpected at line " << p.line << ": " << p.severity
                       << (p.code.empty() ? "" : "[" + p.code + "]") << ": " << p.message << "\n"
                       << out.human;
  }
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(matched[i]) << "expected " << expected[i].severity << "[" << expected[i].code << "] at line "
                            << expected[i].line << " (" << expected[i].fragment << ")\n"
                            << out.human;
  bool expects_error = std::any_of(expected.begin(), expected.end(),
                                   [](const Expectation& e) { return e.severity == "error"; });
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
