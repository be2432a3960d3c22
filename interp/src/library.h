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

// Matrix helpers the evaluator's operators share with the library (column-major lanes).
void matrix_product(const Value& a, const Value& b, Value& out);        // mat * mat
void matrix_times_vector(const Value& m, const Value& v, Value& out);   // mat * vec
void vector_times_matrix(const Value& v, const Value& m, Value& out);   // vec * mat

}  // namespace lightshop::interp
