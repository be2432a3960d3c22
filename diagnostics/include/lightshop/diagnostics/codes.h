#pragma once
// Every diagnostic code LightShop reports, from the one registry (codes.def): what tools list and
// the coverage test walks. Each layer names its own codes from the same file (compiler/src/
// diagnostic_codes.h, scene/src/codes.h, runtime/error.h, lightfield/error.h).
#include <string_view>

namespace lightshop::codes {

struct CodeInfo {
  std::string_view code;     // "E0201", "S0005", "R0104", "LF501"
  std::string_view phase;    // "names", "scene", "values", "files", ...
  std::string_view meaning;  // one line, as docs/diagnostics.md shows it
};

inline constexpr CodeInfo kAll[] = {
#define LIGHTSHOP_CODE_INFO(name, code, phase, meaning) {code, phase, meaning},
#define LIGHTSHOP_PROGRAM_CODE LIGHTSHOP_CODE_INFO
#define LIGHTSHOP_SCENE_CODE LIGHTSHOP_CODE_INFO
#define LIGHTSHOP_RUNTIME_CODE LIGHTSHOP_CODE_INFO
#define LIGHTSHOP_LIGHTFIELD_CODE LIGHTSHOP_CODE_INFO
#include "lightshop/diagnostics/codes.def"
#undef LIGHTSHOP_CODE_INFO
};

}  // namespace lightshop::codes
