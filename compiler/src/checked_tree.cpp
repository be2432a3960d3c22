#include "lightshop/compiler/checked_tree.h"

#include "ast.h"
#include "checker.h"
#include "complexity.h"
#include "front_end.h"
#include "glsl_writer.h"

namespace lightshop::compiler {

CheckedTree::CheckedTree() = default;
CheckedTree::~CheckedTree() = default;

std::unique_ptr<CheckedTree> check_tree(SourceManager& sources, FileId file, const CompileOptions& options,
                                        DiagnosticList& diagnostics) {
  auto tree = std::make_unique<CheckedTree>();
  DiagnosticList local;
  tree->file = file;
  FrontEnd fe = run_front_end(sources, file, options, local);
  tree->files = fe.files.ids();
  tree->tokens = std::move(fe.files.files.front().tokens);
  tree->module = std::move(fe.files.module);
  tree->program = std::move(fe.program);
  if (!tree->program) {
    diagnostics.append(local);
    return nullptr;
  }
  // The budgets compile() applies, so that the interpreter refuses what GL refuses. The estimate
  // also decides how loops run, as the writer would emit them (loop_shape.h).
  if (!local.has_errors()) check_budgets(*tree->program, options, local);
  bool failed = local.has_errors();
  diagnostics.append(local);
  if (failed) return nullptr;
  // The interface (uniform defaults, scene objects used) comes from checking; nothing is written.
  tree->interface = program_interface(*tree->program, GlslNames(*tree->program), options);
  return tree;
}

}  // namespace lightshop::compiler
