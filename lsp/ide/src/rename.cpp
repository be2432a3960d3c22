// Rename: every occurrence of a user symbol, refused where the new name would not mean the same.
#include <algorithm>

#include "lightshop/ide/ide.h"

namespace lightshop::ide {

std::optional<RenameTarget> prepare_rename(const Analysis& analysis, uint32_t offset, std::string* why) {
  auto refuse = [&](std::string message) -> std::optional<RenameTarget> {
    if (why) *why = std::move(message);
    return std::nullopt;
  };
  const compiler::Reference* ref = analysis.reference_at(offset);
  if (!ref || ref->symbol < 0 || ref->symbol >= static_cast<int>(analysis.symbols.size())) {
    int ti = token_index_at(analysis, offset);
    if (ti >= 0) {
      const compiler::Token& t = analysis.tokens[static_cast<size_t>(ti)];
      if (t.kind == compiler::TokenKind::Identifier && find_builtin(t.text)) {
        std::string message = "`";
        message.append(t.text);
        message.append("` is part of the standard library and cannot be renamed");
        return refuse(std::move(message));
      }
    }
    return refuse("there is no symbol to rename here");
  }
  const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(ref->symbol)];
  using K = compiler::SymbolKind;
  if (s.kind == K::BuiltinFunction || s.kind == K::BuiltinConstant)
    return refuse("`" + s.name + "` is part of the standard library and cannot be renamed");
  if (s.kind == K::SceneCamera || s.kind == K::SceneLightField)
    return refuse("`" + s.name + "` is named by the scene file; rename it there");
  // The files of a program share their file-scope names, and an edit here renames no other
  // file's uses (docs/editors.md): an imported name, or one another file may use, is refused.
  if (analysis.files.size() > 1 && s.parent < 0)
    return refuse("`" + s.name +
                  "` is a file-scope name of a program of several files (imports); renaming it here would "
                  "break the files that use it");
  return RenameTarget{ref->span, s.name};
}

RenameResult rename(const Analysis& analysis, uint32_t offset, const std::string& new_name) {
  RenameResult result;
  std::string why;
  std::optional<RenameTarget> target = prepare_rename(analysis, offset, &why);
  if (!target) {
    result.error = why;
    return result;
  }
  for (const compiler::BuiltinInfo& b : compiler::builtin_info()) {
    if (b.name == new_name) {
      result.error = "`" + new_name + "` is a standard library name";
      return result;
    }
  }
  if (std::string problem = compiler::user_name_problem(new_name); !problem.empty()) {
    result.error = problem;
    return result;
  }
  if (new_name == target->name) return result;
  int symbol = *symbol_at(analysis, offset);
  std::vector<Span> spans = references(analysis, offset, true);
  // The new name must not capture or be captured by another declaration visible at any use.
  for (const Span& span : spans) {
    for (int other : analysis.visible_at(span.begin)) {
      if (other == symbol || other < 0 || other >= static_cast<int>(analysis.symbols.size())) continue;
      if (analysis.symbols[static_cast<size_t>(other)].name == new_name) {
        result.error = "`" + new_name + "` is already declared where `" + target->name + "` is used";
        return result;
      }
    }
  }
  // Uses of another symbol of the new name inside the renamed symbol's scope would be captured.
  const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(symbol)];
  for (const compiler::Reference& r : analysis.references) {
    if (r.symbol == symbol || r.symbol < 0 || r.symbol >= static_cast<int>(analysis.symbols.size())) continue;
    if (analysis.symbols[static_cast<size_t>(r.symbol)].name != new_name) continue;
    if (r.span.file == s.scope.file && r.span.begin >= s.scope.begin && r.span.end <= s.scope.end) {
      result.error = "`" + new_name + "` is already used in the scope of `" + target->name + "`";
      return result;
    }
  }
  result.edits = std::move(spans);
  return result;
}

}  // namespace lightshop::ide
