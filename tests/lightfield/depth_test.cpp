// Depth in light fields (docs/lightfield-format.md, "Depth"; docs/depth.md): .lsf planes, manifest
// maps, lsfield info, the HCI ground truth, synth's exact depth, and lsfield depth against known
// depth. Expected values are computed here from the formats' and the benchmark's own definitions.

#include "lightshop/lightfield/depth.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/synth.h"
#include "test_util.h"

namespace lfl = lightshop::lightfield;
using lftest::TempDir;
namespace fs = std::filesystem;

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

lfl::LightField small_field(int cols = 3, int rows = 2, int w = 8, int h = 6) {
  lfl::Geometry g;
  g.cols = cols;
  g.rows = rows;
  lfl::LightField f(g, lfl::Content::color, lfl::Encoding::rgba8, w, h);
  auto p = f.mutable_payload();
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::byte>(i * 7 + 3);
  return f;
}

std::vector<float> ramp(std::size_t n) {
  std::vector<float> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = 0.5f + 0.25f * static_cast<float>(i);
  return d;
}

bool same(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

// A PFM written by hand from the format's definition (netpbm): "Pf", size, -1 (little-endian),
// rows bottom-up.
void write_pfm_by_hand(const fs::path& p, int w, int h, const std::vector<float>& top_first,
                       bool truncate = false) {
  std::string s = "Pf\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1\n";
  for (int y = h - 1; y >= 0; --y)
    s.append(reinterpret_cast<const char*>(top_first.data() + static_cast<std::size_t>(y) * w),
             static_cast<std::size_t>(w) * 4);
  if (truncate) s.resize(s.size() - 5);
  lftest::write_file(p, s);
}

// The benchmark's PFM reader, as toolkit/utils/file_io.read_pfm does it: rows flipped to top-first.
std::vector<float> read_pfm_by_hand(const fs::path& p, int& w, int& h) {
  std::string s = lftest::read_file(p);
  std::size_t i = 0;
  auto line = [&] {
    std::size_t e = s.find('\n', i);
    std::string l = s.substr(i, e - i);
    i = e + 1;
    return l;
  };
  EXPECT_EQ(line(), "Pf");
  std::sscanf(line().c_str(), "%d %d", &w, &h);
  double scale = std::atof(line().c_str());
  EXPECT_LT(scale, 0);  // little-endian
  std::vector<float> out(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    std::memcpy(out.data() + static_cast<std::size_t>(h - 1 - y) * w,
                s.data() + i + static_cast<std::size_t>(y) * w * 4, static_cast<std::size_t>(w) * 4);
  for (float& v : out) v = static_cast<float>(v * std::abs(scale));
  return out;
}

template <typename F>
std::string code_of(F&& f) {
  try {
    f();
  } catch (const lfl::Error& e) {
    return e.code();
  }
  return "none";
}

}  // namespace

TEST(Depth, LsfRoundTripKeepsEveryValue) {
  TempDir tmp;
  lfl::LightField f = small_field();
  std::vector<float> d = ramp(3 * 2 * 8 * 6);
  d[5] = kNan;
  d[17] = kInf;
  d[30] = 0;
  f.set_depth(d);
  lfl::save_lsf(f, tmp / "d.lsf", lfl::Encoding::rgba8);
  lfl::LsfInfo info = lfl::read_lsf_info(tmp / "d.lsf");
  EXPECT_EQ(info.version, 2u);
  EXPECT_TRUE(info.has_depth);
  EXPECT_EQ(info.depth_size, d.size() * 4);
  EXPECT_EQ(info.depth_offset % lfl::kLsfPayloadAlignment, 0u);
  lfl::LightField back = lfl::load_lsf(tmp / "d.lsf");
  ASSERT_TRUE(back.has_depth());
  ASSERT_EQ(back.depth().size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_TRUE(same(back.depth()[i], d[i])) << i;
  // The plane, read independently: little-endian float32 at the header's offset.
  std::string bytes = lftest::read_file(tmp / "d.lsf");
  float v = 0;
  std::memcpy(&v, bytes.data() + info.depth_offset + 4 * 9, 4);
  EXPECT_EQ(v, d[9]);
  // A re-encoded copy keeps it; a BC pack too.
  lfl::save_lsf(f, tmp / "bc.lsf", lfl::Encoding::bc1, {}, {}, true);
  EXPECT_EQ(lfl::load_lsf(tmp / "bc.lsf").depth()[1], d[1]);
}

TEST(Depth, FilesWithoutDepthStayVersionOne) {
  TempDir tmp;
  lfl::save_lsf(small_field(), tmp / "plain.lsf", lfl::Encoding::rgba8);
  lfl::LsfInfo info = lfl::read_lsf_info(tmp / "plain.lsf");
  EXPECT_EQ(info.version, 1u);
  EXPECT_FALSE(info.has_depth);
  EXPECT_FALSE(lfl::load_lsf(tmp / "plain.lsf").has_depth());
}

TEST(Depth, BadPlanesAreRefusedWithCodes) {
  TempDir tmp;
  lfl::LightField f = small_field();
  f.set_depth(ramp(3 * 2 * 8 * 6));
  lfl::save_lsf(f, tmp / "d.lsf", lfl::Encoding::rgba8);
  const std::string good = lftest::read_file(tmp / "d.lsf");
  lfl::LsfInfo info = lfl::read_lsf_info(tmp / "d.lsf");
  auto patched = [&](std::size_t at, const void* v, std::size_t n) {
    std::string b = good;
    std::memcpy(b.data() + at, v, n);
    lftest::write_file(tmp / "bad.lsf", b);
    return code_of([&] { lfl::load_lsf(tmp / "bad.lsf"); });
  };
  const float negative = -1;
  EXPECT_EQ(patched(info.depth_offset + 8, &negative, 4), "LF603");
  const std::uint64_t size = info.depth_size - 4;
  EXPECT_EQ(patched(96, &size, 8), "LF303");
  const std::uint32_t flags = 3;
  EXPECT_EQ(patched(84, &flags, 4), "LF304");
  const std::uint32_t v3 = 3;
  EXPECT_EQ(patched(8, &v3, 4), "LF302");
  const char one = 1;
  EXPECT_EQ(patched(104, &one, 1), "LF304");  // version 2 reserves 104..127
  EXPECT_EQ(patched(127, &one, 1), "LF304");
  // A version 1 file may not use the depth fields.
  const std::uint32_t v1 = 1;
  EXPECT_EQ(patched(8, &v1, 4), "LF304");
  // Direct values are checked by the same validator.
  EXPECT_EQ(code_of([&] { f.set_depth(std::vector<float>(3 * 2 * 8 * 6, -kInf)); }), "LF603");
  EXPECT_EQ(code_of([&] { f.set_depth(std::vector<float>(5, 1.0f)); }), "LF602");
}

TEST(Depth, FolderRoundTripAndManifestMaps) {
  TempDir tmp;
  lfl::LightField f = small_field();
  std::vector<float> d = ramp(3 * 2 * 8 * 6);
  d[2] = kInf;
  f.set_depth(d);
  lfl::save_folder(f, tmp / "lf");
  const std::string manifest = lftest::read_file(tmp / "lf" / "lightfield.toml");
  EXPECT_NE(manifest.find("depth = 'depth_{row:02}_{col:02}.pfm'"), std::string::npos) << manifest;
  int w = 0, h = 0;
  std::vector<float> v1 = read_pfm_by_hand(tmp / "lf" / "depth_01_02.pfm", w, h);
  ASSERT_EQ(w * h, 48);
  EXPECT_EQ(v1[0], d[5 * 48]);  // view (col 2, row 1) is view 5
  lfl::LightField back = lfl::load_folder(tmp / "lf");
  ASSERT_TRUE(back.has_depth());
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_TRUE(same(back.depth()[i], d[i])) << i;
}

TEST(Depth, ManifestReadsSixteenBitPngWithAScale) {
  TempDir tmp;
  lfl::save_folder(small_field(2, 1, 4, 3), tmp / "lf");
  // 16-bit PNGs written by OpenImageIO directly, one per view: value 1000 * (view + 1) + pixel.
  for (int v = 0; v < 2; ++v) {
    std::vector<std::uint16_t> px(12);
    for (int i = 0; i < 12; ++i)
      px[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(1000 * (v + 1) + i);
    auto out = OIIO::ImageOutput::create("png");
    OIIO::ImageSpec spec(4, 3, 1, OIIO::TypeDesc::UINT16);
    fs::path p = tmp / "lf" / ("z" + std::to_string(v) + ".png");
    ASSERT_TRUE(out->open(p.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
    out->close();
  }
  std::string m = lftest::read_file(tmp / "lf" / "lightfield.toml");
  m.insert(m.find("uv_min"), "depth = \"z{index}.png\"\ndepth_scale = 0.001\n");
  lftest::write_file(tmp / "lf" / "lightfield.toml", m);
  lfl::LightField back = lfl::load_folder(tmp / "lf");
  ASSERT_TRUE(back.has_depth());
  EXPECT_FLOAT_EQ(back.view_depth(0)[0], 1.0f);
  EXPECT_FLOAT_EQ(back.view_depth(1)[11], 2.011f);
  // lsfield info says what the manifest promises.
  auto r = lftest::lsfield("info --json " + lftest::quote((tmp / "lf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["depth"]["stored"], "z{index}.png");
  EXPECT_DOUBLE_EQ(j["depth"]["scale"].get<double>(), 0.001);
}

TEST(Depth, BadDepthFilesGetClearErrors) {
  TempDir tmp;
  lfl::save_folder(small_field(1, 1, 4, 3), tmp / "lf");
  std::string m = lftest::read_file(tmp / "lf" / "lightfield.toml");
  m.insert(m.find("uv_min"), "depth = \"z.pfm\"\n");
  lftest::write_file(tmp / "lf" / "lightfield.toml", m);
  auto load_code = [&] { return code_of([&] { lfl::load_folder(tmp / "lf"); }); };
  EXPECT_EQ(load_code(), "LF201");  // missing
  write_pfm_by_hand(tmp / "lf" / "z.pfm", 4, 3, std::vector<float>(12, 1.0f), true);
  EXPECT_EQ(load_code(), "LF601");  // truncated
  write_pfm_by_hand(tmp / "lf" / "z.pfm", 5, 3, std::vector<float>(15, 1.0f));
  EXPECT_EQ(load_code(), "LF602");  // another size
  std::vector<float> neg(12, 1.0f);
  neg[7] = -2;
  write_pfm_by_hand(tmp / "lf" / "z.pfm", 4, 3, neg);
  EXPECT_EQ(load_code(), "LF603");
  lftest::write_file(tmp / "lf" / "z.pfm", "Pf\n99999999 1\n-1\n");
  EXPECT_NE(load_code(), "none");
  lftest::write_file(tmp / "lf" / "z.pfm", "P6\n4 3\n255\n");
  EXPECT_EQ(load_code(), "LF601");
  // Through the command line: the diagnostic names the file and the code, exit 1.
  write_pfm_by_hand(tmp / "lf" / "z.pfm", 4, 3, neg);
  auto r = lftest::lsfield("pack " + lftest::quote((tmp / "lf").string()) + " -o " +
                           lftest::quote((tmp / "x.lsf").string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("z.pfm: error[LF603]: depth at pixel (3, 1) is -2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "x.lsf"));
  // A ray table carries none.
  std::string rt =
      "parameterization = \"two-plane\"\ncontent = \"ray-table\"\nviews = [1, 1]\n"
      "images = \"r_{layer}.exr\"\ndepth = \"z.pfm\"\n";
  EXPECT_EQ(code_of([&] { lfl::parse_manifest(rt, "m", true); }), "LF104");
}

TEST(Depth, InfoShowsThePlane) {
  TempDir tmp;
  lfl::LightField f = small_field();
  std::vector<float> d = ramp(3 * 2 * 8 * 6);
  d[0] = kNan;
  d[1] = kInf;
  f.set_depth(d);
  lfl::save_lsf(f, tmp / "d.lsf", lfl::Encoding::rgba8);
  auto r = lftest::lsfield("info --json " + lftest::quote((tmp / "d.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["depth"]["stored"], "plane");
  EXPECT_EQ(j["depth"]["views_with_depth"], 6);
  EXPECT_DOUBLE_EQ(j["depth"]["min"].get<double>(), d[2]);
  EXPECT_DOUBLE_EQ(j["depth"]["max"].get<double>(), d.back());
  EXPECT_EQ(j["depth"]["unknown_pixels"], 1);
  EXPECT_EQ(j["depth"]["empty_pixels"], 1);
  auto t = lftest::lsfield("info " + lftest::quote((tmp / "d.lsf").string()));
  EXPECT_NE(t.output.find("depth.stored: plane"), std::string::npos) << t.output;
  lfl::save_lsf(small_field(), tmp / "p.lsf", lfl::Encoding::rgba8);
  auto p = lftest::lsfield("info --json " + lftest::quote((tmp / "p.lsf").string()));
  EXPECT_TRUE(nlohmann::json::parse(p.output)["depth"].is_null());
}

TEST(Depth, SynthDepthIsExactAtAnalyticPoints) {
  lfl::SynthOptions o;
  o.cols = o.rows = 3;
  o.width = o.height = 64;
  o.samples = 1;
  lfl::LightField f = lfl::synthesize("refocus", o);
  ASSERT_TRUE(f.has_depth());
  // The centre camera sits at (0, 0, 0) looking down -z; pixel (x, y) aims at the st plane
  // (z = -1) at (-1 + (x + .5) / 32, 1 - (y + .5) / 32).
  auto at = [&](int x, int y) { return f.view_depth(4)[static_cast<std::size_t>(y) * 64 + x]; };
  EXPECT_NEAR(at(32, 32), 1.0f, 1e-6);  // the card at z = -1.0
  EXPECT_NEAR(at(16, 19), 0.7f, 1e-6);  // st (-0.48, 0.39): the card at z = -0.7 at (-0.34, 0.27)
  EXPECT_NEAR(at(47, 41), 1.6f, 1e-6);  // st (0.48, -0.30): hits only the card at z = -1.6
  EXPECT_TRUE(std::isinf(at(63, 0)));   // the top-right corner misses every card
  // The plane scene fills the st rectangle: every pixel of every view is at depth 1.
  lfl::LightField p = lfl::synthesize("plane", o);
  for (float v : p.depth()) ASSERT_NEAR(v, 1.0f, 1e-6);
}

TEST(Depth, HciImportConvertsTheGroundTruth) {
  LF_REQUIRE_DATASET(hci, "hci-antinous-9x9-512");
  auto params = lftest::dataset("hci-parameters");
  lfl::ImportOptions o;
  double focal = 100, sensor = 35, baseline = 30, focus = 10;  // the importer's defaults
  if (params) {
    o.parameters = *params / "dino.cfg";  // 9x9 cameras of 512x512 like antinous
    focal = 100, sensor = 35, baseline = 60, focus = 6.900000095367432;
  }
  lfl::Imported imp = lfl::import_hci(hci, o);
  const lfl::LightField& f = imp.lightfield;
  ASSERT_TRUE(f.has_depth());
  int w = 0, h = 0;
  std::vector<float> disp = read_pfm_by_hand(hci / "gt_disp_lowres.pfm", w, h);
  ASSERT_EQ(w, 512);
  // toolkit/scenes/base_scene.py, disp2depth: q = baseline_mm * focal_mm * max(w, h);
  // depth_m = 1 / ((1000 * sensor_mm) * disp / q + 1 / focus_m).
  const double q = baseline * focal * 512;
  for (auto [x, y] : {std::pair{256, 256}, {100, 40}, {300, 480}, {10, 500}, {200, 150}}) {
    const double d = disp[static_cast<std::size_t>(y) * w + x];
    const double expected = 1.0 / ((1000.0 * sensor) * d / q + 1.0 / focus);
    EXPECT_NEAR(f.view_depth(40)[static_cast<std::size_t>(y) * w + x], expected, 1e-5 * expected)
        << x << "," << y;
  }
  EXPECT_TRUE(std::isnan(f.view_depth(0)[0]));  // other views: unknown
  EXPECT_NE(imp.manifest.source.at("depth").find("gt_disp_lowres.pfm"), std::string::npos);
}

TEST(Depth, EstimateOnASyntheticLightFieldIsNearTheTruth) {
  TempDir tmp;
  auto r = lftest::lsfield("synth refocus --views 9x9 --size 96x96 --samples 2 -o " +
                           lftest::quote((tmp / "s.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lftest::lsfield("depth " + lftest::quote((tmp / "s.lsf").string()) + " -o " +
                      lftest::quote((tmp / "d.pfm").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  lfl::LightField truth = lfl::load_lsf(tmp / "s.lsf");
  int w = 0, h = 0;
  std::vector<float> est = read_pfm_by_hand(tmp / "d.pfm", w, h);
  ASSERT_EQ(w, 96);
  // synth's geometry: cameras 1/8 apart (uv -0.5..0.5, 9 columns), st plane 1 away and 2 wide
  // over 96 pixels: disparity = (1 / depth - 1) * (1/8) / (2/96).
  int near = 0, count = 0;
  for (int y = 4; y < h - 4; ++y)
    for (int x = 4; x < w - 4; ++x) {
      // Only pixels whose 9x9 neighbourhood lies on one card (the background is empty).
      bool flat = true;
      const float z = truth.view_depth(40)[static_cast<std::size_t>(y) * w + x];
      for (int dy = -4; dy <= 4 && flat; ++dy)
        for (int dx = -4; dx <= 4; ++dx)
          if (truth.view_depth(40)[static_cast<std::size_t>(y + dy) * w + x + dx] != z) flat = false;
      if (!flat || std::isinf(z)) continue;
      const double expected = (1.0 / z - 1) * (1.0 / 8) / (2.0 / 96);
      ++count;
      if (std::abs(est[static_cast<std::size_t>(y) * w + x] - expected) < 0.1) ++near;
    }
  ASSERT_GT(count, 1000);
  EXPECT_GT(static_cast<double>(near) / count, 0.9) << near << " of " << count;
  // The estimate does not depend on how many threads compute it.
  for (const char* t : {"1", "3"}) {
    r = lftest::lsfield("depth " + lftest::quote((tmp / "s.lsf").string()) + " --threads " + t + " -o " +
                        lftest::quote((tmp / "t.pfm").string()));
    ASSERT_EQ(r.rc, 0) << r.output;
    int tw = 0, th = 0;
    EXPECT_EQ(read_pfm_by_hand(tmp / "t.pfm", tw, th), est) << t << " threads";
  }
  // Per-view depth into a pack: every view gets some.
  r = lftest::lsfield("depth " + lftest::quote((tmp / "s.lsf").string()) + " -o " +
                      lftest::quote((tmp / "e.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j =
      nlohmann::json::parse(lftest::lsfield("info --json " + lftest::quote((tmp / "e.lsf").string())).output);
  EXPECT_EQ(j["depth"]["views_with_depth"], 81);
}

TEST(Depth, EstimateRefusesWhatItCannotDo) {
  TempDir tmp;
  auto r = lftest::lsfield("synth plane --views 3x3 --size 16x16 --parameterization sphere-plane -o " +
                           lftest::quote((tmp / "s.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lftest::lsfield("depth " + lftest::quote((tmp / "s.lsf").string()) + " -o " +
                      lftest::quote((tmp / "d.pfm").string()));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("error[LF604]"), std::string::npos) << r.output;
  r = lftest::lsfield("synth plane --views 3x3 --size 16x16 -o " + lftest::quote((tmp / "t.lsf").string()));
  r = lftest::lsfield("depth " + lftest::quote((tmp / "t.lsf").string()) + " --disparity 4,-4 -o " +
                      lftest::quote((tmp / "d.pfm").string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.output.find("error[LF503]"), std::string::npos) << r.output;
  r = lftest::lsfield("depth " + lftest::quote((tmp / "t.lsf").string()) + " --step 0.00001 -o " +
                      lftest::quote((tmp / "d.pfm").string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.output.find("labels, more than"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "d.pfm"));
}

// The benchmark's general metrics (toolkit/metrics/general_metrics.py): BadPix(0.07) and MSE x 100
// over the pixels 15 or more from every edge (base_scene.py's boundary_offset), computed here
// apart from the estimator. The bounds guard the scores docs/depth.md reports.
TEST(Depth, HciScoresAgainstTheGroundTruth) {
  LF_REQUIRE_DATASET(hci, "hci-antinous-9x9-512");
  TempDir tmp;
  auto r = lftest::lsfield("depth " + lftest::quote(hci.string()) + " --format hci -o " +
                           lftest::quote((tmp / "d.pfm").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  int w = 0, h = 0, gw = 0, gh = 0;
  std::vector<float> est = read_pfm_by_hand(tmp / "d.pfm", w, h);
  std::vector<float> gt = read_pfm_by_hand(hci / "gt_disp_lowres.pfm", gw, gh);
  ASSERT_EQ(w, gw);
  ASSERT_EQ(h, gh);
  double bad = 0, se = 0, n = 0;
  for (int y = 15; y < h - 15; ++y)
    for (int x = 15; x < w - 15; ++x) {
      const double d = est[static_cast<std::size_t>(y) * w + x] - gt[static_cast<std::size_t>(y) * w + x];
      bad += std::abs(d) > 0.07 ? 1 : 0;
      se += d * d;
      ++n;
    }
  const double badpix = 100 * bad / n, mse100 = 100 * se / n;
  std::printf("HCI antinous: BadPix(0.07) %.2f %%, MSE x 100 %.3f\n", badpix, mse100);
  // The plain cost volume over the cross scores 36.6 % and 66.8; the estimate 4.86 % and 2.54
  // (docs/depth.md), under the benchmark's goal of 10 % and 3.
  EXPECT_LT(badpix, 6.5);
  EXPECT_LT(mse100, 3.0);
}
