// Quick fixes: the fixes the compiler attaches to its diagnostics (Diagnostic::fixes), as edits.
#include "lightshop/ide/ide.h"

namespace lightshop::ide {

std::vector<QuickFix> quick_fixes(const Analysis& analysis, const SourceFile& file, FileId id, uint32_t begin,
                                  uint32_t end) {
  std::vector<QuickFix> out;
  for (const Diagnostic& d : analysis.diagnostics.all()) {
    if (d.span.file != id || d.span.end < begin || d.span.begin > end) continue;
    for (const DiagnosticFix& fix : d.fixes) {
      if (fix.span.file != id || fix.span.end <= fix.span.begin || fix.span.end > file.text().size())
        continue;
      std::string current = file.text().substr(fix.span.begin, fix.span.end - fix.span.begin);
      if (current == fix.replacement) continue;
      out.push_back(QuickFix{"Change `" + current + "` to `" + fix.replacement + "`",
                             {TextEdit{fix.span, fix.replacement}},
                             d.code,
                             d.span});
    }
  }
  return out;
}

}  // namespace lightshop::ide
