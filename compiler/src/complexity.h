#pragma once
// The complexity budget (docs/language.md, "Complexity budget"): an estimate of how much code
// the GL driver compiles for a checked program, made before any driver sees it, so that an
// absurd program is a clear error (E0500) rather than a driver that exhausts the machine's
// memory. `lsc` and `lsrender` both compile through compile(), which applies it.
#include <cstdint>

#include "checker.h"
#include "lightshop/diagnostics/diagnostics.h"

namespace lightshop::compiler {

// Units of the estimate: one per expression node and statement, with every call to a user
// function counted as its whole body (drivers inline every call) and the library's heavy
// functions at their `cost` in library.def (a quadralinear LiSampleLF is ~1 000 nodes of GLSL
// once inlined; on llvmpipe each call costs about 4.6 MB of compile memory, 400 calls ≈ 2 GB).
// The budget itself, kComplexityBudget, is public (compiler.h).

// The estimate for `main` (loops as the writer emits them: a light loop's body twice). Also
// decides every loop's iterations per pass (loop_shape.h), which depend on its body's weight,
// into program.iterations_per_pass.
int64_t estimate_complexity(CheckedProgram& program);

// Adds E0500 at `main` when the estimate exceeds the budget; returns the estimate.
int64_t check_complexity(CheckedProgram& program, DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
