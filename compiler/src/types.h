#pragma once
// Interned types: each distinct type exists once, so type equality is pointer equality. The
// scalars, vectors, matrices and LtRay are built once per process and shared by every TypeTable
// (so the standard library's overloads, parsed once, name the same types as every compilation);
// array and struct types are interned per table.
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::compiler {

enum class TypeKind { Error, Void, Bool, Int, Float, Vector, Matrix, Ray, Array, Struct };

struct Type;
// One field of a struct type, in declaration order.
struct StructField {
  std::string name;
  const Type* type = nullptr;
};

struct Type {
  TypeKind kind = TypeKind::Error;
  TypeKind scalar = TypeKind::Error;  // Vector: Bool, Int or Float; Matrix: Float; scalars: themselves
  int size = 0;  // Vector: 2..4; Matrix: 3 or 4 (square); Array: length; Struct: nesting depth
  const Type* element = nullptr;    // Array: element type
  std::string name;                 // LightShop spelling: "LtVec3", "LtFloat[4]"
  std::string glsl;                 // GLSL spelling: "vec3", "float[4]"
  std::vector<StructField> fields;  // Struct: the fields, in order

  // Struct: the index of field `n`, or -1.
  int field_index(std::string_view n) const {
    for (size_t i = 0; i < fields.size(); ++i)
      if (fields[i].name == n) return int(i);
    return -1;
  }
  // Whether the type holds an array (itself, or a field at any depth).
  bool holds_array() const;

  bool is_error() const { return kind == TypeKind::Error; }
  bool is_scalar() const {
    return kind == TypeKind::Bool || kind == TypeKind::Int || kind == TypeKind::Float;
  }
  bool is_numeric_scalar() const { return kind == TypeKind::Int || kind == TypeKind::Float; }
  bool is_vector() const { return kind == TypeKind::Vector; }
  bool is_matrix() const { return kind == TypeKind::Matrix; }
  // Scalars count 1 component, vectors their size, matrices size*size.
  int components() const;
  // Bool/Int/Float for scalars and vectors; Float for matrices.
  TypeKind base() const { return is_scalar() ? kind : scalar; }
};

class TypeTable {
 public:
  TypeTable();
  const Type* error() const { return shared_.error; }
  const Type* void_type() const { return shared_.void_type; }
  const Type* boolean() const { return shared_.boolean; }
  const Type* integer() const { return shared_.integer; }
  const Type* floating() const { return shared_.floating; }
  const Type* ray() const { return shared_.ray; }
  // `n` == 1 gives the scalar.
  const Type* vector(TypeKind scalar, int n) const;
  const Type* matrix(int n) const;
  const Type* array(const Type* element, int length);
  // Same shape with another base (vec3 -> ivec3).
  const Type* with_base(const Type* t, TypeKind base) const;
  // A LightShop or GLSL type name (a struct this table declares included), or nullptr.
  const Type* by_name(std::string_view name) const;
  // Declares the struct `name` (fields added by the caller, through the returned pointer, before
  // any use); `glsl` is its GLSL spelling.
  Type* declare_struct(std::string name, std::string glsl);

 private:
  // The types every table shares, built on first use and never changed after (so tables on
  // several threads may share them).
  struct Shared {
    Shared();
    std::deque<Type> storage;
    const Type* error;
    const Type* void_type;
    const Type* boolean;
    const Type* integer;
    const Type* floating;
    const Type* ray;
    const Type* vectors[3][3];  // [bool,int,float][2..4]
    const Type* matrices[2];    // mat3, mat4
  };
  static const Shared& shared();
  const Shared& shared_;
  std::deque<Type> arrays_;   // this table's array types
  std::deque<Type> structs_;  // this table's struct types
};

}  // namespace lightshop::compiler
