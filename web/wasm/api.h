#pragma once
// What the files of the WebAssembly API (api.cpp, manifest_api.cpp) and its TypeScript generator
// (types.cpp) share: the exported functions (exports.def) and the shapes of what they return
// (api_shape.def, compiler/include/lightshop/compiler/shape/shape.h).
#include "lightshop/compiler/shape/interface.h"

namespace lightshop::shape {
using Vec4 = std::array<double, 4>;  // the page's shapes' own tuple
#define LIGHTSHOP_JSON_DEF "api_shape.def"
#include "lightshop/compiler/shape/structs.inc"
#undef LIGHTSHOP_JSON_DEF
}  // namespace lightshop::shape

extern "C" {
#define LIGHTSHOP_EXPORT(name, ret, params, result) ret name params;
#include "exports.def"
}

namespace lightshop::web {

// What an exported function returns to the page (exports.def): Text (a plain string), Value (the
// number itself) or a shape, written as JSON text.
struct Text {};
struct Value {};
template <auto function>
struct Returns;
using namespace lightshop::shape;
#define LIGHTSHOP_EXPORT(name, ret, params, result) \
  template <>                                       \
  struct Returns<&::name> {                         \
    using type = result;                            \
  };
#include "exports.def"

}  // namespace lightshop::web
