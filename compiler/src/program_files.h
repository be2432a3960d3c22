#pragma once
// The front end over a program's files (docs/language.md, "Imports"): the program's own file is
// lexed, the `import` directives found in its tokens, each imported file found and read through
// the ImportLoader (limits checked first), and so on, each file once; then every file is parsed,
// imports before importers, into one module whose spans name their file. Nothing is pasted.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ast.h"
#include "lightshop/compiler/imports.h"

namespace lightshop::compiler {

// `import "spec";` as written.
struct ImportDirective {
  std::string spec;  // the file name, escapes resolved
  Span span;         // `import` to `;`
  Span spec_span;    // the quoted name
  int target = -1;   // index into ProgramFiles::files, -1 when it was not loaded
};

struct ProgramFile {
  FileId id = 0;
  std::vector<Token> tokens;
  std::vector<ImportDirective> imports;
  std::set<FileId> visible;  // its own id and every file it imports, directly or not
};

struct ProgramFiles {
  // [0] the program's own file, then each imported file once, in the order they were first
  // imported: files[i] is `#line` source string i + 1 and line i + 1 of `lsc --deps`.
  std::vector<ProgramFile> files;
  std::vector<size_t> order;       // indices, every file after the files it imports
  std::unique_ptr<Module> module;  // every file's declarations, in `order`
  bool imports_failed = false;     // an import was not loaded (reported)
  std::vector<FileId> ids() const;
  // For the checker: each file's visible files; empty for a program of one file.
  std::vector<std::pair<FileId, std::set<FileId>>> visibility() const;
};

// The `import` directives of a file's tokens: `import "…" ;` outside every brace.
std::vector<ImportDirective> find_imports(const std::vector<Token>& tokens);

// Loads and parses `root` and everything it imports. Without a loader, an import is E0700.
ProgramFiles load_program(SourceManager& sources, FileId root, ImportLoader* loader,
                          DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
