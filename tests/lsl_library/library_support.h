#pragma once
// What the tests of the library written in LightShop (stdlib/lsl/) share: a program that imports
// it by name (`import "lightshop/eye.lsl";`), compiled by the reference interpreter in process
// through the import loader and search path the tools use.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include "lightshop/compiler/import_files.h"
#include "lightshop/interp/interpreter.h"

namespace lsl_library_test {

namespace fs = std::filesystem;
inline const fs::path kLibrary = LSL_LIBRARY_DIR;  // `import "lightshop/NAME"` is kLibrary / NAME

// The value `main` returns for pixel (0, 0) of `program`, its imports found on the tools' search
// path, run by the reference interpreter; the test fails with the diagnostics when it does not
// compile.
inline std::array<float, 4> evaluate(const std::string& program) {
  lightshop::SourceManager sources;
  lightshop::FileId file = sources.add("test.lsl", program);
  lightshop::compiler::FileImportLoader loader(lightshop::compiler::import_search_path({}));
  lightshop::compiler::CompileOptions options;
  options.imports = &loader;
  lightshop::DiagnosticList diagnostics;
  auto compiled = lightshop::interp::Program::compile(sources, file, options, diagnostics);
  EXPECT_TRUE(compiled) << lightshop::render_human(diagnostics.all(), sources, 5, false);
  if (!compiled) return {0, 0, 0, 0};
  lightshop::interp::Machine machine(*compiled, lightshop::interp::Inputs{});
  lightshop::interp::Color c = machine.run_pixel(0, 0);
  return {c.r, c.g, c.b, c.a};
}

}  // namespace lsl_library_test
