// The checker's entry point: the order of the passes. Each concern is checked in its own file
// under check/ (checker_impl.h lists them).
#include "checker.h"

#include "check/checker_impl.h"

namespace lightshop::compiler {

std::unique_ptr<CheckedProgram> Checker::run() {
  scopes_.emplace_back();  // global scope
  declare_scene_and_library();
  // Signatures and globals in source order (a parameter's array size may name a constant
  // declared above it), then every body, so functions may be called before their definition.
  for (TopLevel& item : module_.items) {
    if (item.kind == TopLevel::Global)
      check_global(*item.global);
    else if (item.kind == TopLevel::Function)
      collect_function(*item.function);
  }
  for (TopLevel& item : module_.items)
    if (item.kind == TopLevel::Function) check_function(*item.function);
  check_main();
  check_recursion_and_order();
  finish_scene_counts();
  return std::move(program_);
}

std::unique_ptr<CheckedProgram> check(Module& module, const SourceFile& file, FileId id,
                                      const CompileOptions& options, DiagnosticList& diagnostics) {
  return Checker(module, file, id, options, diagnostics).run();
}

}  // namespace lightshop::compiler
