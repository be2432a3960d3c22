// Every diagnostic code in the registry is produced by some test: the fail suite, or the unit
// tests listed here for the codes that need inputs a file cannot hold.
#include <gtest/gtest.h>

#include <set>

#include "diagnostic_codes.h"
#include "support.h"

namespace lightshop::compiler::testing {
std::set<std::string> codes_exercised_by_fail_tests();

namespace {

// The codes a file of the fail suite cannot carry, produced here from the inputs they need.
std::set<std::string> codes_of_inputs_a_file_cannot_hold() {
  std::set<std::string> codes;
  auto add = [&](const DiagnosticList& list) {
    for (const Diagnostic& d : list.all()) codes.insert(d.code);
  };
  // A source over the size limit (a test file of that size would weigh down the repository).
  add(compile_text("LtColor main(LtVec2 p) { return LtVec4(0); }\n" + std::string(17u << 20, ' '))
          .result.diagnostics);
  // A message of the GL driver about a program glslang accepted.
  SourceManager sources;
  FileId id = sources.add("shader.lsl", "LtColor main(LtVec2 p) {\n  return LtVec4(0);\n}\n");
  add(map_driver_log("1:2(3): error: the driver dislikes this\n", sources, id));
  return codes;
}

TEST(Codes, EveryCodeIsExercised) {
  std::set<std::string> seen = codes_exercised_by_fail_tests();
  for (const std::string& code : codes_of_inputs_a_file_cannot_hold()) seen.insert(code);
  for (const codes::CodeInfo& info : codes::kAllCodes) {
    std::string code(info.code);
    if (codes::no_input_produces(info.code)) {
      EXPECT_FALSE(seen.count(code)) << code << " is declared impossible but a test produced it";
      continue;
    }
    EXPECT_TRUE(seen.count(code)) << "no failing test produces " << code << " (" << info.summary << ")";
  }
}

TEST(Codes, CodesAreUnique) {
  std::set<std::string_view> codes;
  for (const codes::CodeInfo& info : codes::kAllCodes) EXPECT_TRUE(codes.insert(info.code).second) << info.code;
}

}  // namespace
}  // namespace lightshop::compiler::testing
