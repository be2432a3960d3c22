// nlohmann::json writers (to_json, found by argument-dependent lookup) of the .def named by
// LIGHTSHOP_JSON_DEF (shape.h), for the structs structs.inc declared. Include inside the same
// namespace, after "lightshop/compiler/shape/write.h".
#define LIGHTSHOP_JSON_ENUM(name)                   \
  inline void to_json(nlohmann::json& j, name v) { \
    switch (v) {
#define LIGHTSHOP_JSON_VALUE(name, enumerator, text) \
  case name::enumerator:                             \
    j = text;                                        \
    return;
#define LIGHTSHOP_JSON_END_ENUM(name) \
  }                                   \
  j = nullptr;                        \
  }
#define LIGHTSHOP_JSON_OBJECT(name)                         \
  inline void to_json(nlohmann::json& j, const name& v) { \
    j = nlohmann::json::object();
#define LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, key) ::lightshop::shape::write_field(j, key, v.member);
#define LIGHTSHOP_JSON_FIELD(owner, type, member) LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, #member)
#define LIGHTSHOP_JSON_END_OBJECT(name) }
#include LIGHTSHOP_JSON_DEF
#include "lightshop/compiler/shape/undef.inc"
