#pragma once
// The checked syntax tree, for tools that run programs rather than translate them (the reference
// interpreter). It is the tree `compile()` checks and writes, after the same front end; the node
// and symbol types are the compiler's own (compiler/src/ast.h, checker.h), reached through the
// `lightshop_compiler_tree` CMake target. Nothing outside the compiler may change the tree.
#include <memory>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/tokens.h"

namespace lightshop::compiler {

struct Module;
struct CheckedProgram;

struct CheckedTree {
  CheckedTree();
  ~CheckedTree();
  CheckedTree(const CheckedTree&) = delete;
  CheckedTree& operator=(const CheckedTree&) = delete;
  FileId file = 0;
  std::vector<FileId> files;  // every file the program reads (CompileResult::files)
  std::vector<Token> tokens;  // the program's own file's
  std::unique_ptr<Module> module;
  std::unique_ptr<CheckedProgram> program;
  ProgramInterface interface;  // what compile() reports for this program
};

// Lexes, parses and checks `file` and what it imports as compile() does, budgets included (E0500 to E0503),
// so that whatever runs the tree refuses what GL refuses. Returns nullptr when there were errors (all in
// `diagnostics`).
std::unique_ptr<CheckedTree> check_tree(SourceManager& sources, FileId file, const CompileOptions& options,
                                        DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
