#pragma once
// How many iterations a loop statement makes per pass (docs/language.md, "Loops and their
// limit"), decided here once: the GLSL writer emits the loop's body that many times, the
// complexity estimate counts it that many times, and the interpreter runs the same passes, so
// that a loop stops at the same iteration and for the same reason on GL and in the interpreter.
#include <cstdint>
#include <stdexcept>

#include "checker.h"

namespace lightshop::compiler {

// A light loop with no loop inside makes this many iterations a pass, its body emitted that many
// times, so that one loop alone reaches kLoopIterationLimit within kLoopPassLimit (a driver's own
// limit, llvmpipe's 65 535, counts passes).
inline constexpr int kLightLoopIterationsPerPass = 2;
static_assert(kLoopIterationLimit / kLightLoopIterationsPerPass < kLoopPassLimit,
              "a light loop alone must reach the iteration limit");
// Every other loop makes one iteration a pass, and the pass limit, checked first, ends it before
// its iteration limit could: it needs no iteration counter.
static_assert(kLoopPassLimit < kLoopIterationLimit);

bool is_loop(const Stmt* s);
// Whether the body of `loop` holds a loop statement (called functions are not looked into: their
// loops are loops of their own).
bool has_loop_inside(const Stmt* loop);

// The decision, for a loop whose body (condition and step included), every call inlined, weighs
// `body_units` of the complexity estimate: kLightLoopIterationsPerPass for a loop with no loop
// inside and a body lighter than kHeavyLoopBody, else 1. A heavy body emitted twice would double
// what the driver compiles and cost its second copy's overhead in every pass, for iterations no
// pixel needs (a light-field sample 65 000 times a pixel).
int decide_iterations_per_pass(const Stmt* loop, int64_t body_units);

// What the decision was for `loop`, a loop statement of `program` (CheckedProgram::
// iterations_per_pass, filled by estimate_complexity).
inline int iterations_per_pass(const CheckedProgram& program, const Stmt* loop) {
  auto it = program.iterations_per_pass.find(loop);
  if (it == program.iterations_per_pass.end())
    throw std::logic_error("a loop statement whose shape was not decided (estimate_complexity)");
  return it->second;
}

}  // namespace lightshop::compiler
