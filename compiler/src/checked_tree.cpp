#include "lightshop/compiler/checked_tree.h"

#include "ast.h"
#include "checker.h"
#include "complexity.h"
#include "glsl_writer.h"

namespace lightshop::compiler {

CheckedTree::CheckedTree() = default;
CheckedTree::~CheckedTree() = default;

std::unique_ptr<CheckedTree> check_tree(const SourceManager& sources, FileId file,
                                        const CompileOptions& options, DiagnosticList& diagnostics) {
  auto tree = std::make_unique<CheckedTree>();
  const SourceFile& source = sources.file(file);
  DiagnosticList local;
  tree->file = file;
  tree->tokens = lex(source, file, local);
  tree->module = parse(tree->tokens, source.text(), file, local);
  tree->program = check(*tree->module, source, file, options, local);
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
