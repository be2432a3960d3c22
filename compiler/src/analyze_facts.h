#pragma once
// What an analysis keeps for the next one (analysis.h's AnalysisFacts): each function body's
// facts (checker.h's FunctionFacts) and what a one-body re-check must find unchanged.
#include <optional>
#include <vector>

#include "checker.h"
#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/scene_symbols.h"

namespace lightshop::compiler {

struct AnalysisFacts {
  FileId file = 0;
  uint32_t text_size = 0;
  bool front_end_clean = false;  // the lexer and the parser reported nothing
  size_t error_count = 0;
  std::optional<SceneSymbols> scene;  // what the file was checked against
  // The symbols declared before any body is checked (the library's constants, the scene's
  // objects, globals and functions): the same in a one-body re-check.
  uint32_t declared_symbols = 0;
  std::vector<Span> items;               // each top-level item's span, in order
  std::vector<FunctionFacts> functions;  // one per function item, in order
};

// The conversions analyze() and analyze_edit() share.
Symbol tool_symbol(const SymbolInfo& s);
bool same_scene(const std::optional<SceneSymbols>& a, const SceneSymbols* b);
// The order of Analysis::expression_types: by position, the outermost first among those that
// start at one place (stable: the checker's pre-order among equal spans).
bool outer_first(const ExpressionType& x, const ExpressionType& y);

}  // namespace lightshop::compiler
