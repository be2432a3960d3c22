#pragma once
// What the files of the WebAssembly API (api.cpp, manifest_api.cpp) share.
#include <nlohmann/json.hpp>

namespace lightshop::web {

// `j` as the string a C function of the API returns: valid until the next call of any of them.
const char* give(const nlohmann::json& j);

}  // namespace lightshop::web
