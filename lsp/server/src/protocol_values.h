#pragma once
// The JSON values the server's requests and notifications share: positions, severities, required
// fields, and the error a request is answered with when it cannot be.
#include <algorithm>
#include <cstdint>
#include <string>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/server.h"

namespace lightshop::lsp {

using Json = nlohmann::json;

// A request that cannot be answered with a result: answered with this error instead.
struct RequestError {
  int code;
  std::string message;
};

inline Position position_of(const Json& j) {
  if (!j.is_object() || !j.contains("line") || !j.contains("character"))
    throw RequestError{error_code::kInvalidParams, "a position needs `line` and `character`"};
  const Json& line = j.at("line");
  const Json& character = j.at("character");
  if (!line.is_number_integer() || !character.is_number_integer() || line.get<int64_t>() < 0 ||
      character.get<int64_t>() < 0)
    throw RequestError{error_code::kInvalidParams, "`line` and `character` must be unsigned integers"};
  return Position{static_cast<uint32_t>(std::min<int64_t>(line.get<int64_t>(), UINT32_MAX)),
                  static_cast<uint32_t>(std::min<int64_t>(character.get<int64_t>(), UINT32_MAX))};
}

inline Json position_json(Position p) {
  return {{"line", p.line}, {"character", p.character}};
}

inline int severity(Severity s) {
  switch (s) {
    case Severity::Error:
      return 1;
    case Severity::Warning:
      return 2;
  }
  return 1;
}

inline const Json& field(const Json& j, const char* name) {
  if (!j.is_object() || !j.contains(name))
    throw RequestError{error_code::kInvalidParams, std::string("missing `") + name + "`"};
  return j.at(name);
}

inline std::string string_field(const Json& j, const char* name) {
  const Json& v = field(j, name);
  if (!v.is_string())
    throw RequestError{error_code::kInvalidParams, std::string("`") + name + "` must be a string"};
  return v.get<std::string>();
}

}  // namespace lightshop::lsp
