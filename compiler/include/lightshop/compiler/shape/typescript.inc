// Statements that print the TypeScript declarations of the .def named by LIGHTSHOP_JSON_DEF
// (shape.h) to the std::ostream `out`. Include inside a function body, in the namespace of the
// structs structs.inc declared.
#define LIGHTSHOP_JSON_ENUM(name) out << "export type " #name " =";
#define LIGHTSHOP_JSON_VALUE(name, enumerator, text) out << " | '" text "'";
#define LIGHTSHOP_JSON_END_ENUM(name) out << ";\n";
#define LIGHTSHOP_JSON_OBJECT(name) out << "export interface " #name " {\n";
#define LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, key) out << ::lightshop::shape::typescript_field<type>(key);
#define LIGHTSHOP_JSON_FIELD(owner, type, member) LIGHTSHOP_JSON_NAMED_FIELD(owner, type, member, #member)
#define LIGHTSHOP_JSON_END_OBJECT(name) out << "}\n";
#include LIGHTSHOP_JSON_DEF
#include "lightshop/compiler/shape/undef.inc"
