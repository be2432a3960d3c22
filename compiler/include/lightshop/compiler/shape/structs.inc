// The C++ structs and enums of the .def named by LIGHTSHOP_JSON_DEF (shape.h). Include inside the
// namespace the shapes belong to.
#define LIGHTSHOP_JSON_ENUM(name) enum class name {
#define LIGHTSHOP_JSON_VALUE(name, enumerator, text) enumerator,
#define LIGHTSHOP_JSON_END_ENUM(name) \
  }                                   \
  ;                                   \
  inline const char* shape_name(const name*) { return #name; }
#define LIGHTSHOP_JSON_OBJECT(name) struct name {
#define LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, key) type member{};
#define LIGHTSHOP_JSON_FIELD(owner, type, member) LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, #member)
#define LIGHTSHOP_JSON_END_OBJECT(name)               \
  bool operator==(const name&) const = default;       \
  }                                                   \
  ;                                                   \
  inline const char* shape_name(const name*) { return #name; }
#include LIGHTSHOP_JSON_DEF
#include "lightshop/compiler/shape/undef.inc"
