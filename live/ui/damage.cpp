#include "damage.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lightshop::live::ui {

namespace {

uint64_t mix(uint64_t h, uint64_t v) {
  // Order-dependent (drawing order matters where triangles overlap) and well spread.
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

uint64_t bytes_hash(const void* p, size_t n, uint64_t h) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (; n >= 8; n -= 8, c += 8) {
    uint64_t v;
    std::memcpy(&v, c, 8);
    h = mix(h, v);
  }
  uint64_t rest = 0;
  std::memcpy(&rest, c, n);
  return mix(h, rest ^ n);
}

}  // namespace

std::vector<Rect> Damage::update(const ImDrawData* data, int width, int height,
                                 const std::vector<Rect>& marked, bool all) {
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    cols_ = (width + kTile - 1) / kTile;
    rows_ = (height + kTile - 1) / kTile;
    previous_.clear();
    all = true;
  }
  hashes_.assign(static_cast<size_t>(cols_) * static_cast<size_t>(rows_), 0);
  if (data && data->Valid) {
    const ImVec2 origin = data->DisplayPos;
    for (int l = 0; l < data->CmdListsCount; ++l) {
      const ImDrawList* list = data->CmdLists[l];
      for (const ImDrawCmd& cmd : list->CmdBuffer) {
        if (cmd.UserCallback) continue;
        const float cx0 = cmd.ClipRect.x - origin.x, cy0 = cmd.ClipRect.y - origin.y;
        const float cx1 = cmd.ClipRect.z - origin.x, cy1 = cmd.ClipRect.w - origin.y;
        if (cx1 <= cx0 || cy1 <= cy0) continue;
        uint64_t command = bytes_hash(&cmd.ClipRect, sizeof cmd.ClipRect, 0);
        command = bytes_hash(&cmd.TextureId, sizeof cmd.TextureId, command);
        for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
          const ImDrawVert* v[3];
          for (int k = 0; k < 3; ++k)
            v[k] = &list->VtxBuffer[static_cast<int>(
                cmd.VtxOffset + list->IdxBuffer[static_cast<int>(cmd.IdxOffset + i) + k])];
          float x0 = std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}) - origin.x;
          float x1 = std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}) - origin.x;
          float y0 = std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}) - origin.y;
          float y1 = std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}) - origin.y;
          x0 = std::max(x0, cx0), y0 = std::max(y0, cy0), x1 = std::min(x1, cx1), y1 = std::min(y1, cy1);
          if (x1 <= x0 || y1 <= y0) continue;
          uint64_t triangle = command;
          for (const ImDrawVert* vertex : v) triangle = bytes_hash(vertex, sizeof(ImDrawVert), triangle);
          // A triangle's pixels lie within its bounding box (antialiased edges included: ImGui
          // draws their fringe as triangles of their own).
          const int c0 = std::clamp(static_cast<int>(std::floor(x0)) / kTile, 0, cols_ - 1);
          const int c1 = std::clamp(static_cast<int>(std::ceil(x1)) / kTile, 0, cols_ - 1);
          const int r0 = std::clamp(static_cast<int>(std::floor(y0)) / kTile, 0, rows_ - 1);
          const int r1 = std::clamp(static_cast<int>(std::ceil(y1)) / kTile, 0, rows_ - 1);
          for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
              uint64_t& h =
                  hashes_[static_cast<size_t>(r) * static_cast<size_t>(cols_) + static_cast<size_t>(c)];
              h = mix(h, triangle);
            }
        }
      }
    }
  }
  std::vector<char> dirty(hashes_.size(), all || previous_.size() != hashes_.size() ? 1 : 0);
  if (!all && previous_.size() == hashes_.size())
    for (size_t i = 0; i < hashes_.size(); ++i) dirty[i] = hashes_[i] != previous_[i];
  for (const Rect& m : marked) {
    if (m.width < 1 || m.height < 1) continue;
    const int c0 = std::clamp(m.x / kTile, 0, cols_ - 1),
              c1 = std::clamp((m.x + m.width - 1) / kTile, 0, cols_ - 1);
    const int r0 = std::clamp(m.y / kTile, 0, rows_ - 1),
              r1 = std::clamp((m.y + m.height - 1) / kTile, 0, rows_ - 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        dirty[static_cast<size_t>(r) * static_cast<size_t>(cols_) + static_cast<size_t>(c)] = 1;
  }
  std::swap(previous_, hashes_);

  // Runs of dirty tiles per row, then runs of rows with the same span: rectangles of whole tiles.
  struct Span {
    int c0, c1, r0, r1;
  };
  std::vector<Span> open, done;
  for (int r = 0; r < rows_; ++r) {
    std::vector<Span> row;
    for (int c = 0; c < cols_; ++c) {
      if (!dirty[static_cast<size_t>(r) * static_cast<size_t>(cols_) + static_cast<size_t>(c)]) continue;
      if (!row.empty() && row.back().c1 == c - 1)
        row.back().c1 = c;
      else
        row.push_back({c, c, r, r});
    }
    std::vector<Span> next;
    for (Span s : row) {
      auto above =
          std::find_if(open.begin(), open.end(), [&](const Span& o) { return o.c0 == s.c0 && o.c1 == s.c1; });
      if (above != open.end()) {
        s.r0 = above->r0;
        open.erase(above);
      }
      next.push_back(s);
    }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  if (done.size() > kMaxRects) {
    Span box = done.front();
    for (const Span& s : done)
      box = {std::min(box.c0, s.c0), std::max(box.c1, s.c1), std::min(box.r0, s.r0), std::max(box.r1, s.r1)};
    done = {box};
  }
  std::vector<Rect> rects;
  for (const Span& s : done) {
    Rect r{s.c0 * kTile, s.r0 * kTile, 0, 0};
    r.width = std::min(width_, (s.c1 + 1) * kTile) - r.x;
    r.height = std::min(height_, (s.r1 + 1) * kTile) - r.y;
    rects.push_back(r);
  }
  return rects;
}

}  // namespace lightshop::live::ui
