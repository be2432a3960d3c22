#pragma once
// Reading back what a frame's loops did (docs/language.md, "Loops and their limit"): programs
// with loops write a status per pixel to a second output; a non-zero one names a loop that did
// not finish, and the frame is an error at that loop.
#include <cstdint>
#include <span>

#include "lightshop/compiler/compiler.h"
#include "lightshop/diagnostics/source.h"

namespace lightshop::runtime {

// `status`: the second output read back, bottom row first, `width` × `height`. Throws Error
// (codes::loop_limit) at the loop of the first pixel (from the image's top-left) whose status is
// not 0; returns when every pixel's loops finished.
void check_loop_status(std::span<const int32_t> status, int width, int height,
                       const compiler::ProgramInterface& interface, const SourceManager& sources);

}  // namespace lightshop::runtime
