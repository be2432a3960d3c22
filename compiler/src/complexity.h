#pragma once
// The complexity budget (docs/language.md, "Complexity budget"): an estimate of how much code
// the GL driver compiles for a checked program, made before any driver sees it, so that an
// absurd program is a clear error (E0500) rather than a driver that exhausts the machine's
// memory. With it, the other budgets of docs/language.md ("Limits"): loops one after another
// and nested (E0501), calls nested (E0502) and the scalars a pixel's variables hold (E0503).
// compile() (lsc, lsrender's GL backend) and check_tree() (the interpreter, and so lsrender's
// CPU backend, the language server's pixel trace and the live window's preview) both apply them
// through check_budgets().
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

// Adds E0501 at the loop past a limit when, once every call is inlined, more loops with no loop
// inside run outside every loop than kLoopsInSequenceLimit, or loops nest deeper than
// kLoopNestingLimit: a GL driver's compile time grows by a factor per loop there (llvmpipe's
// LLVM follows its one loop counter from loop to loop). Returns whether the program is within.
bool check_loop_limits(const CheckedProgram& program, DiagnosticList& diagnostics);

// Adds E0500 at `main` when the estimate exceeds the budget; returns the estimate.
int64_t check_complexity(CheckedProgram& program, DiagnosticList& diagnostics);

// Adds E0502 at the call from `main` that starts a chain of more than kCallDepthLimit functions
// active at once, and E0503 at `main` when its variables hold more than kVariableScalarLimit
// scalars at once. Returns whether the program is within both.
bool check_call_chains(const CheckedProgram& program, DiagnosticList& diagnostics);

// Every budget of docs/language.md ("Limits"), in the order compile() and check_tree() apply
// them, so that every backend refuses the same programs: the call chains, the complexity
// budget, then the loop limits when options.loop_limits. Returns the complexity estimate (0 when
// the call chains are past their limits, which it then does not estimate).
int64_t check_budgets(CheckedProgram& program, const CompileOptions& options, DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
