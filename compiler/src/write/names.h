#pragma once
// The GLSL writer's namer (naga's single namer): the GLSL name of every symbol of a checked
// program, kept beside the checker's tables rather than in them, so that naming never changes
// the program. The writer and the program interface both read it.
#include <string>
#include <string_view>
#include <vector>

#include "../checker.h"

namespace lightshop::compiler {

// The GLSL name of a struct's field: its own, or `lsu_NAME` where the symbol namer would rename
// a symbol of that name (a GLSL word, `__`, a trailing `_`).
std::string glsl_field_name(std::string_view name);

class GlslNames {
 public:
  explicit GlslNames(const CheckedProgram& program);
  // The GLSL name of symbol `symbol`; empty for library constants and scene objects, which are
  // written as their values.
  const std::string& operator[](int symbol) const { return names_[size_t(symbol)]; }

 private:
  std::vector<std::string> names_;  // by symbol index
};

}  // namespace lightshop::compiler
