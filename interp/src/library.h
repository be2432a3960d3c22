#pragma once
// The standard library on the CPU: every function of stdlib/library.def, with the GLSL built-ins'
// semantics in single precision and the Li functions as stdlib/glsl/*.glsl define them.
#include <string_view>
#include <vector>

#include "values.h"

namespace lightshop::interp {

// The operation behind a library function name, or -1 when the interpreter lacks it (a test
// checks that no name of library.def is missing).
int library_op(std::string_view name);

struct LibraryContext {
  const Inputs& inputs;
  int num_cameras = 1;
};

// Calls library overload `overload` (whose operation is `op`) on `args` (already converted to
// the parameter types).
Value call_library(int op, const compiler::BuiltinOverload& overload, const std::vector<Value>& args,
                   const LibraryContext& context);

// For the pixel debugger: where LiSampleLF(args[0], args[1]) meets a two-plane light field, as
// (u, v, s, t) in its local frame (docs/lightfield-format.md). False when the id has no two-plane
// colour light field or the ray is parallel to its planes.
bool sample_coordinates(const std::vector<Value>& args, const LibraryContext& context, float uvst[4]);

// Matrix helpers the evaluator's operators share with the library (column-major lanes).
void matrix_product(const Value& a, const Value& b, Value& out);       // mat * mat
void matrix_times_vector(const Value& m, const Value& v, Value& out);  // mat * vec
void vector_times_matrix(const Value& v, const Value& m, Value& out);  // vec * mat

}  // namespace lightshop::interp
