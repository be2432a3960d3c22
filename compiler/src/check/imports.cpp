// Names across the files of a program (docs/language.md, "Imports"): a file sees its own names
// and those of the files it imports, directly or through them; any other file's are E0706.
#include <algorithm>

#include "checker_impl.h"

namespace lightshop::compiler {

void Checker::check_imported_names() {
  auto visible_from = [&](FileId file) -> const std::set<FileId>* {
    for (const auto& [id, visible] : *visibility_)
      if (id == file) return &visible;
    return nullptr;
  };
  std::set<std::pair<FileId, int>> reported;  // one error per name per file
  for (const Reference& r : program_->references) {
    if (r.is_declaration || r.symbol < 0) continue;
    const SymbolInfo& s = sym(r.symbol);
    if (s.function >= 0 || s.declared_at.file == r.span.file) continue;
    if (s.kind != SymbolKind::Function && s.kind != SymbolKind::Variable && s.kind != SymbolKind::Constant &&
        s.kind != SymbolKind::Uniform)
      continue;
    const std::set<FileId>* declaring = visible_from(s.declared_at.file);
    const std::set<FileId>* using_file = visible_from(r.span.file);
    if (!declaring || !using_file || using_file->count(s.declared_at.file)) continue;
    if (!reported.insert({r.span.file, r.symbol}).second) continue;
    Diagnostic* d =
        error(codes::kNotImported, r.span, q(s.name) + " is declared in a file this file does not import");
    note(d, s.declared_at, "declared here");
    help(d, "import that file here, or the file that imports it");
  }
}

}  // namespace lightshop::compiler
