#pragma once
// Which parts of the window changed since the last presented frame, so that only they are drawn
// again: on a software GL driver (llvmpipe) rasterising the whole window of panels costs tens of
// milliseconds, a line typed in the editor a few tiles. The window is cut into tiles; each
// tile's hash covers, in drawing order, every Dear ImGui triangle that reaches it (its vertices,
// texture and clip rectangle). Tiles whose hash changed, and areas marked by the caller (the
// frame's view when a new frame came), are merged into a few rectangles.
#include <cstdint>
#include <vector>

#include "imgui.h"

namespace lightshop::live::ui {

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;  // window pixels, from the top-left
  bool intersects(const Rect& o) const {
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
  }
};

class Damage {
 public:
  // The rectangles to draw again for this frame's draw data (nullptr: no panels) in a window of
  // width × height pixels: the tiles whose hash changed, `marked` (whole tiles), everything when
  // `all` or the size changed. Empty when nothing changed.
  std::vector<Rect> update(const ImDrawData* data, int width, int height, const std::vector<Rect>& marked,
                           bool all);

  static constexpr int kTile = 32;
  // More rectangles than this are drawn as their bounding box (one pass of the panels each).
  static constexpr size_t kMaxRects = 12;

 private:
  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  std::vector<uint64_t> hashes_, previous_;
};

}  // namespace lightshop::live::ui
