// Formatting through the compiler's formatter (the one `lsc --format` uses), as one minimal edit
// so that the editor keeps the cursor and the undo history small.
#include "lightshop/compiler/format.h"
#include "lightshop/ide/ide.h"

namespace lightshop::ide {

std::vector<TextEdit> format(const SourceFile& file, FileId id) {
  DiagnosticList diagnostics;
  std::string formatted = compiler::format_source(file, id, diagnostics);
  const std::string& text = file.text();
  if (formatted == text) return {};
  size_t prefix = 0;
  size_t limit = std::min(text.size(), formatted.size());
  while (prefix < limit && text[prefix] == formatted[prefix]) ++prefix;
  size_t suffix = 0;
  while (suffix < limit - prefix &&
         text[text.size() - 1 - suffix] == formatted[formatted.size() - 1 - suffix])
    ++suffix;
  // Keep UTF-8 sequences whole: an edit boundary inside one would split a character.
  auto continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
  while (prefix > 0 && prefix < text.size() && continuation(text[prefix])) --prefix;
  while (suffix > 0 && text.size() - suffix < text.size() && continuation(text[text.size() - suffix]))
    --suffix;
  return {TextEdit{Span{id, static_cast<uint32_t>(prefix), static_cast<uint32_t>(text.size() - suffix)},
                   formatted.substr(prefix, formatted.size() - suffix - prefix)}};
}

}  // namespace lightshop::ide
