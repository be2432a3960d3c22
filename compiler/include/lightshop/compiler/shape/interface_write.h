#pragma once
// The program interface's JSON writer (interface.def, shape.h): needs nlohmann::json.
#include "lightshop/compiler/shape/interface.h"
#include "lightshop/compiler/shape/write.h"

namespace lightshop::shape {
#define LIGHTSHOP_JSON_DEF "lightshop/compiler/shape/interface.def"
#include "lightshop/compiler/shape/write.inc"
#undef LIGHTSHOP_JSON_DEF
}  // namespace lightshop::shape
