#include "types.h"

namespace lightshop::compiler {

int Type::components() const {
  switch (kind) {
    case TypeKind::Bool:
    case TypeKind::Int:
    case TypeKind::Float:
      return 1;
    case TypeKind::Vector:
      return size;
    case TypeKind::Matrix:
      return size * size;
    default:
      return 0;
  }
}

bool Type::holds_array() const {
  if (kind == TypeKind::Array) return true;
  for (const StructField& f : fields)
    if (f.type->holds_array()) return true;
  return false;
}

namespace {
int base_index(TypeKind k) {
  return k == TypeKind::Bool ? 0 : k == TypeKind::Int ? 1 : 2;
}
}  // namespace

TypeTable::Shared::Shared() {
  auto make = [&](Type t) -> const Type* { return &storage.emplace_back(std::move(t)); };
  error = make(Type{TypeKind::Error, TypeKind::Error, 0, nullptr, "<error>", "<error>"});
  void_type = make(Type{TypeKind::Void, TypeKind::Void, 0, nullptr, "LtVoid", "void"});
  boolean = make(Type{TypeKind::Bool, TypeKind::Bool, 1, nullptr, "LtBool", "bool"});
  integer = make(Type{TypeKind::Int, TypeKind::Int, 1, nullptr, "LtInt", "int"});
  floating = make(Type{TypeKind::Float, TypeKind::Float, 1, nullptr, "LtFloat", "float"});
  ray = make(Type{TypeKind::Ray, TypeKind::Ray, 0, nullptr, "LtRay", "LtRay"});
  const char* lt_prefix[3] = {"LtBVec", "LtIVec", "LtVec"};
  const char* glsl_prefix[3] = {"bvec", "ivec", "vec"};
  TypeKind bases[3] = {TypeKind::Bool, TypeKind::Int, TypeKind::Float};
  for (int b = 0; b < 3; ++b)
    for (int n = 2; n <= 4; ++n)
      vectors[b][n - 2] = make(Type{TypeKind::Vector, bases[b], n, nullptr, lt_prefix[b] + std::to_string(n),
                                    glsl_prefix[b] + std::to_string(n)});
  matrices[0] = make(Type{TypeKind::Matrix, TypeKind::Float, 3, nullptr, "LtMat3", "mat3"});
  matrices[1] = make(Type{TypeKind::Matrix, TypeKind::Float, 4, nullptr, "LtMat4", "mat4"});
}

const TypeTable::Shared& TypeTable::shared() {
  static const Shared types;
  return types;
}

TypeTable::TypeTable() : shared_(shared()) {}

const Type* TypeTable::vector(TypeKind scalar, int n) const {
  if (n == 1) return scalar == TypeKind::Bool ? boolean() : scalar == TypeKind::Int ? integer() : floating();
  if (n < 2 || n > 4) return error();
  return shared_.vectors[base_index(scalar)][n - 2];
}

const Type* TypeTable::matrix(int n) const {
  if (n == 3) return shared_.matrices[0];
  if (n == 4) return shared_.matrices[1];
  return error();
}

const Type* TypeTable::array(const Type* element, int length) {
  for (const Type& a : arrays_)
    if (a.element == element && a.size == length) return &a;
  return &arrays_.emplace_back(Type{TypeKind::Array, TypeKind::Error, length, element,
                                    element->name + "[" + std::to_string(length) + "]",
                                    element->glsl + "[" + std::to_string(length) + "]"});
}

const Type* TypeTable::with_base(const Type* t, TypeKind base) const {
  if (t->is_scalar()) return vector(base, 1);
  if (t->is_vector()) return vector(base, t->size);
  return error();
}

const Type* TypeTable::by_name(std::string_view name) const {
  // LtColor is LtVec4: premultiplied RGBA, interchangeable by design.
  if (name == "LtColor") return vector(TypeKind::Float, 4);
  if (name == "LtVoid" || name == "void") return void_type();
  for (const Type& t : shared_.storage)
    if (t.kind != TypeKind::Error && (t.name == name || t.glsl == name)) return &t;
  for (const Type& t : structs_)
    if (t.name == name) return &t;
  return nullptr;
}

Type* TypeTable::declare_struct(std::string name, std::string glsl) {
  Type t;
  t.kind = TypeKind::Struct;
  t.scalar = TypeKind::Error;
  t.name = std::move(name);
  t.glsl = std::move(glsl);
  return &structs_.emplace_back(std::move(t));
}

}  // namespace lightshop::compiler
