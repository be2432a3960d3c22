// The imported HCI geometry against the benchmark's ground-truth disparity: a scene point placed
// at the depth its disparity implies, seen from another camera through the CPU sampler, must show
// the colour the centre camera sees. This checks the import's camera order and plane geometry and
// the sampler together, on real data, in both directions.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/sampler.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;

namespace {

// PFM: "Pf" header, width height, scale (negative: little-endian), rows bottom-up.
std::vector<float> read_pfm(const std::filesystem::path& p, int& w, int& h) {
  std::ifstream in(p, std::ios::binary);
  std::string magic;
  double scale;
  in >> magic >> w >> h >> scale;
  in.get();
  std::vector<float> bottom_up(size_t(w) * h);
  in.read(reinterpret_cast<char*>(bottom_up.data()), std::streamsize(bottom_up.size() * 4));
  std::vector<float> top_down(bottom_up.size());
  for (int y = 0; y < h; ++y)
    std::memcpy(&top_down[size_t(y) * w], &bottom_up[size_t(h - 1 - y) * w], size_t(w) * 4);
  return top_down;
}

double reprojection_error(const lf::LightField& f, const std::vector<float>& disp, int cam_c, int cam_r,
                          double sign) {
  const auto& t = f.geometry().two_plane;
  const int W = f.width(), H = f.height();
  const double b = (t.uv_max.x - t.uv_min.x) / (f.cols() - 1);  // baseline
  const double px = (t.st_max.x - t.st_min.x) / W;              // st units per pixel
  const double F = t.uv_z - t.st_z;                             // distance to the st plane
  const lf::Vec3 centre{0, 0, t.uv_z};
  lf::Vec3 other{t.uv_min.x + cam_c * b, t.uv_max.y - cam_r * b, t.uv_z};
  double err = 0;
  int n = 0;
  for (int y = 40; y < H - 40; y += 7)
    for (int x = 40; x < W - 40; x += 7) {
      // Disparity d moves a point by -d pixels per camera step to the right:
      // b (1 - F/Z) = -d px  =>  Z = F / (1 + d px / b).
      double d = sign * disp[size_t(y) * W + x];
      double Z = F / (1 + d * px / b);
      lf::Vec3 s{t.st_min.x + (x + 0.5) * px, t.st_max.y - (y + 0.5) * px, t.st_z};
      lf::Vec3 X{centre.x + (s.x - centre.x) * Z / F, centre.y + (s.y - centre.y) * Z / F, t.uv_z - Z};
      lf::Rgba want = f.texel(f.layer_index(4, 4), x, y);
      lf::Rgba got = lf::sample(f, lf::ray_through(other, X));
      err += std::abs(want.r - got.r) + std::abs(want.g - got.g) + std::abs(want.b - got.b);
      ++n;
    }
  return err / n;
}

}  // namespace

TEST(Geometry, HciDisparityReprojects) {
  LF_REQUIRE_DATASET(dir, "hci-antinous-9x9-512");
  lf::Imported im = lf::import_hci(dir);
  int w, h;
  std::vector<float> disp = read_pfm(dir / "gt_disp_lowres.pfm", w, h);
  ASSERT_EQ(w, im.lightfield.width());
  ASSERT_EQ(h, im.lightfield.height());
  // The ground truth belongs to the centre view (4, 4); look from four steps right and down.
  for (auto [c, r] : {std::pair{8, 4}, std::pair{4, 8}, std::pair{0, 0}}) {
    double right = reprojection_error(im.lightfield, disp, c, r, 1);
    double wrong = reprojection_error(im.lightfield, disp, c, r, -1);
    double none = reprojection_error(im.lightfield, disp, c, r, 0);
    std::printf(
        "camera (%d, %d): mean |error| %.4f with the disparity, %.4f with it negated, %.4f ignoring it\n", c,
        r, right, wrong, none);
    EXPECT_LT(right, 0.5 * wrong);
    EXPECT_LT(right, 0.5 * none);
    EXPECT_LT(right, 0.03);
  }
}
