#pragma once
// The program interface's JSON shape (interface.def, shape.h) as C++ structs.
#include "lightshop/compiler/shape/shape.h"

namespace lightshop::shape {
#define LIGHTSHOP_JSON_DEF "lightshop/compiler/shape/interface.def"
#include "lightshop/compiler/shape/structs.inc"
#undef LIGHTSHOP_JSON_DEF
}  // namespace lightshop::shape
