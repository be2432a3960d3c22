#pragma once
// The scene library's names for its codes (S), expanded from the one registry,
// diagnostics/include/lightshop/diagnostics/codes.def, where each is declared with its meaning.
#include <string_view>

namespace lightshop::scene::codes {

#define LIGHTSHOP_SCENE_CODE(name, code, phase, meaning) inline constexpr std::string_view name = code;
#include "lightshop/diagnostics/codes.def"

}  // namespace lightshop::scene::codes

// The values codes the scene library reports for every entry point that sets a value
// (check_uniform_value, change_camera): declared with the runtime's, as `lsrender` reports them.
namespace lightshop::scene::value_codes {

#define LIGHTSHOP_RUNTIME_CODE(name, code, phase, meaning) inline constexpr std::string_view name = code;
#include "lightshop/diagnostics/codes.def"

}  // namespace lightshop::scene::value_codes
