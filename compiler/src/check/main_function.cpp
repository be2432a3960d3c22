// `main`'s checks: present, defined once, `LtColor main(LtVec2 currentPixel)`.
#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {

void Checker::check_main() {
  auto [lo, hi] = functions_.equal_range("main");
  if (lo == hi) {
    if (diagnostics_.has_errors()) return;  // a parse error may have eaten it
    Diagnostic* d = error(codes::kBadMain, Span{id_, 0, 0}, "the program has no `main` function");
    help(d, "every program needs `LtColor main(LtVec2 currentPixel)`, run once per output pixel");
    return;
  }
  const SymbolInfo& m = sym(lo->second);
  TypeTable& T = program_->types;
  bool ok = m.param_types.size() == 1 &&
            (m.param_types[0] == T.vector(TypeKind::Float, 2) || m.param_types[0]->is_error()) &&
            (m.type == T.vector(TypeKind::Float, 4) || m.type->is_error()) &&
            m.param_qualifiers[0] == ParamQualifier::In && std::next(lo) == hi;
  if (!ok) {
    Diagnostic* d = error(codes::kBadMain, m.declared_at,
                          "`main` must be declared as `LtColor main(LtVec2 currentPixel)`");
    help(d, "it is run once per output pixel; `currentPixel` is in pixels from the lower-left corner");
    return;
  }
  program_->main = m.decl;
  if (!m.decl->body) error(codes::kBadMain, m.declared_at, "`main` is declared but never defined");
}

}  // namespace lightshop::compiler
