#include "lightshop/runtime/accumulate.h"

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

std::string frame_count_error(long long count) {
  if (count >= 1 && count <= kMaxFrameCount) return "";
  return "the frame count must be between 1 and " + std::to_string(kMaxFrameCount) + " (got " +
         std::to_string(count) + ")";
}

void Accumulator::reset(int width, int height) {
  width_ = width;
  height_ = height;
  count_ = 0;
  sum_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0.0);
}

void Accumulator::add(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) reset(frame.width, frame.height);
  for (size_t i = 0; i < sum_.size(); ++i) sum_[i] += frame.rgba[i];
  ++count_;
}

Image Accumulator::mean() const {
  Image out;
  out.width = width_;
  out.height = height_;
  out.rgba.resize(sum_.size());
  const double scale = count_ > 0 ? 1.0 / count_ : 0.0;
  for (size_t i = 0; i < sum_.size(); ++i) out.rgba[i] = static_cast<float>(sum_[i] * scale);
  return out;
}

namespace {

template <typename R>
Image accumulate(R& renderer, int width, int height, int count,
                 const std::function<void(int done, int count)>& progress) {
  if (std::string why = frame_count_error(count); !why.empty()) throw Error(codes::frame_count, why);
  FrameState saved = renderer.frame();
  if (!renderer.interface().uses_frame) count = 1;
  Accumulator sum;
  sum.reset(width, height);
  try {
    for (int k = 0; k < count; ++k) {
      renderer.frame().frame_index = k;
      renderer.frame().frame_count = count;
      sum.add(renderer.render(width, height));
      if (progress) progress(k + 1, count);
    }
  } catch (...) {
    renderer.frame() = saved;
    throw;
  }
  renderer.frame() = saved;
  return sum.mean();
}

}  // namespace

Image render_accumulated(Renderer& renderer, int width, int height, int count,
                         const std::function<void(int done, int count)>& progress) {
  return accumulate(renderer, width, height, count, progress);
}

Image render_accumulated(CpuRenderer& renderer, int width, int height, int count,
                         const std::function<void(int done, int count)>& progress) {
  return accumulate(renderer, width, height, count, progress);
}

}  // namespace lightshop::runtime
