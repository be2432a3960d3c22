// The one registry of diagnostic codes (diagnostics/include/lightshop/diagnostics/codes.def) and
// its one coverage test, over every family (E, W, S, R, LF): each code is documented in
// docs/diagnostics.md with the registry's phase and meaning, and produced by a test. Programs and
// scene files are run here: the fail suites (tests/compiler/fail/, tests/scene/fail/) and the
// inputs a file cannot hold. R and LF codes need GL or light-field data, so their tests live with
// the runtime and the light-field library; here each must be expected by one of those tests (its
// code written in an assertion there).
#include "lightshop/diagnostics/codes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "diagnostic_codes.h"
#include "expectations.h"
#include "lightshop/scene/scene.h"
#include "support.h"

namespace lightshop::compiler::testing {
std::set<std::string> codes_exercised_by_fail_tests();
std::set<std::string> codes_of_programs_of_several_files();  // imports_test.cpp

namespace {

// Codes only a bug in LightShop produces: no input may, and none does.
const std::set<std::string> kOnlyABugProduces = {std::string(codes::kInternalGlslRejected)};

// The codes a file of the fail suites cannot carry, produced here from the inputs they need.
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
  // An output lsc cannot write (a folder where the file would go), which lsc reports itself.
  {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("codes_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "out.glsl");
    write_file(dir / "s.lsl", "LtColor main(LtVec2 p) { return LtVec4(0); }\n");
    std::string out;
    run_command(std::string(LSC_PATH) + " " + (dir / "s.lsl").string() + " -o " + (dir / "out.glsl").string(),
                &out);
    static const std::regex reported(R"(error\[([A-Z]+[0-9]+)\])");
    for (std::sregex_iterator it(out.begin(), out.end(), reported), end; it != end; ++it)
      codes.insert((*it)[1]);
    std::filesystem::remove_all(dir);
  }
  // A scene file that cannot be read (a file that is missing).
  DiagnosticList scene_diagnostics;
  scene::load_scene(test_dir() / "no-such-scene.toml", sources, scene_diagnostics);
  add(scene_diagnostics);
  return codes;
}

std::set<std::string> codes_of_scene_fail_files() {
  std::set<std::string> codes;
  for (const std::filesystem::path& input :
       test_support::files_in(test_dir().parent_path() / "scene" / "fail", ".toml")) {
    SourceManager sources;
    DiagnosticList diagnostics;
    scene::load_scene(input, sources, diagnostics);
    for (const Diagnostic& d : diagnostics.all()) codes.insert(d.code);
  }
  return codes;
}

// Every R or LF code written in the runtime's and the light-field library's tests.
std::set<std::string> codes_expected_by_runtime_and_lightfield_tests() {
  std::set<std::string> codes;
  static const std::regex code(R"(\b(R[0-9]{4}|LF[0-9]{3})\b)");
  for (const char* folder : {"runtime", "lightfield", "live", "python"}) {
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(test_dir().parent_path() / folder)) {
      if (!entry.is_regular_file()) continue;
      std::string text = read_file(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), code), end; it != end; ++it)
        codes.insert((*it)[1]);
    }
  }
  return codes;
}

TEST(Codes, EveryCodeIsProducedByATest) {
  std::set<std::string> seen = codes_exercised_by_fail_tests();
  for (const std::set<std::string>& more :
       {codes_of_inputs_a_file_cannot_hold(), codes_of_scene_fail_files(),
        codes_of_programs_of_several_files(), codes_expected_by_runtime_and_lightfield_tests()})
    seen.insert(more.begin(), more.end());
  for (const ::lightshop::codes::CodeInfo& info : ::lightshop::codes::kAll) {
    std::string code(info.code);
    if (kOnlyABugProduces.count(code)) {
      EXPECT_FALSE(seen.count(code)) << code << " is said to come only from a bug, but a test produced it";
      continue;
    }
    EXPECT_TRUE(seen.count(code)) << "no test produces " << code << " (" << info.meaning << ")";
  }
}

TEST(Codes, EveryCodeIsDocumentedWithItsMeaning) {
  std::string doc = read_file(test_dir().parent_path().parent_path() / "docs" / "diagnostics.md");
  // The tables' rows: | CODE | phase | meaning |
  std::map<std::string, std::pair<std::string, std::string>> rows;
  static const std::regex row(R"(^\| ([A-Z]+[0-9]+) \| ([^|]+) \| (.+) \|$)");
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, row)) rows[m[1]] = {m[2], m[3]};
  }
  std::set<std::string> registered;
  for (const ::lightshop::codes::CodeInfo& info : ::lightshop::codes::kAll) {
    std::string code(info.code);
    registered.insert(code);
    auto it = rows.find(code);
    if (it == rows.end()) {
      ADD_FAILURE() << code << " is documented nowhere in docs/diagnostics.md";
      continue;
    }
    EXPECT_EQ(it->second.first, info.phase) << code;
    EXPECT_EQ(it->second.second, info.meaning) << code;
  }
  for (const auto& [code, text] : rows)
    EXPECT_TRUE(registered.count(code)) << code << " is documented but not in codes.def";
}

TEST(Codes, CodesAreUnique) {
  std::set<std::string_view> codes;
  for (const ::lightshop::codes::CodeInfo& info : ::lightshop::codes::kAll)
    EXPECT_TRUE(codes.insert(info.code).second) << info.code;
}

}  // namespace
}  // namespace lightshop::compiler::testing
