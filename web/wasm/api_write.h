#pragma once
// The JSON writers of the API's shapes (api.h), and what an exported function returns with them.
#include <nlohmann/json.hpp>

#include "api.h"
#include "lightshop/compiler/shape/interface_write.h"

namespace lightshop::shape {
#define LIGHTSHOP_JSON_DEF "api_shape.def"
#include "lightshop/compiler/shape/write.inc"
#undef LIGHTSHOP_JSON_DEF
}  // namespace lightshop::shape

namespace lightshop::web {

// `j` as the string a C function of the API returns: valid until the next call of any of them.
const char* give_json(const nlohmann::json& j);

// What `function` returns (exports.def's RESULT for it), as the JSON text it returns.
template <auto function>
const char* give(const typename Returns<function>::type& value) {
  return give_json(nlohmann::json(value));
}

}  // namespace lightshop::web
