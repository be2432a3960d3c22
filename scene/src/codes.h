#pragma once
// The scene library's names for its codes (S), expanded from the one registry,
// diagnostics/include/lightshop/diagnostics/codes.def, where each is declared with its meaning.
#include <string_view>

namespace lightshop::scene::codes {

#define LIGHTSHOP_SCENE_CODE(name, code, phase, meaning) inline constexpr std::string_view name = code;
#include "lightshop/diagnostics/codes.def"

}  // namespace lightshop::scene::codes
