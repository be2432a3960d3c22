// Go to definition, find references, document highlights.
#include <algorithm>

#include "lightshop/ide/ide.h"

namespace lightshop::ide {

std::optional<int> symbol_at(const Analysis& analysis, uint32_t offset) {
  // `reference_at` includes the end: the cursor may sit just after the identifier.
  const compiler::Reference* ref = analysis.reference_at(offset);
  if (!ref || ref->symbol < 0 || ref->symbol >= static_cast<int>(analysis.symbols.size()))
    return std::nullopt;
  return ref->symbol;
}

std::optional<Span> definition(const Analysis& analysis, uint32_t offset) {
  std::optional<int> symbol = symbol_at(analysis, offset);
  if (!symbol) return std::nullopt;
  const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(*symbol)];
  if (!s.declared_at) return std::nullopt;
  return s.name_span;
}

std::vector<Span> references(const Analysis& analysis, uint32_t offset, bool include_declaration) {
  std::vector<Span> out;
  std::optional<int> symbol = symbol_at(analysis, offset);
  if (!symbol) return out;
  const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(*symbol)];
  for (const compiler::Reference& r : analysis.references) {
    if (r.symbol != *symbol) continue;
    if (r.is_declaration && !include_declaration) continue;
    out.push_back(r.span);
  }
  if (include_declaration && s.declared_at) out.push_back(s.name_span);
  std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) {
    return a.file != b.file ? a.file < b.file : a.begin < b.begin;
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Span& a, const Span& b) {
                          return a.file == b.file && a.begin == b.begin && a.end == b.end;
                        }),
            out.end());
  if (!include_declaration && s.declared_at) {
    const Span& d = s.name_span;
    std::erase_if(out,
                  [&](const Span& x) { return x.file == d.file && x.begin == d.begin && x.end == d.end; });
  }
  return out;
}

std::vector<Span> highlights(const Analysis& analysis, uint32_t offset) {
  return references(analysis, offset, true);
}

}  // namespace lightshop::ide
