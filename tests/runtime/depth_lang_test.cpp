// Depth in programs and out of lsrender (docs/depth.md, "Depth in programs", "Depth out"):
// LiSampleDepth on GL against the reference interpreter and against the exact depth of synth
// scenes, LiOverByDepth, R0008, and lsrender's --focus-at, --aov depth and --rgbd.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/synth.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/renderer.h"
#include "run_command.h"

namespace {

namespace fs = std::filesystem;
namespace rt = lightshop::runtime;
namespace lf = lightshop::lightfield;
namespace scene = lightshop::scene;

// A pinhole at z = 2 looking down -z whose rays cross the uv plane (z = 0) within ±0.4 and the
// st plane (z = -1) within ±0.6: inside synth's data everywhere.
scene::Camera pinhole() {
  scene::Camera c;
  c.name = "cam";
  c.position = {0.0, 0.0, 2.0};
  c.lower_left = {-0.2, -0.2, 1.0};
  c.right = {0.4, 0.0, 0.0};
  c.up = {0.0, 0.4, 0.0};
  return c;
}

scene::Scene one_lightfield(const scene::Camera& camera) {
  scene::Scene s;
  s.cameras.push_back(camera);
  scene::LightFieldRef ref;
  ref.name = "lf";
  s.lightfields.push_back(ref);
  return s;
}

lf::LightField synth(const std::string& name) {
  lf::SynthOptions o;
  o.cols = o.rows = 5;
  o.width = o.height = 48;
  o.samples = 1;
  return lf::synthesize(name, o);
}

// The depth of the pixel's centre ray, in red; green says whether one was met.
const char* kDepthProgram = R"(LtColor main(LtVec2 pixel) {
  LtFloat d = LiSampleDepth(lf, LiGetRay(0, pixel, LtVec2(0.0)));
  return LtColor(d < LI_NO_DEPTH ? d : -1.0, d < LI_NO_DEPTH ? 1.0 : 0.0, 0.0, 1.0);
}
)";

struct Both {
  rt::Image gl, cpu;
  std::string gl_errors, cpu_errors;
};

Both render_both(const scene::Scene& s, const lf::LightField& l, const std::string& program, int w, int h) {
  Both out;
  auto context = rt::create_context(rt::Backend::Egl);
  rt::Renderer r(*context);
  r.set_scene(s);
  r.set_lightfield(0, l);
  lightshop::DiagnosticList d;
  if (r.set_program_source("depth.lsl", program, d))
    out.gl = r.render(w, h);
  else
    for (const lightshop::Diagnostic& e : d.all()) out.gl_errors += e.code + ": " + e.message + "\n";
  rt::CpuRenderer c;
  c.set_scene(s);
  c.set_lightfield(0, l);
  lightshop::DiagnosticList dc;
  if (c.set_program_source("depth.lsl", program, dc))
    out.cpu = c.render(w, h, 1);
  else
    for (const lightshop::Diagnostic& e : dc.all()) out.cpu_errors += e.code + ": " + e.message + "\n";
  return out;
}

// The distance from the pinhole to plane z = -1 along the ray through pixel (x, y), rows top first.
double plane_distance(int x, int row, int w, int h) {
  const double ox = -0.2 + 0.4 * (x + 0.5) / w, oy = -0.2 + 0.4 * (h - 1 - row + 0.5) / h;
  return 3.0 * std::sqrt(ox * ox + oy * oy + 1.0);
}

TEST(DepthLanguage, PlaneDepthIsExactOnGlAndInterpreter) {
  const int w = 16, h = 12;
  Both b = render_both(one_lightfield(pinhole()), synth("plane"), kDepthProgram, w, h);
  ASSERT_EQ(b.gl_errors, "");
  ASSERT_EQ(b.cpu_errors, "");
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      const double expected = plane_distance(x, row, w, h);
      EXPECT_NEAR(b.gl.pixel(x, row)[0], expected, 2e-4) << x << "," << row;
      EXPECT_NEAR(b.cpu.pixel(x, row)[0], expected, 2e-5) << x << "," << row;
      EXPECT_EQ(b.gl.pixel(x, row)[1], 1.0f);
    }
}

TEST(DepthLanguage, CardsAgreeWithTheInterpreterAndTheMiddleCard) {
  const int w = 32, h = 32;
  Both b = render_both(one_lightfield(pinhole()), synth("refocus"), kDepthProgram, w, h);
  ASSERT_EQ(b.gl_errors, "");
  ASSERT_EQ(b.cpu_errors, "");
  // Agreement: everywhere but where a silhouette's blend sits at the half-weight threshold,
  // which the GPU's filter weights may put on the other side.
  int agree = 0;
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x)
      agree += std::abs(b.gl.pixel(x, row)[0] - b.cpu.pixel(x, row)[0]) < 2e-3f &&
               b.gl.pixel(x, row)[1] == b.cpu.pixel(x, row)[1];
  EXPECT_GE(agree, w * h * 97 / 100);
  // The centre rays meet the middle card (z = -1, every view sees it there): the plane's distance.
  for (int row : {15, 16})
    for (int x : {15, 16}) {
      EXPECT_NEAR(b.cpu.pixel(x, row)[0], plane_distance(x, row, w, h), 1e-4);
      EXPECT_NEAR(b.gl.pixel(x, row)[0], plane_distance(x, row, w, h), 1e-3);
    }
  // The top-right corner sees past the cards: nothing; the top-left one the near card (z = -0.7).
  EXPECT_EQ(b.cpu.pixel(31, 0)[1], 0.0f);
  EXPECT_EQ(b.gl.pixel(31, 0)[1], 0.0f);
  EXPECT_NEAR(b.cpu.pixel(0, 0)[0], plane_distance(0, 0, w, h) * 2.7 / 3.0, 1e-4);
}

TEST(DepthLanguage, OverByDepthSortsPerPixel) {
  // Three constant colours whose depths order differently left and right of the middle.
  const char* program = R"(LtColor main(LtVec2 pixel) {
  LtFloat s = pixel.x < 8.0 ? 1.0 : -1.0;
  LtColor red = LtColor(0.5, 0.0, 0.0, 0.5), green = LtColor(0.0, 0.5, 0.0, 0.5), blue = LtColor(0.0, 0.0, 1.0, 1.0);
  LtColor two = LiOverByDepth(red, 2.0 + s, green, 2.0);
  LtColor three = LiOverByDepth(red, 2.0 + s, green, 2.0, blue, 2.5);
  return pixel.y < 4.0 ? two : three + 0.0 * LiSampleLF(lf, LiGetRay(0, pixel, LtVec2(0.0)));
}
)";
  Both b = render_both(one_lightfield(pinhole()), synth("plane"), program, 16, 8);
  ASSERT_EQ(b.gl_errors, "");
  ASSERT_EQ(b.cpu_errors, "");
  // Bottom rows (rows 4..7 top first): left red is farther, so green over red; right red over green.
  const float* left = b.cpu.pixel(2, 6);
  const float* right = b.cpu.pixel(12, 6);
  EXPECT_NEAR(left[0], 0.25f, 1e-6);  // green over red: red · 0.5
  EXPECT_NEAR(left[1], 0.5f, 1e-6);
  EXPECT_NEAR(right[0], 0.5f, 1e-6);
  EXPECT_NEAR(right[1], 0.25f, 1e-6);
  // Top rows: red at 3 behind blue at 2.5 on the left (green, blue, red: opaque blue hides red);
  // nearest on the right (red, green, blue).
  EXPECT_NEAR(b.cpu.pixel(2, 1)[0], 0.0f, 1e-6);
  EXPECT_NEAR(b.cpu.pixel(2, 1)[1], 0.5f, 1e-6);
  EXPECT_NEAR(b.cpu.pixel(2, 1)[2], 0.5f, 1e-6);
  EXPECT_NEAR(b.cpu.pixel(12, 1)[0], 0.5f, 1e-6);
  EXPECT_NEAR(b.cpu.pixel(12, 1)[1], 0.25f, 1e-6);
  EXPECT_NEAR(b.cpu.pixel(12, 1)[2], 0.25f, 1e-6);
  for (int row = 0; row < 8; ++row)
    for (int x = 0; x < 16; ++x)
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(b.gl.pixel(x, row)[k], b.cpu.pixel(x, row)[k], 1e-5);
}

TEST(DepthLanguage, LightFieldWithoutDepthIsR0008OnBothBackends) {
  lf::LightField l = synth("plane");
  l.clear_depth();
  Both b = render_both(one_lightfield(pinhole()), l, kDepthProgram, 8, 8);
  EXPECT_NE(b.gl_errors.find("R0008: light field `lf` has no depth"), std::string::npos) << b.gl_errors;
  EXPECT_NE(b.cpu_errors.find("R0008: light field `lf` has no depth"), std::string::npos) << b.cpu_errors;
  // Sampling its colour alone needs no depth.
  Both c =
      render_both(one_lightfield(pinhole()), l,
                  "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0.0))); }\n", 8, 8);
  EXPECT_EQ(c.gl_errors, "");
  EXPECT_EQ(c.cpu_errors, "");
}

// lsrender as a process.
class DepthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lightshop-depth-cli-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run(std::string(LSFIELD_PATH) + " synth refocus --views 5x5 --size 64x64 -o " +
                  (dir_ / "cards.lsf").string() + " -q"),
              0);
    ASSERT_EQ(run(std::string(LSFIELD_PATH) + " synth plane --views 5x5 --size 64x64 -o " +
                  (dir_ / "plane.lsf").string() + " -q"),
              0);
    std::ofstream(dir_ / "shader.lsl")
        << "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0.0))); }\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The scene: the pinhole above (a lens of `lens` for --focus-at) over light field `file`.
  fs::path scene(const std::string& file, double lens = 0) {
    fs::path p = dir_ / ("scene-" + file + ".toml");
    std::ofstream(p)
        << "[[camera]]\nname = \"cam\"\nposition = [0.0, 0.0, 2.0]\nlower_left = [-0.2, -0.2, 1.0]\n"
           "right = [0.4, 0.0, 0.0]\nup = [0.0, 0.4, 0.0]\nlens_width = "
        << lens << "\nlens_height = " << lens
        << "\nfocal_distance = 1.0\n\n[[lightfield]]\nname = \"lf\"\npath = \"" << (dir_ / file).string()
        << "\"\n";
    return p;
  }
  static int run(const std::string& command, std::string* out = nullptr) {
    return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command + " 2>&1",
                                                out);
  }
  std::string lsrender(const fs::path& scene_file, const std::string& args) {
    return std::string(LSRENDER_PATH) + " " + scene_file.string() + " " + (dir_ / "shader.lsl").string() +
           " " + args;
  }
  fs::path dir_;
};

TEST_F(DepthCli, FocusAtTheMiddleCard) {
  std::string out;
  // The centre pixel sees the middle card at z = -1: 3 along the axis from the camera at z = 2.
  ASSERT_EQ(
      run(lsrender(scene("cards.lsf", 0.2), "--size 64x64 --focus-at 32,32 -o " + (dir_ / "f.png").string()),
          &out),
      0)
      << out;
  const size_t at = out.find("focal distance ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(at + 15)), 3.0, 1e-3) << out;
  EXPECT_TRUE(fs::exists(dir_ / "f.png"));
  // Where the ray meets nothing it is R0008 and nothing is written.
  EXPECT_EQ(
      run(lsrender(scene("cards.lsf", 0.2), "--size 64x64 --focus-at 0,0 -o " + (dir_ / "g.png").string()),
          &out),
      1);
  EXPECT_NE(out.find("error[R0008]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "g.png"));
  EXPECT_EQ(
      run(lsrender(scene("cards.lsf"), "--size 64x64 --focus-at 64,3 -o " + (dir_ / "g.png").string()), &out),
      2);
}

TEST_F(DepthCli, AovDepthIsTheExactDepth) {
  std::string out;
  const fs::path pfm = dir_ / "depth.pfm";
  ASSERT_EQ(run(lsrender(scene("plane.lsf"), "--size 20x16 --aov depth -o " + pfm.string()), &out), 0) << out;
  lf::DepthMap m = lf::read_depth_map(pfm);
  ASSERT_EQ(m.width, 20);
  ASSERT_EQ(m.height, 16);
  for (int row = 0; row < 16; ++row)
    for (int x = 0; x < 20; ++x)
      EXPECT_NEAR(m.values[static_cast<size_t>(row) * 20 + static_cast<size_t>(x)],
                  plane_distance(x, row, 20, 16), 1e-4);
  // EXR: one float channel, the same values.
  const fs::path exr = dir_ / "depth.exr";
  ASSERT_EQ(run(lsrender(scene("plane.lsf"), "--size 20x16 --aov depth -o " + exr.string()), &out), 0) << out;
  lf::DepthMap e = lf::read_depth_map(exr);
  ASSERT_EQ(e.values.size(), m.values.size());
  for (size_t i = 0; i < e.values.size(); ++i) EXPECT_FLOAT_EQ(e.values[i], m.values[i]);
  // The cards: +inf where the rays pass every card (the top-right corner).
  ASSERT_EQ(run(lsrender(scene("cards.lsf"), "--size 20x16 --aov depth -o " + pfm.string()), &out), 0) << out;
  lf::DepthMap c = lf::read_depth_map(pfm);
  EXPECT_TRUE(std::isinf(c.values[19]));
  EXPECT_NEAR(c.values[8 * 20 + 10], plane_distance(10, 8, 20, 16), 1e-3);
  EXPECT_EQ(run(lsrender(scene("plane.lsf"), "--aov depth -o " + (dir_ / "d.png").string()), &out), 2);
  EXPECT_NE(out.find("--aov depth writes .exr or .pfm"), std::string::npos) << out;
}

TEST_F(DepthCli, RgbdSideBySideNearWhite) {
  std::string out;
  const fs::path rgbd = dir_ / "photo.png", plain = dir_ / "plain.png";
  ASSERT_EQ(run(lsrender(scene("plane.lsf"), "--size 20x16 --rgbd -o " + rgbd.string()), &out), 0) << out;
  ASSERT_EQ(run(lsrender(scene("plane.lsf"), "--size 20x16 -o " + plain.string()), &out), 0) << out;
  auto read = [](const fs::path& p, int& w, int& h, int& n) {
    auto in = OIIO::ImageInput::open(p.string());
    w = in->spec().width, h = in->spec().height, n = in->spec().nchannels;
    std::vector<unsigned char> px(static_cast<size_t>(w) * h * n);
    in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, px.data());
    return px;
  };
  int w = 0, h = 0, n = 0, pw = 0, ph = 0, pn = 0;
  std::vector<unsigned char> a = read(rgbd, w, h, n), p = read(plain, pw, ph, pn);
  ASSERT_EQ(w, 40);
  ASSERT_EQ(h, 16);
  // Left: the colour (the plane is opaque, so as rendered).
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 20; ++x)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(a[(static_cast<size_t>(y) * 40 + x) * n + k],
                  p[(static_cast<size_t>(y) * 20 + x) * pn + k]);
  // Right: grey, nearest (the centre) white, farthest (a corner) black, monotone in the depth.
  auto grey = [&](int x, int y) { return int(a[(static_cast<size_t>(y) * 40 + 20 + x) * n]); };
  EXPECT_GE(grey(9, 7), 250);
  EXPECT_EQ(grey(0, 0), 0);
  EXPECT_EQ(grey(5, 4), int(a[(static_cast<size_t>(4) * 40 + 25) * n + 1]));
  EXPECT_GT(grey(5, 4), grey(2, 2));
}

}  // namespace
