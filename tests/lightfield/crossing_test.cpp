// The crossing scene (docs/depth.md, "Visibility that changes with the view"): two light fields,
// `lsfield synth crossing-a` and `crossing-b`, whose cards pass in front of each other as the
// camera orbits. The order-based composite (LiOver(a, b), the paper's) is right from the front
// and wrong from behind; a composite by the exact depth is right from both. The reference is
// computed here, independently of the ray tracer, by intersecting each pixel's ray with the two
// cards as docs/depth.md describes them.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/synth.h"

namespace lfl = lightshop::lightfield;

namespace {

enum Label { none, card_a, card_b };

struct Card {
  double x, y, z, half;
};
// docs/depth.md: A 0.9 square at (-0.2, 0.1, -0.75), B at (0.2, -0.1, -1.25), both facing z.
constexpr Card kA{-0.2, 0.1, -0.75, 0.45}, kB{0.2, -0.1, -1.25, 0.45};

// The ray parameter where o + t d meets the card, if it does.
std::optional<double> hit(const Card& c, lfl::Vec3 o, lfl::Vec3 d) {
  if (d.z == 0) return std::nullopt;
  const double t = (c.z - o.z) / d.z;
  if (t <= 0) return std::nullopt;
  const double x = o.x + t * d.x, y = o.y + t * d.y;
  if (std::abs(x - c.x) > c.half || std::abs(y - c.y) > c.half) return std::nullopt;
  return t;
}

struct Seen {
  Label label = none;
  double depth = INFINITY;  // along the camera's forward axis
};

// The ray of sphere-plane camera `cam` through image point (fx, fy) (0..1, y down), to the
// nearer card (docs/lightfield-format.md, "Sphere-plane").
Seen reference(const lfl::Geometry& g, const lfl::SphereCamera& cam, double fx, double fy) {
  const lfl::SpherePlane& s = g.sphere;
  const double a = (fx - 0.5) * s.image_extent.x, b = (0.5 - fy) * s.image_extent.y;
  const lfl::Vec3 target{s.center.x + cam.right.x * a + cam.up.x * b,
                         s.center.y + cam.right.y * a + cam.up.y * b,
                         s.center.z + cam.right.z * a + cam.up.z * b};
  const lfl::Vec3 d{target.x - cam.position.x, target.y - cam.position.y, target.z - cam.position.z};
  const std::optional<double> ta = hit(kA, cam.position, d), tb = hit(kB, cam.position, d);
  Seen seen;
  if (!ta && !tb) return seen;
  const double t = ta && (!tb || *ta < *tb) ? *ta : *tb;
  seen.label = ta && t == *ta ? card_a : card_b;
  seen.depth = t * (d.x * cam.forward.x + d.y * cam.forward.y + d.z * cam.forward.z);
  return seen;
}

Label classify(const lfl::Rgba& c) {
  if (c.a < 0.5f) return none;
  return c.r > c.b ? card_a : card_b;
}

lfl::Rgba over(const lfl::Rgba& a, const lfl::Rgba& b) {
  const float k = 1 - a.a;
  return {a.r + k * b.r, a.g + k * b.g, a.b + k * b.b, a.a + k * b.a};
}

lfl::LightField orbit(const std::string& scene) {
  lfl::SynthOptions o;
  o.parameterization = lfl::Parameterization::sphere_plane;
  o.cols = 24;  // every 15° of longitude: column 12 the front (0°), column 0 the back (-180°)
  o.rows = 5;   // latitudes 60, 37.5, 15, -7.5, -30
  o.width = o.height = 64;
  o.samples = 2;
  return lfl::synthesize(scene, o);
}

struct Score {
  long pixels = 0;       // pixels away from the cards' edges (the reference's label is the same
                         // at the pixel's centre and its four corners)
  long order_wrong = 0;  // LiOver(a, b) shows the other card, or none
  long depth_wrong = 0;  // the nearer of a and b by their exact depth shows the other card
  long both_wrong = 0;   // `lsfield synth crossing` (the two cards traced together)
  long depth_off = 0;    // crossing's exact depth differs from the reference's by more than 1e-4
  long overlap = 0;      // pixels where both cards are there
};

Score score(const lfl::LightField& a, const lfl::LightField& b, const lfl::LightField& both, int col,
            int row) {
  const lfl::Geometry& g = a.geometry();
  const lfl::SphereCamera cam = lfl::sphere_camera(g.sphere, g.cols, g.rows, col, row);
  const int layer = a.layer_index(col, row), W = a.width(), H = a.height();
  const auto da = a.view_depth(layer), db = b.view_depth(layer), dboth = both.view_depth(layer);
  Score s;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Seen centre = reference(g, cam, (x + 0.5) / W, (y + 0.5) / H);
      bool interior = true;
      for (int k = 0; k < 4; ++k)
        interior =
            interior &&
            reference(g, cam, (x + (k & 1)) / double(W), (y + (k >> 1)) / double(H)).label == centre.label;
      if (!interior) continue;
      ++s.pixels;
      const lfl::Rgba ca = a.texel(layer, x, y), cb = b.texel(layer, x, y);
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      s.overlap += ca.a > 0.5f && cb.a > 0.5f ? 1 : 0;
      s.order_wrong += classify(over(ca, cb)) != centre.label ? 1 : 0;
      const lfl::Rgba nearer = da[i] <= db[i] ? over(ca, cb) : over(cb, ca);
      s.depth_wrong += classify(nearer) != centre.label ? 1 : 0;
      s.both_wrong += classify(both.texel(layer, x, y)) != centre.label ? 1 : 0;
      const float d = dboth[i];
      const bool off = centre.label == none ? !std::isinf(d) : !(std::abs(d - centre.depth) <= 1e-4);
      s.depth_off += off ? 1 : 0;
    }
  return s;
}

}  // namespace

TEST(Crossing, OrderBasedCompositeIsRightFromTheFrontAndWrongFromBehind) {
  const lfl::LightField a = orbit("crossing-a"), b = orbit("crossing-b"), both = orbit("crossing");
  ASSERT_TRUE(a.has_depth() && b.has_depth() && both.has_depth());
  const Score front = score(a, b, both, 12, 2), back = score(a, b, both, 0, 2);
  for (const auto& [name, s] : {std::pair{"front", front}, std::pair{"back", back}})
    std::printf(
        "%s: %ld pixels, %ld where both cards are; LiOver(a, b) wrong at %ld, by depth at %ld, crossing at "
        "%ld\n",
        name, s.pixels, s.overlap, s.order_wrong, s.depth_wrong, s.both_wrong);
  // Both cameras see the cards overlap over a good part of the image.
  EXPECT_GT(front.overlap, front.pixels / 20);
  EXPECT_GT(back.overlap, back.pixels / 20);
  // From the front A is nearer wherever they overlap: the order is right.
  EXPECT_EQ(front.order_wrong, 0);
  // From behind B is: LiOver(a, b) shows A over it wherever they overlap.
  EXPECT_GE(back.order_wrong, back.overlap * 9 / 10);
  // Each light field's exact depth orders them right from both; the two-card scene is the
  // reference, colour and depth.
  for (const Score& s : {front, back}) {
    EXPECT_EQ(s.depth_wrong, 0);
    EXPECT_EQ(s.both_wrong, 0);
    EXPECT_EQ(s.depth_off, 0);
  }
}
