#pragma once
// Per-frame inputs of a program (docs/glsl-interface.md, "Frame state"), for every backend.
#include <cstdint>

namespace lightshop::runtime {

struct FrameState {
  double time = 0.0;
  float mouse[4] = {0, 0, 0, 0};
  uint32_t keys[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};

}  // namespace lightshop::runtime
