#pragma once
// What the tests of the library written in LightShop (stdlib/lsl/) share: a program's text with
// the library files it imports, compiled by the reference interpreter in process.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "lightshop/interp/interpreter.h"

namespace lsl_library_test {

namespace fs = std::filesystem;
inline const fs::path kLibrary = LSL_LIBRARY_DIR;  // `import "lightshop/NAME"` is kLibrary / NAME

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with each `import "NAME";` line replaced by the file it names (relative to `dir`, else
// `lightshop/NAME` in the library folder), once per file, as an import makes those names visible:
// the program as one text, which lsrender takes.
inline std::string with_imports(const std::string& text, const fs::path& dir, std::set<fs::path>& seen) {
  static const std::regex import_line(R"re(^\s*import\s+"([^"]+)"\s*;\s*$)re");
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, import_line)) {
      out += line + "\n";
      continue;
    }
    const std::string name = m[1].str();
    fs::path target = dir / name;
    if (!fs::exists(target) && name.rfind("lightshop/", 0) == 0) target = kLibrary / name.substr(10);
    EXPECT_TRUE(fs::exists(target)) << m[1].str();
    target = fs::weakly_canonical(target);
    if (!seen.insert(target).second) continue;
    out += with_imports(read_file(target), target.parent_path(), seen) + "\n";
  }
  return out;
}

inline std::string with_imports(const std::string& text) {
  std::set<fs::path> seen;
  return with_imports(text, kLibrary, seen);
}

// The value `main` returns for pixel (0, 0) of `program` (its imports resolved), run by the
// reference interpreter; the test fails with the diagnostics when it does not compile.
inline std::array<float, 4> evaluate(const std::string& program) {
  lightshop::SourceManager sources;
  lightshop::FileId file = sources.add("test.lsl", with_imports(program));
  lightshop::DiagnosticList diagnostics;
  auto compiled =
      lightshop::interp::Program::compile(sources, file, lightshop::compiler::CompileOptions{}, diagnostics);
  EXPECT_TRUE(compiled) << lightshop::render_human(diagnostics.all(), sources, 5, false);
  if (!compiled) return {0, 0, 0, 0};
  lightshop::interp::Machine machine(*compiled, lightshop::interp::Inputs{});
  lightshop::interp::Color c = machine.run_pixel(0, 0);
  return {c.r, c.g, c.b, c.a};
}

}  // namespace lsl_library_test
