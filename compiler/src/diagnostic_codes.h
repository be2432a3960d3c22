#pragma once
// The compiler's names for its codes (E and W), expanded from the one registry,
// diagnostics/include/lightshop/diagnostics/codes.def, where each is declared with its meaning.
#include <string_view>

namespace lightshop::compiler::codes {

#define LIGHTSHOP_PROGRAM_CODE(name, code, phase, meaning) inline constexpr std::string_view name = code;
#include "lightshop/diagnostics/codes.def"

}  // namespace lightshop::compiler::codes
