#pragma once
// Test-case reduction for differential testing (in the manner of C-Reduce and GraphicsFuzz's
// reducer): a program that shows a difference is shrunk, step by step, to a small one that still
// shows it. Each step keeps the program well-typed only by trying it: a candidate that no longer
// compiles, or no longer shows the difference, is dropped.
#include <functional>
#include <string>

#include "lightshop/compiler/compiler.h"

namespace lightshop::difftest {

struct ReduceStats {
  int trials = 0;    // candidates tried (each one compiled, most rendered)
  int accepted = 0;  // candidates kept
};

// `interesting(text)` says whether a candidate still shows the difference. `options` are those
// the program is checked with (its scene's symbols), for the expression passes.
//
// Passes, repeated until none shrinks the program (or `max_trials` is spent):
//  1. lines (the generator writes one statement a line): delta debugging, removing chunks of
//     lines, halving the chunk size down to one line;
//  2. statements: each statement removed (`;`), an `if` replaced by its branches, a loop by its body;
//  3. expressions, largest first: each replaced by one of its operands of the same type, or by a
//     constant of its type (1 and `LtVecN(1)`, which keep divisions, logarithms and `normalize`
//     defined; `true`/`false`).
std::string reduce_program(const std::string& text, const compiler::CompileOptions& options,
                           const std::function<bool(const std::string&)>& interesting,
                           ReduceStats* stats = nullptr, int max_trials = 3000);

}  // namespace lightshop::difftest
