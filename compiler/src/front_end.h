#pragma once
// The front end compile() and check_tree() share: the program's files loaded and parsed into one
// module (program_files.h), then checked as one program.
#include <memory>

#include "checker.h"
#include "program_files.h"

namespace lightshop::compiler {

struct FrontEnd {
  ProgramFiles files;
  Module* module = nullptr;  // files.module
  std::unique_ptr<CheckedProgram> program;
};

// Not checked when an import failed (its errors are the news, not the names it would have given).
inline FrontEnd run_front_end(SourceManager& sources, FileId file, const CompileOptions& options,
                              DiagnosticList& diagnostics) {
  FrontEnd fe;
  fe.files = load_program(sources, file, options.imports, diagnostics);
  fe.module = fe.files.module.get();
  if (fe.files.imports_failed) return fe;
  const FileVisibility visibility = fe.files.visibility();
  fe.program = check(*fe.module, sources.file(file), file, options, diagnostics, nullptr, nullptr,
                     visibility.empty() ? nullptr : &visibility);
  return fe;
}

}  // namespace lightshop::compiler
