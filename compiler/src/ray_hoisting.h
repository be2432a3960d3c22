#pragma once
// Camera rays in loops (docs/glsl-interface.md, "Camera rays in loops"). A lens loop calls
// `LiGetRay(camera, pixel, lens)` with the same camera and pixel on every pass; the half of the ray
// that depends on them alone (the focal point, ls_camera_focal) is then computed once before the
// outermost such loop and only the lens half (ls_lens_ray) in it. Drivers that do not move
// invariant code out of loops themselves (llvmpipe) spend about a fifth of a refocus there.
// The split is the same arithmetic in the same order, so the ray is bit-for-bit the one
// ls_get_ray makes.
#include <map>
#include <set>
#include <vector>

#include "checker.h"

namespace lightshop::compiler {

struct HoistedRays {
  // The LiGetRay calls whose camera and pixel arguments do not change in the loop, each with the
  // index of its (camera, pixel) pair; calls with the same arguments share a pair.
  std::map<const Expr*, int> pair_of;
  // One representative call per pair, in source order: its first two arguments are what the
  // writer computes before the loop.
  std::vector<const Expr*> pairs;
};

// The calls of `loop` (a while, do-while or for statement, nested loops included) that can be
// split. `same` says whether two argument expressions are the same (the writer compares their
// GLSL text).
template <class Same>
HoistedRays find_hoistable_rays(const CheckedProgram& program, const Stmt* loop, const Same& same);

// Whether `e` is free of side effects and calls and reads only what `written` leaves alone:
// literals, uniforms, constants, scene and library constants, and the function's own parameters
// and local variables that the loop neither declares nor writes.
bool is_invariant(const CheckedProgram& program, const Expr* e, const std::set<int>& written);

// The symbols that `s` declares or may write: assignments, increments, `out`/`inout` arguments.
void collect_written(const CheckedProgram& program, const Stmt* s, std::set<int>& written);

// The LiGetRay calls in `s` (expressions of every statement, nested loops included), in source order.
void collect_ray_calls(const CheckedProgram& program, const Stmt* s, std::vector<const Expr*>& calls);

template <class Same>
HoistedRays find_hoistable_rays(const CheckedProgram& program, const Stmt* loop, const Same& same) {
  HoistedRays out;
  std::vector<const Expr*> calls;
  collect_ray_calls(program, loop, calls);
  if (calls.empty()) return out;
  std::set<int> written;
  collect_written(program, loop, written);
  for (const Expr* call : calls) {
    if (!is_invariant(program, call->operands[0], written) ||
        !is_invariant(program, call->operands[1], written))
      continue;
    int pair = -1;
    for (size_t i = 0; i < out.pairs.size() && pair < 0; ++i)
      if (same(out.pairs[i]->operands[0], call->operands[0]) &&
          same(out.pairs[i]->operands[1], call->operands[1]))
        pair = int(i);
    if (pair < 0) {
      pair = int(out.pairs.size());
      out.pairs.push_back(call);
    }
    out.pair_of[call] = pair;
  }
  return out;
}

}  // namespace lightshop::compiler
