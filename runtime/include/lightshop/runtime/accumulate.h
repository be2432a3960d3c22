#pragma once
// Progressive refinement (docs/language.md, "Progressive refinement"): a program that reads
// LiFrameIndex() is drawn once per index 0 … N − 1 and the frames averaged, one sample per frame,
// so a picture shows at once and refines to the exact one. `lsrender --accumulate N`, the live
// window and the page share the count's default and its limit.
//
//   runtime::Image exact = runtime::render_accumulated(renderer, 512, 512, runtime::kDefaultFrameCount);
#include <functional>
#include <string>
#include <vector>

#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/image.h"
#include "lightshop/runtime/renderer.h"

namespace lightshop::runtime {

// The frames averaged for a program that reads LiFrameIndex() unless told otherwise: as many lens
// samples as the 16×16 refocus loop takes.
inline constexpr int kDefaultFrameCount = 256;
// The most frames averaged (LiLensSample's largest grid, 64×64).
inline constexpr int kMaxFrameCount = 4096;
// "" when `count` is a frame count LightShop accepts, else why not (every entry point asks this).
std::string frame_count_error(long long count);

// The running mean of frames of one size, in double so that 4096 frames lose nothing a float
// image holds.
class Accumulator {
 public:
  // Starts over, for frames of `width` × `height`.
  void reset(int width, int height);
  void add(const Image& frame);
  int count() const { return count_; }
  Image mean() const;

 private:
  int width_ = 0, height_ = 0, count_ = 0;
  std::vector<double> sum_;
};

// Renders the mean of frames 0 … count − 1 (LiFrameIndex(), with LiFrameCount() = count); a
// program that does not read them is drawn once, since its frames are all the same. `progress`,
// when set, is called after each frame with the frames done. Throws Error as render() does.
Image render_accumulated(Renderer& renderer, int width, int height, int count,
                         const std::function<void(int done, int count)>& progress = {});
Image render_accumulated(CpuRenderer& renderer, int width, int height, int count,
                         const std::function<void(int done, int count)>& progress = {});

}  // namespace lightshop::runtime
