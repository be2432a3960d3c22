#pragma once
// Per-frame inputs of a program (docs/glsl-interface.md, "Frame state"), for every backend.
#include <cstdint>

namespace lightshop::runtime {

struct FrameState {
  double time = 0.0;
  float mouse[4] = {0, 0, 0, 0};
  uint32_t keys[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  // LiFrameIndex() and LiFrameCount(): the frame being averaged and how many are
  // (runtime/accumulate.h); one frame when nothing averages.
  int frame_index = 0;
  int frame_count = 1;
};

}  // namespace lightshop::runtime
