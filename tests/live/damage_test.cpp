// The window's damage tracking (live/ui/damage.h) on hand-made Dear ImGui draw data: unchanged
// triangles give no rectangle, a changed or moved one gives the tiles it touches (both places
// when it moved), the caller's marks and a new size are honoured, and far-apart changes stay
// separate rectangles.
#include "damage.h"

#include <gtest/gtest.h>

#include <vector>

using lightshop::live::ui::Damage;
using lightshop::live::ui::Rect;

namespace {

struct Quad {
  float x, y, w, h;
  ImU32 colour = 0xffffffff;
};

// One draw list of axis-aligned quads (two triangles each) under one clip rectangle.
struct Frame {
  ImDrawList list{nullptr};  // filled by hand: no shared data needed
  ImDrawList* lists[1] = {&list};
  ImDrawData data;
  explicit Frame(const std::vector<Quad>& quads, float width = 320, float height = 256) {
    for (const Quad& q : quads) {
      const auto base = static_cast<ImDrawIdx>(list.VtxBuffer.Size);
      for (int k = 0; k < 4; ++k) {
        ImDrawVert v{};
        v.pos = ImVec2(q.x + (k == 1 || k == 2 ? q.w : 0), q.y + (k >= 2 ? q.h : 0));
        v.col = q.colour;
        list.VtxBuffer.push_back(v);
      }
      for (int i : {0, 1, 2, 0, 2, 3}) list.IdxBuffer.push_back(static_cast<ImDrawIdx>(base + i));
    }
    ImDrawCmd cmd;
    cmd.ClipRect = ImVec4(0, 0, width, height);
    cmd.ElemCount = static_cast<unsigned>(list.IdxBuffer.Size);
    list.CmdBuffer.clear();
    list.CmdBuffer.push_back(cmd);
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.DisplayPos = ImVec2(0, 0);
    data.DisplaySize = ImVec2(width, height);
  }
};

bool covers(const std::vector<Rect>& rects, int x, int y) {
  for (const Rect& r : rects)
    if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) return true;
  return false;
}

}  // namespace

TEST(LiveDamage, OnlyChangedTilesAreDrawnAgain) {
  Damage damage;
  const std::vector<Quad> base = {{0, 0, 320, 256, 0xff202020}, {40, 40, 10, 10}, {250, 200, 10, 10}};
  Frame first(base);
  auto rects = damage.update(&first.data, 320, 256, {}, false);
  ASSERT_EQ(rects.size(), 1u) << "the first frame is drawn whole";
  EXPECT_EQ(rects[0].width, 320);
  EXPECT_EQ(rects[0].height, 256);

  Frame same(base);
  EXPECT_TRUE(damage.update(&same.data, 320, 256, {}, false).empty()) << "nothing changed";

  // The small quad at (40, 40) changes colour: only its tile, (32..63, 32..63).
  std::vector<Quad> recoloured = base;
  recoloured[1].colour = 0xff0000ff;
  Frame changed(recoloured);
  rects = damage.update(&changed.data, 320, 256, {}, false);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].x, 32);
  EXPECT_EQ(rects[0].y, 32);
  EXPECT_EQ(rects[0].width, 32);
  EXPECT_EQ(rects[0].height, 32);

  // Both quads move: their old and new tiles, far apart, as separate rectangles.
  std::vector<Quad> moved = recoloured;
  moved[1].x = 100;
  moved[2].y = 150;
  Frame after(moved);
  rects = damage.update(&after.data, 320, 256, {}, false);
  EXPECT_TRUE(covers(rects, 40, 40)) << "where it was";
  EXPECT_TRUE(covers(rects, 100, 40)) << "where it is";
  EXPECT_TRUE(covers(rects, 255, 205));
  EXPECT_TRUE(covers(rects, 255, 155));
  EXPECT_FALSE(covers(rects, 200, 100)) << "an unchanged tile";
  EXPECT_GE(rects.size(), 2u);

  // Marks from the caller (the view, after a new frame) and a new window size.
  Frame again(moved);
  rects = damage.update(&again.data, 320, 256, {{160, 96, 40, 40}}, false);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_TRUE(covers(rects, 160, 96));
  EXPECT_TRUE(covers(rects, 199, 135));
  EXPECT_FALSE(covers(rects, 100, 40));
  Frame bigger(moved, 400, 256);
  rects = damage.update(&bigger.data, 400, 256, {}, false);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].width, 400);
  EXPECT_TRUE(damage.update(&bigger.data, 400, 256, {}, true).size() == 1u) << "`all` redraws everything";
}
