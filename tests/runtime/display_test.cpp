// lsrender --display as a process (docs/quilts.md, "The panel render"): every subpixel of the
// panel image holds the program's colour for the ray of its own view, checked against rays this
// test computes itself from the calibration with the vendor's interleaving formula; the focus
// plane is the same in every view; bad calibrations are refused with R0109.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;
const std::string kLsrender = LSRENDER_PATH;
const fs::path kCalibration = DISPLAY_CALIBRATION;  // tests/data/display/visual.json

int run(const std::string& command, std::string* out = nullptr) {
  return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command, out);
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("lsrender-display-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path operator/(const std::string& s) const { return path / s; }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

struct Pixels {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;
  // (x, y) from the lower-left, as the panel's calibration counts them.
  float at(int x, int y, int c) const {
    return values[(static_cast<size_t>(height - 1 - y) * width + x) * channels + c];
  }
};

Pixels read_image(const fs::path& p) {
  Pixels px;
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << p;
  if (!in) return px;
  px.width = in->spec().width;
  px.height = in->spec().height;
  px.channels = in->spec().nchannels;
  px.values.resize(static_cast<size_t>(px.width) * px.height * px.channels);
  in->read_image(0, 0, 0, px.channels, OIIO::TypeDesc::FLOAT, px.values.data());
  return px;
}

// The calibration of tests/data/display/visual.json, and the vendor's interleaving
// (@lookingglass/webxr 0.6: GetSubpixelViews) written out here on its own.
struct Cal {
  double pitch = 10, slope = -5, center = 0.3, dpi = 100, cone = 40;
  int w = 64, h = 48;
  int pattern = 0;
  std::vector<std::vector<double>> cells;
  double view(int x, int y, int c) const {
    const double lens = pitch * w / dpi * std::cos(std::atan(1 / slope));
    const double tilt = static_cast<double>(h) / (w * slope);
    const double u = (x + 0.5) / w, v = (y + 0.5) / h;
    double a;
    if (cells.empty()) {
      a = u + c / (3.0 * w) + v * tilt;
    } else {
      int cell = pattern == 2 ? x % 2 : 0;
      const std::vector<double>& o = cells[static_cast<size_t>(cell) % cells.size()];
      a = u + o[2 * c] / w + (v + o[2 * c + 1] / h) * tilt;
    }
    a = a * lens - center;
    return 1 - (a - std::floor(a));  // invView = 1
  }
};

// The ray's origin along x and its direction's x per unit z, encoded as colours.
const char* kOriginShader = R"(LtColor main(LtVec2 p)
{
  LtRay r = LiGetRay(0, p, LtVec2(0, 0));
  LtFloat v = 0.5 + r.pos.x;
  return LtVec4(v, v, v, 1);
}
)";
// Where the ray meets the focus plane (z = -2): the same point in every view.
const char* kFocusShader = R"(LtColor main(LtVec2 p)
{
  LtRay r = LiGetRay(0, p, LtVec2(0, 0));
  LtFloat t = (-2.0 - r.pos.z) / r.dir.z;
  LtVec3 hit = r.pos + t * r.dir;
  return LtVec4(0.5 + 0.25 * hit.x, 0.5 + 0.25 * hit.y, 0.5 + 0.25 * hit.x, 1);
}
)";
// An image-plane camera at the origin looking down -z, image plane at distance 1 (4:3), focus 2.
const char* kScene = R"([[camera]]
name = "view"
position = [0.0, 0.0, 0.0]
lower_left = [-0.6666666666666666, -0.5, -1.0]
right = [1.3333333333333333, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
focal_distance = 2.0
)";

void check_origins(const Pixels& panel, const Cal& cal, double cone_degrees) {
  ASSERT_EQ(panel.width, cal.w);
  ASSERT_EQ(panel.height, cal.h);
  double worst = 0, lo = 1e9, hi = -1e9;
  for (int y = 0; y < cal.h; ++y)
    for (int x = 0; x < cal.w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double theta = cone_degrees * M_PI / 180 * (cal.view(x, y, c) - 0.5);
        const double expected = 0.5 + 2.0 * std::tan(theta);  // D · tan θ along the right axis (x)
        worst = std::max(worst, std::abs(panel.at(x, y, c) - expected));
        lo = std::min(lo, expected);
        hi = std::max(hi, expected);
      }
  // float32 arithmetic on the GPU against double here: far below one view's step.
  EXPECT_LT(worst, 2e-3);
  // The views really span the cone: ±D·tan(cone/2), nearly all of it.
  EXPECT_GT(hi - lo, 0.95 * 2 * 2.0 * std::tan(cone_degrees / 2 * M_PI / 180));
}

TEST(LsrenderDisplay, EachSubpixelShadesTheRayOfItsOwnView) {
  TempDir dir("views");
  write(dir / "scene.toml", kScene);
  write(dir / "origin.lsl", kOriginShader);
  std::string out;
  const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " ";
  ASSERT_EQ(run(base + (dir / "origin.lsl").string() + " --display " + kCalibration.string() +
                    " --depth float -o " + (dir / "panel.exr").string(),
                &out),
            0)
      << out;
  EXPECT_NE(out.find("wrote"), std::string::npos) << out;
  check_origins(read_image(dir / "panel.exr"), Cal{}, 40);

  // --viewcone replaces the calibration's.
  ASSERT_EQ(run(base + (dir / "origin.lsl").string() + " --display " + kCalibration.string() +
                    " --viewcone 25 --depth float -o " + (dir / "panel25.exr").string(),
                &out),
            0)
      << out;
  check_origins(read_image(dir / "panel25.exr"), Cal{}, 25);

  // Subpixel cells (CellPatternMode 2: alternate columns), as newer panels' calibrations hold them.
  Cal cells;
  cells.pattern = 2;
  cells.cells = {{-0.31, 0.25, 0.28, 0.25, 0.0, -0.25}, {-0.31, -0.25, 0.28, -0.25, 0.0, 0.25}};
  write(dir / "cells.json", R"({"pitch": {"value": 10.0}, "slope": {"value": -5.0}, "center": {"value": 0.3},
    "viewCone": {"value": 40.0}, "invView": {"value": 1}, "DPI": {"value": 100.0},
    "screenW": {"value": 64}, "screenH": {"value": 48}, "flipImageX": {"value": 0},
    "CellPatternMode": {"value": 2.0}, "subpixelCells": [
      {"ROffsetX": -0.31, "ROffsetY": 0.25, "GOffsetX": 0.28, "GOffsetY": 0.25, "BOffsetX": 0.0, "BOffsetY": -0.25},
      {"ROffsetX": -0.31, "ROffsetY": -0.25, "GOffsetX": 0.28, "GOffsetY": -0.25, "BOffsetX": 0.0, "BOffsetY": 0.25}]})");
  ASSERT_EQ(run(base + (dir / "origin.lsl").string() + " --display " + (dir / "cells.json").string() +
                    " --depth float -o " + (dir / "cells.exr").string(),
                &out),
            0)
      << out;
  check_origins(read_image(dir / "cells.exr"), cells, 40);
}

TEST(LsrenderDisplay, TheFocusPlaneIsTheSameInEveryView) {
  TempDir dir("focus");
  write(dir / "scene.toml", kScene);
  write(dir / "focus.lsl", kFocusShader);
  std::string out;
  const std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "focus.lsl").string();
  ASSERT_EQ(
      run(base + " --display " + kCalibration.string() + " --depth float -o " + (dir / "panel.exr").string(),
          &out),
      0)
      << out;
  ASSERT_EQ(run(base + " --size 64x48 --depth float -o " + (dir / "plain.exr").string(), &out), 0) << out;
  const Pixels panel = read_image(dir / "panel.exr"), plain = read_image(dir / "plain.exr");
  ASSERT_EQ(panel.width, plain.width);
  double worst = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      worst = std::max(worst, static_cast<double>(std::abs(panel.at(x, y, 0) - plain.at(x, y, 0))));
      worst = std::max(worst, static_cast<double>(std::abs(panel.at(x, y, 1) - plain.at(x, y, 1))));
      worst = std::max(worst, static_cast<double>(std::abs(panel.at(x, y, 2) - plain.at(x, y, 2))));
      EXPECT_EQ(panel.at(x, y, 3), 1.0f);
    }
  EXPECT_LT(worst, 1e-4);
}

TEST(LsrenderDisplay, BadCalibrationsAreRefusedWithR0109) {
  TempDir dir("bad");
  write(dir / "scene.toml", kScene);
  write(dir / "origin.lsl", kOriginShader);
  const std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "origin.lsl").string();
  struct Case {
    std::string json, expect;
  };
  const std::string good_tail =
      R"("DPI": {"value": 100}, "screenW": {"value": 64}, "screenH": {"value": 48})";
  const std::vector<Case> cases = {
      {"{\"pitch\": {\"value\": 10},\n  \"slope\": ,}",
       "bad.json:2:12: error[R0109]: the calibration is not valid JSON"},
      {"[1, 2]", "error[R0109]: the calibration is not a JSON object"},
      {R"({"slope": {"value": -5}, "center": {"value": 0}, )" + good_tail + "}", "has no `pitch`"},
      {R"({"pitch": {"value": 10}, "slope": {"value": 0}, "center": {"value": 0}, )" + good_tail + "}",
       "`slope` must not be 0"},
      {R"({"pitch": {"value": -1}, "slope": {"value": -5}, "center": {"value": 0}, )" + good_tail + "}",
       "`pitch` must be above 0"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": "x", )" + good_tail + "}",
       "`center` is not a number"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "DPI": {"value": 100},
         "screenW": {"value": 64.5}, "screenH": {"value": 48}})",
       "`screenW` is 64.5"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "DPI": {"value": 100},
         "screenW": {"value": 100000}, "screenH": {"value": 48}})",
       "not a whole number from 1 to 8192"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "invView": {"value": 2}, )" +
           good_tail + "}",
       "`invView` is 2"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "viewCone": {"value": 180}, )" +
           good_tail + "}",
       "`viewCone` must be above 0 and below 180"},
      {R"({"pitch": {"value": 5000}, "slope": {"value": -5}, "center": {"value": 0}, )" + good_tail + "}",
       "a lenticule narrower than a pixel"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "subpixelCells": [{"ROffsetX": 1}], )" +
           good_tail + "}",
       "`subpixelCells[0]` has no `ROffsetY`"},
      {R"({"pitch": {"value": 10}, "slope": {"value": -5}, "center": {"value": 0}, "CellPatternMode": {"value": 7}, )" +
           good_tail + "}",
       "`CellPatternMode` is 7"},
  };
  for (const Case& c : cases) {
    write(dir / "bad.json", c.json);
    std::string out;
    EXPECT_EQ(
        run(base + " --display " + (dir / "bad.json").string() + " -o " + (dir / "p.png").string(), &out), 1)
        << c.json << "\n"
        << out;
    EXPECT_NE(out.find(c.expect), std::string::npos) << c.json << "\n" << out;
    EXPECT_NE(out.find("error[R0109]"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir / "p.png"));
  }
  std::string out;
  // Not a regular file, or none: R0202, exit status 2.
  EXPECT_EQ(run(base + " --display " + dir.path.string() + " -o " + (dir / "p.png").string(), &out), 2)
      << out;
  EXPECT_NE(out.find("error[R0202]"), std::string::npos) << out;
  EXPECT_EQ(
      run(base + " --display " + (dir / "none.json").string() + " -o " + (dir / "p.png").string(), &out), 2)
      << out;
  // Usage: the size is the panel's; no quilt; no CPU backend.
  EXPECT_EQ(
      run(base + " --display " + kCalibration.string() + " --size 8x8 -o " + (dir / "p.png").string(), &out),
      2);
  EXPECT_NE(out.find("--size does not apply"), std::string::npos) << out;
  EXPECT_EQ(
      run(base + " --display " + kCalibration.string() + " --quilt 2x2 -o " + (dir / "p.png").string(), &out),
      2);
  EXPECT_EQ(
      run(base + " --display " + kCalibration.string() + " --backend cpu -o " + (dir / "p.png").string(),
          &out),
      2);
  EXPECT_FALSE(fs::exists(dir / "p.png"));
}

}  // namespace
