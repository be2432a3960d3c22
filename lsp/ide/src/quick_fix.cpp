// Quick fixes from the compiler's suggestions ("did you mean `LiSampleLF`?").
#include "lightshop/ide/ide.h"

namespace lightshop::ide {
namespace {

// The name in "did you mean `NAME`?", if the text has one.
std::optional<std::string> suggestion(const std::string& text) {
  const std::string lead = "did you mean `";
  size_t at = text.find(lead);
  if (at == std::string::npos) return std::nullopt;
  size_t begin = at + lead.size();
  size_t end = text.find('`', begin);
  if (end == std::string::npos || end == begin) return std::nullopt;
  std::string name = text.substr(begin, end - begin);
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return std::nullopt;
  return name;
}

}  // namespace

std::vector<QuickFix> quick_fixes(const Analysis& analysis, const SourceFile& file,
                                  FileId id, uint32_t begin, uint32_t end) {
  std::vector<QuickFix> out;
  for (const Diagnostic& d : analysis.diagnostics.all()) {
    if (d.span.file != id || d.span.end < begin || d.span.begin > end) continue;
    std::optional<std::string> name = suggestion(d.message);
    for (const DiagnosticNote& n : d.notes) {
      if (name) break;
      name = suggestion(n.message);
    }
    if (!name) continue;
    // The fix replaces the identifier the diagnostic points at (its span may be wider: a call).
    Span target = word_at(file, id, d.span.begin);
    if (target.end <= target.begin) continue;
    std::string current = file.text().substr(target.begin, target.end - target.begin);
    if (current == *name) continue;
    out.push_back(QuickFix{"Change `" + current + "` to `" + *name + "`",
                           {TextEdit{target, *name}}, d.code, d.span});
  }
  return out;
}

}  // namespace lightshop::ide
