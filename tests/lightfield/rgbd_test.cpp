// `lsfield import rgbd` (docs/depth.md, "RGB-D in"): an RGB-D photo made from a synthetic light
// field's centre view and its exact depth is reprojected into the other cameras and compared with
// the synthetic scene's own views of them; disocclusions must be holes; bad photos are refused
// with their codes. The photo files are written here with OpenImageIO, independently of the
// project's codecs.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/synth.h"
#include "test_util.h"

namespace lfl = lightshop::lightfield;
using lftest::lsfield;
using lftest::quote;
using lftest::TempDir;
namespace fs = std::filesystem;

namespace {

// The depth range the photos below encode: grey = (1/z - 1/far) / (1/near - 1/far), white near.
constexpr double kNear = 0.6, kFar = 2.0;

void write_image(const fs::path& p, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(p.string());
  ASSERT_TRUE(out) << p;
  OIIO::ImageSpec spec(w, h, channels, type);
  if (channels == 4) spec.alpha_channel = 3;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out->open(p.string(), spec));
  ASSERT_TRUE(out->write_image(type, pixels));
  ASSERT_TRUE(out->close());
}

double grey_of(float z) {
  if (!std::isfinite(z)) return 0;
  return std::clamp((1 / z - 1 / kFar) / (1 / kNear - 1 / kFar), 0.0, 1.0);
}

// The synthetic light field's centre view (straight-alpha sRGB) and its exact depth: side by
// side in one 8-bit RGBA image (depth as opaque grey), or as a colour PNG and a 16-bit grey PNG.
void write_rgbd(const lfl::LightField& field, const fs::path& photo, const fs::path& depth_file = {}) {
  const int w = field.width(), h = field.height();
  const int centre = field.layer_index(field.cols() / 2, field.rows() / 2);
  const auto depth = field.view_depth(centre);
  const bool side = depth_file.empty();
  const int pw = side ? 2 * w : w;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(pw) * h * 4, 0);
  std::vector<std::uint16_t> d16(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      lfl::encode_straight_srgb8(field.texel(centre, x, y),
                                 px.data() + (static_cast<std::size_t>(y) * pw + x) * 4);
      const double g = grey_of(depth[static_cast<std::size_t>(y) * w + x]);
      if (side) {
        std::uint8_t* q = px.data() + (static_cast<std::size_t>(y) * pw + w + x) * 4;
        q[0] = q[1] = q[2] = static_cast<std::uint8_t>(std::lround(g * 255));
        q[3] = 255;
      }
      d16[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint16_t>(std::lround(g * 65535));
    }
  write_image(photo, pw, h, 4, OIIO::TypeDesc::UINT8, px.data());
  if (!side) write_image(depth_file, w, h, 1, OIIO::TypeDesc::UINT16, d16.data());
}

lfl::LightField synth(const std::string& scene, int views = 9, int size = 96) {
  lfl::SynthOptions o;
  o.cols = o.rows = views;
  o.width = o.height = size;
  o.samples = 3;
  return lfl::synthesize(scene, o);
}

// The synthetic geometry (docs/lightfield-format.md, "Synthetic scenes") as import options: the
// centre camera at the origin, st = ±1 at z = -1 (a 90° field of view), cameras spanning ±0.5.
lfl::ImportOptions synth_geometry(const fs::path& depth_file = {}) {
  lfl::ImportOptions o;
  o.rgbd.depth = depth_file;
  o.rgbd.cols = o.rgbd.rows = 9;
  o.rgbd.baseline = 1;
  o.rgbd.fov_degrees = 90;
  o.rgbd.focus = 1;
  o.rgbd.near_depth = kNear;
  o.rgbd.far_depth = kFar;
  return o;
}

struct Agreement {
  long both = 0;         // pixels where both see a surface (alpha > 0.99)
  long close = 0;        // ... whose colours agree within 0.05 (linear) in every channel
  long depth_close = 0;  // ... whose depths agree within 1 %
  double psnr = 0;       // over those pixels, linear colour
};

Agreement compare_view(const lfl::LightField& imported, const lfl::LightField& truth, int col, int row) {
  Agreement a;
  const int li = imported.layer_index(col, row), lt = truth.layer_index(col, row);
  const auto di = imported.view_depth(li), dt = truth.view_depth(lt);
  double se = 0;
  long samples = 0;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x) {
      const lfl::Rgba p = imported.texel(li, x, y), q = truth.texel(lt, x, y);
      if (p.a < 0.99f || q.a < 0.99f) continue;
      ++a.both;
      const float d[4] = {p.r - q.r, p.g - q.g, p.b - q.b, p.a - q.a};
      bool ok = true;
      for (float v : d) {
        ok = ok && std::abs(v) <= 0.05f;
        se += static_cast<double>(v) * v;
        ++samples;
      }
      a.close += ok ? 1 : 0;
      const std::size_t i = static_cast<std::size_t>(y) * truth.width() + x;
      a.depth_close += std::abs(di[i] - dt[i]) <= 0.01f * dt[i] ? 1 : 0;
    }
  a.psnr = 10 * std::log10(1.0 / (se / static_cast<double>(samples)));
  return a;
}

}  // namespace

// The reprojected outer views against the synthetic scene's own, where both see a surface.
TEST(Rgbd, ReprojectedViewsMatchTheSceneWhereBothSeeIt) {
  TempDir tmp;
  const lfl::LightField truth = synth("refocus");
  write_rgbd(truth, tmp / "photo.png", tmp / "depth.png");
  const lfl::Imported im = lfl::import_rgbd(tmp / "photo.png", synth_geometry(tmp / "depth.png"));
  const lfl::LightField& lf = im.lightfield;
  ASSERT_EQ(lf.cols(), 9);
  ASSERT_EQ(lf.rows(), 9);
  ASSERT_EQ(lf.width(), truth.width());
  ASSERT_TRUE(lf.has_depth());
  EXPECT_EQ(lf.geometry().two_plane.uv_min.x, truth.geometry().two_plane.uv_min.x);
  EXPECT_DOUBLE_EQ(lf.geometry().two_plane.st_max.y, truth.geometry().two_plane.st_max.y);
  EXPECT_EQ(lf.geometry().two_plane.st_z, truth.geometry().two_plane.st_z);
  // The centre view is the photo itself.
  const Agreement centre = compare_view(lf, truth, 4, 4);
  EXPECT_EQ(centre.close, centre.both);
  EXPECT_GT(centre.psnr, 45);
  // The outer views: a side, a corner, an inner view.
  for (auto [col, row] : {std::pair{0, 4}, std::pair{8, 8}, std::pair{6, 3}}) {
    const Agreement a = compare_view(lf, truth, col, row);
    const double within = static_cast<double>(a.close) / static_cast<double>(a.both);
    const double depth_within = static_cast<double>(a.depth_close) / static_cast<double>(a.both);
    std::printf(
        "view (%d, %d): %ld pixels both opaque, %.1f %% within 0.05, PSNR %.1f dB, depth within 1 %%: %.1f "
        "%%\n",
        col, row, a.both, 100 * within, a.psnr, 100 * depth_within);
    EXPECT_GT(a.both, truth.width() * truth.height() / 4);
    EXPECT_GT(within, 0.85) << col << "," << row;
    EXPECT_GT(a.psnr, 28) << col << "," << row;
    EXPECT_GT(depth_within, 0.97) << col << "," << row;
  }
}

// What the centre camera does not see is a hole: transparent, depth +inf. Expected holes are
// found here from the exact depth: a point the outer camera sees whose projection into the centre
// view lies behind what the centre sees there.
TEST(Rgbd, DisocclusionsAreTransparentHoles) {
  TempDir tmp;
  const lfl::LightField truth = synth("crossing");
  write_rgbd(truth, tmp / "photo.png", tmp / "depth.png");
  const lfl::LightField lf =
      lfl::import_rgbd(tmp / "photo.png", synth_geometry(tmp / "depth.png")).lightfield;
  const int W = truth.width(), H = truth.height();
  const auto centre_depth = truth.view_depth(truth.layer_index(4, 4));
  const double pixel = 2.0 / W;
  for (auto [col, row] : {std::pair{8, 4}, std::pair{8, 8}}) {
    const double u = -0.5 + col * 0.125, v = 0.5 - row * 0.125;
    const auto di = lf.view_depth(lf.layer_index(col, row)),
               dt = truth.view_depth(truth.layer_index(col, row));
    long expected = 0, transparent = 0, hole_depth = 0, seen = 0, filled = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        const double z = dt[i];
        if (!std::isfinite(z)) continue;
        // Where the outer camera's point lies in the centre view (the parallax of docs/depth.md).
        const double q = 1 / z - 1;
        const long cx = std::lround(x + u / pixel * q), cy = std::lround(y - v / pixel * q);
        bool hidden = true, visible = true;
        for (long ny = cy - 1; ny <= cy + 1; ++ny)
          for (long nx = cx - 1; nx <= cx + 1; ++nx) {
            if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
            const float zc = centre_depth[static_cast<std::size_t>(ny) * W + nx];
            hidden = hidden && zc < z - 0.05;
            visible = visible && std::abs(zc - z) < 0.01;
          }
        const lfl::Rgba p = lf.texel(lf.layer_index(col, row), x, y);
        if (hidden) {
          ++expected;
          transparent += p.a == 0 ? 1 : 0;
          hole_depth += std::isinf(di[i]) ? 1 : 0;
        } else if (visible && truth.texel(truth.layer_index(col, row), x, y).a > 0.99f) {
          ++seen;
          filled += p.a > 0.99f ? 1 : 0;
        }
      }
    std::printf("view (%d, %d): %ld expected hole pixels, %ld transparent; %ld seen by both, %ld filled\n",
                col, row, expected, transparent, seen, filled);
    EXPECT_GT(expected, 50) << "the scene has disocclusions from this camera";
    EXPECT_EQ(transparent, expected);
    EXPECT_EQ(hole_depth, expected);
    EXPECT_GT(static_cast<double>(filled), 0.995 * static_cast<double>(seen))
        << "no cracks in visible surfaces";
  }
}

// The command line: side by side (colour left, depth right, near white), geometry in [source],
// the light field with depth; bad photos refused with their codes and nothing written.
TEST(Rgbd, CommandLineSideBySideAndBadPhotos) {
  TempDir tmp;
  const lfl::LightField truth = synth("refocus", 5, 48);
  write_rgbd(truth, tmp / "sbs.png");
  const std::string geometry = " --views 5x5 --baseline 1 --fov 90 --focus 1 --near 0.6 --far 2";
  auto r = lsfield("import rgbd " + quote((tmp / "sbs.png").string()) + geometry + " -o " +
                   quote((tmp / "out.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lsfield("info --json " + quote((tmp / "out.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["views"], nlohmann::json::array({5, 5}));
  EXPECT_EQ(j["image_size"], nlohmann::json::array({48, 48}));
  EXPECT_EQ(j["uv_max"], nlohmann::json::array({0.5, 0.5}));
  EXPECT_EQ(j["st_z"], -1.0);
  EXPECT_EQ(j["depth"]["views_with_depth"], 25);
  EXPECT_EQ(j["source"]["format"], "rgbd");
  EXPECT_EQ(j["source"]["depth_curve"], "inverse");
  // The nearest card (z = 0.7) is the nearest depth, within the 8-bit grey's step.
  EXPECT_NEAR(j["depth"]["min"].get<double>(), 0.7, 0.01);
  // The photo's own view is its centre: the same as the library's import of the same file.
  const lfl::LightField lf = lfl::load(tmp / "out.lsf");
  lfl::ImportOptions o = synth_geometry();
  o.rgbd.cols = o.rgbd.rows = 5;
  const lfl::LightField direct = lfl::import_rgbd(tmp / "sbs.png", o).lightfield;
  ASSERT_EQ(lf.payload().size(), direct.payload().size());
  EXPECT_TRUE(std::equal(lf.payload().begin(), lf.payload().end(), direct.payload().begin()));

  // Odd width side by side: LF403.
  std::vector<std::uint8_t> odd(7 * 4 * 4, 200);
  write_image(tmp / "odd.png", 7, 4, 4, OIIO::TypeDesc::UINT8, odd.data());
  r = lsfield("import rgbd " + quote((tmp / "odd.png").string()) + " -o " +
              quote((tmp / "odd.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("odd.png: error[LF403]"), std::string::npos) << r.output;
  // A depth map of another size: LF602.
  write_image(tmp / "small.png", 7, 4, 4, OIIO::TypeDesc::UINT8, odd.data());
  r = lsfield("import rgbd " + quote((tmp / "sbs.png").string()) + " --depth " +
              quote((tmp / "small.png").string()) + " -o " + quote((tmp / "bad.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("small.png: error[LF602]"), std::string::npos) << r.output;
  // Not an image: LF202.
  lftest::write_file(tmp / "text.png", "this is not a picture");
  r = lsfield("import rgbd " + quote((tmp / "text.png").string()) + " -o " +
              quote((tmp / "text.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("error[LF202]"), std::string::npos) << r.output;
  // A float depth map outside 0..1: LF603.
  std::vector<float> far_grey(48 * 48, 1.5f);
  write_image(tmp / "grey.exr", 48, 48, 1, OIIO::TypeDesc::FLOAT, far_grey.data());
  std::vector<std::uint8_t> colour(48 * 48 * 4, 255);
  write_image(tmp / "colour.png", 48, 48, 4, OIIO::TypeDesc::UINT8, colour.data());
  r = lsfield("import rgbd " + quote((tmp / "colour.png").string()) + " --depth " +
              quote((tmp / "grey.exr").string()) + " -o " + quote((tmp / "grey.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("error[LF603]"), std::string::npos) << r.output;
  // Bad options: LF503, exit status 2.
  for (const char* bad : {" --near 2 --far 1", " --far inf", " --fov 180", " --focus 0", " --baseline 0",
                          " --baseline -1", " --depth-curve cubic"}) {
    r = lsfield("import rgbd " + quote((tmp / "sbs.png").string()) + bad + " -o " +
                quote((tmp / "o.lsf").string()));
    EXPECT_EQ(r.rc, 2) << bad << "\n" << r.output;
  }
  // View counts beyond the limits of every light field: LF502.
  r = lsfield("import rgbd " + quote((tmp / "sbs.png").string()) + " --views 0x3 -o " +
              quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("error[LF502]"), std::string::npos) << r.output;
  // RGB-D options belong to rgbd.
  r = lsfield("import grid " + quote((tmp / "sbs.png").string()) + " --grid 2x1 --near 1 -o " +
              quote((tmp / "g.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  // An output that is the depth input is refused.
  r = lsfield("import rgbd " + quote((tmp / "colour.png").string()) + " --depth " +
              quote((tmp / "grey.exr").string()) + " -o " + quote((tmp / "grey.exr").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  for (const char* name : {"odd.lsf", "bad.lsf", "text.lsf", "grey.lsf", "o.lsf", "g.lsf"})
    EXPECT_FALSE(fs::exists(tmp / name)) << name;
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}
