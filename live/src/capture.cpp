#include "lightshop/live/capture.h"

#include <algorithm>
#include <cstdio>

#include "lightshop/runtime/accumulate.h"

namespace lightshop::live {

namespace fs = std::filesystem;

namespace {
fs::path numbered(const fs::path& folder, const std::string& stem, int n) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", n);
  return folder / (stem + "-" + digits + ".png");
}
}  // namespace

fs::path next_numbered(const fs::path& folder, const std::string& stem) {
  std::error_code ec;
  for (int n = 1;; ++n)
    if (!fs::exists(numbered(folder, stem, n), ec)) return numbered(folder, stem, n);
}

void write_screenshot(runtime::Renderer& renderer, int width, int height, const fs::path& path,
                      const std::string& command) {
  // A program that reads LiFrameIndex() is captured refined, as `lsrender --accumulate N` of the
  // embedded command renders it (N the count the window refines with).
  runtime::Image image =
      runtime::render_accumulated(renderer, width, height, std::max(1, renderer.frame().frame_count));
  runtime::write_image(image, path, runtime::ImageDepth::U8, {{"lsrender", command}});
}

void Recorder::start(const fs::path& folder, const std::string& stem) {
  folder_ = folder;
  stem_ = stem;
  recording_ = true;
  frames_ = 0;
  std::error_code ec;
  next_ = 1;
  while (fs::exists(numbered(folder_, stem_, next_), ec)) ++next_;
}

fs::path Recorder::frame(runtime::Renderer& renderer, int width, int height, const std::string& command) {
  fs::path path = numbered(folder_, stem_, next_++);
  write_screenshot(renderer, width, height, path, command);
  ++frames_;
  return path;
}

}  // namespace lightshop::live
