// Depth in programs and out of lsrender (docs/depth.md, "Depth in programs", "Depth out"):
// LiSampleDepth on GL against the reference interpreter and against the exact depth of synth
// scenes, LiOverByDepth, R0008, and lsrender's --focus-at, --aov depth and --rgbd.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/lsf.h"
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

// synth's plane as a sphere-plane light field: cameras every 15 degrees of longitude (column 12
// at 0) and latitude (row 4 at 0) on the sphere of radius 3 around (0, 0, -1), the plane through
// that centre; each view's exact depth is along its own camera's axis.
lf::LightField sphere_plane_synth() {
  lf::SynthOptions o;
  o.parameterization = lf::Parameterization::sphere_plane;
  o.cols = 24;
  o.rows = 7;
  o.width = o.height = 48;
  o.samples = 1;
  return lf::synthesize("plane", o);
}

TEST(DepthLanguage, SpherePlaneDepthAgreesWithTheInterpreterAndThePlane) {
  const lf::LightField l = sphere_plane_synth();
  // The pinhole sits on camera (12, 4) and looks along its axis: every ray enters the sphere
  // there, so that camera alone is sampled, and its depth (3 over the whole plane) puts the
  // point on the plane itself: the exact distance.
  const int w = 16, h = 12;
  Both b = render_both(one_lightfield(pinhole()), l, kDepthProgram, w, h);
  ASSERT_EQ(b.gl_errors, "");
  ASSERT_EQ(b.cpu_errors, "");
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      EXPECT_NEAR(b.cpu.pixel(x, row)[0], plane_distance(x, row, w, h), 2e-5) << x << "," << row;
      EXPECT_NEAR(b.gl.pixel(x, row)[0], plane_distance(x, row, w, h), 2e-4) << x << "," << row;
    }
  // From a point off the sphere, up and to the side, the rays enter it between cameras: four
  // cameras are blended, each putting the point on the plane through its own texel's point
  // perpendicular to its axis. GL and the interpreter agree; the result is near the plane.
  scene::Camera c;
  c.name = "cam";
  c.position = {0.5, 0.4, 2.6};
  c.lower_left = {0.161, 0.089, 1.6};  // one unit toward -z, a 0.4 square around the axis to (0, 0, -1)
  c.right = {0.4, 0.0, 0.0};
  c.up = {0.0, 0.4, 0.0};
  Both o = render_both(one_lightfield(c), l, kDepthProgram, w, h);
  ASSERT_EQ(o.gl_errors, "");
  ASSERT_EQ(o.cpu_errors, "");
  int near_plane = 0;
  double worst = 0;
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      // The ray through the pixel's centre and its exact distance to z = -1.
      const double px = c.lower_left[0] + c.right[0] * (x + 0.5) / w - c.position[0];
      const double py = c.lower_left[1] + c.up[1] * (h - 1 - row + 0.5) / h - c.position[1];
      const double pz = c.lower_left[2] - c.position[2];
      const double len = std::sqrt(px * px + py * py + pz * pz);
      const double t = (-1.0 - c.position[2]) / (pz / len);
      ASSERT_EQ(o.cpu.pixel(x, row)[1], 1.0f) << x << "," << row;
      EXPECT_EQ(o.gl.pixel(x, row)[1], 1.0f) << x << "," << row;
      EXPECT_NEAR(o.gl.pixel(x, row)[0], o.cpu.pixel(x, row)[0], 1e-3 * t) << x << "," << row;
      near_plane += std::abs(o.cpu.pixel(x, row)[0] - t) < 0.01 * t;
      worst = std::max(worst, std::abs(o.cpu.pixel(x, row)[0] - t) / t);
    }
  EXPECT_EQ(near_plane, w * h) << "worst relative error " << worst;
  std::printf("off the sphere: worst relative distance to the plane %g\n", worst);
  // A ray that misses the camera sphere meets nothing.
  Both m = render_both(one_lightfield(pinhole()), l,
                       "LtColor main(LtVec2 p) { LtRay r = LiGetRay(0, p, LtVec2(0.0));\n"
                       "  r.pos = LtVec3(10.0, 0.0, 0.0); r.dir = LtVec3(0.0, 1.0, 0.0);\n"
                       "  return LtColor(LiSampleDepth(lf, r) < LI_NO_DEPTH ? 1.0 : 0.0); }\n",
                       4, 4);
  ASSERT_EQ(m.gl_errors, "");
  ASSERT_EQ(m.cpu_errors, "");
  EXPECT_EQ(m.gl.pixel(1, 1)[0], 0.0f);
  EXPECT_EQ(m.cpu.pixel(1, 1)[0], 0.0f);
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

// --focus-at holds the focus as `--set` does, over a focus pull of the scene (docs/animation.md):
// through the corner of the lens, the frames of the pull differ, and with --focus-at they are one.
TEST_F(DepthCli, FocusAtPinsAFocusPull) {
  const fs::path file = scene("cards.lsf", 0.2);
  std::ofstream(file, std::ios::app)
      << "\n[[track]]\ncamera = \"cam\"\npath = \"focus_pull\"\nfrom = 1.0\nto = 5.0\n"
         "duration = 1.0\n";
  std::ofstream(dir_ / "shader.lsl")
      << "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(1.0, 1.0))); }\n";
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string out;
  ASSERT_EQ(
      run(lsrender(file, "--size 64x64 -q --frames 0-2 --fps 2 -o " + (dir_ / "p%d.png").string()), &out), 0)
      << out;
  EXPECT_NE(bytes(dir_ / "p0.png"), bytes(dir_ / "p2.png"))
      << "the pull changes nothing through the lens corner";
  ASSERT_EQ(run(lsrender(file, "--size 64x64 -q --frames 0-2 --fps 2 --focus-at 32,32 -o " +
                                   (dir_ / "q%d.png").string()),
                &out),
            0)
      << out;
  EXPECT_FALSE(bytes(dir_ / "q0.png").empty());
  EXPECT_EQ(bytes(dir_ / "q0.png"), bytes(dir_ / "q2.png"));
}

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

// The crossing scene through lsrender (docs/depth.md, "Visibility that changes with the view"):
// examples/crossing's two programs on GL (llvmpipe) from cameras all round, each pixel checked
// against the cards' analytic geometry (computed here, not by the renderer). The depth-aware
// program is right from every camera; the order-based one wherever a is the nearer and wrong
// wherever b hides part of a.
class CrossingLsrender : public DepthCli {};

struct CrossingCard {
  double x, y, z, half;
};
// docs/depth.md: a, a 0.9 square at (-0.2, 0.1, -0.75); b at (0.2, -0.1, -1.25); both facing z.
constexpr CrossingCard kCardA{-0.2, 0.1, -0.75, 0.45}, kCardB{0.2, -0.1, -1.25, 0.45};

double card_hit(const CrossingCard& c, const double o[3], const double d[3]) {
  if (d[2] == 0) return INFINITY;
  const double t = (c.z - o[2]) / d[2];
  if (t <= 0) return INFINITY;
  const double x = o[0] + t * d[0], y = o[1] + t * d[1];
  return std::abs(x - c.x) <= c.half && std::abs(y - c.y) <= c.half ? t : INFINITY;
}

TEST_F(CrossingLsrender, DepthAwareIsRightFromEveryCameraOrderBasedWrongFromSome) {
  for (const char* card : {"a", "b"})
    ASSERT_EQ(run(std::string(LSFIELD_PATH) + " synth crossing-" + card +
                  " --parameterization sphere-plane --views 24x5 --size 64x64 --samples 2 -o " +
                  (dir_ / ("crossing_" + std::string(card) + ".lsf")).string() + " -q"),
              0);
  // Cameras on the capture sphere (radius 3 around (0, 0, -1)) at latitude 15, on capture
  // cameras' longitudes, looking at its centre. examples/crossing's programs read camera
  // `front`; --camera puts each of these in its place.
  const double kDeg = 3.14159265358979323846 / 180, lat = 15 * kDeg, fov = 40;
  const std::vector<int> longitudes = {0, 150, 180, 330};
  std::ofstream toml(dir_ / "crossing.toml");
  toml << "[[camera]]\nname = \"front\"\neye = [0.0, 0.0, 2.0]\ntarget = [0.0, 0.0, -1.0]\n";
  std::vector<std::array<double, 3>> eyes;
  for (int lon : longitudes) {
    const std::array<double, 3> e = {3 * std::cos(lat) * std::sin(lon * kDeg), 3 * std::sin(lat),
                                     -1 + 3 * std::cos(lat) * std::cos(lon * kDeg)};
    eyes.push_back(e);
    toml << "\n[[camera]]\nname = \"lon" << lon << "\"\neye = [" << e[0] << ", " << e[1] << ", " << e[2]
         << "]\ntarget = [0.0, 0.0, -1.0]\nfov = " << fov << "\n";
  }
  for (const char* card : {"a", "b"})
    toml << "\n[[lightfield]]\nname = \"" << card << "\"\npath = \""
         << (dir_ / ("crossing_" + std::string(card) + ".lsf")).string() << "\"\n";
  toml.close();
  const int W = 64, H = 64;
  const fs::path examples = fs::path(EXAMPLES_SOURCE_DIR) / "crossing";
  auto render = [&](const std::string& program, int lon, const std::string& backend) {
    const fs::path out = dir_ / (program + std::to_string(lon) + backend + ".exr");
    std::string log;
    EXPECT_EQ(
        run(std::string(LSRENDER_PATH) + " " + (dir_ / "crossing.toml").string() + " " +
                (examples / program).string() + " --camera lon" + std::to_string(lon) + " --size 64x64" +
                (backend.empty() ? "" : " --backend " + backend) + " -o " + out.string(),
            &log),
        0)
        << log;
    std::vector<float> px(static_cast<size_t>(W) * H * 4, 0.0f);
    auto in = OIIO::ImageInput::open(out.string());
    EXPECT_TRUE(in) << out;
    if (in) {
      EXPECT_EQ(in->spec().nchannels, 4);
      in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data());
    }
    return px;
  };
  // 0 nothing, 1 card a, 2 card b.
  auto label = [](const float* c) { return c[3] < 0.5f ? 0 : c[0] > c[2] ? 1 : 2; };
  long order_wrong_total = 0;
  for (size_t k = 0; k < longitudes.size(); ++k) {
    const int lon = longitudes[k];
    const std::vector<float> depth = render("crossing-depth.lsl", lon, "");
    const std::vector<float> order = render("crossing.lsl", lon, "");
    // The look-at camera (docs/scene-format.md): f toward the target, r = f x up, u = r x f.
    const double* e = eyes[k].data();
    double f[3] = {-e[0], -e[1], -1 - e[2]};
    const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (double& v : f) v /= fl;
    double r[3] = {-f[2], 0, f[0]};  // f x (0, 1, 0)
    const double rl = std::sqrt(r[0] * r[0] + r[2] * r[2]);
    r[0] /= rl, r[2] /= rl;
    const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    const double h = 2 * std::tan(fov / 2 * kDeg);
    // The nearer card along the ray through image point (px, py) (pixels, rows top first).
    auto truth = [&](double px, double py, bool* both = nullptr) {
      const double a = (px / W - 0.5) * h, b = (0.5 - py / H) * h;
      const double d[3] = {f[0] + a * r[0] + b * u[0], f[1] + a * r[1] + b * u[1],
                           f[2] + a * r[2] + b * u[2]};
      const double ta = card_hit(kCardA, e, d), tb = card_hit(kCardB, e, d);
      if (both) *both = std::isfinite(ta) && std::isfinite(tb);
      return std::isinf(ta) && std::isinf(tb) ? 0 : ta < tb ? 1 : 2;
    };
    long pixels = 0, overlap_b_nearer = 0, overlap_a_nearer = 0, depth_wrong = 0, order_wrong = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool both = false;
        const int want = truth(x + 0.5, y + 0.5, &both);
        // Away from both cards' edges, hidden ones too: the same card, and both or not, 1.5
        // pixels around (the views' blend of the silhouettes lies within it).
        bool interior = true;
        for (double dy : {-1.5, 1.5})
          for (double dx : {-1.5, 1.5}) {
            bool around = false;
            interior = interior && truth(x + 0.5 + dx, y + 0.5 + dy, &around) == want && around == both;
          }
        if (!interior) continue;
        ++pixels;
        if (both) ++(want == 2 ? overlap_b_nearer : overlap_a_nearer);
        const size_t i = (static_cast<size_t>(y) * W + x) * 4;
        depth_wrong += label(&depth[i]) != want;
        order_wrong += label(&order[i]) != want;
      }
    std::printf(
        "longitude %d: %ld pixels, b nearer over a at %ld, a over b at %ld; wrong: by depth %ld, by order "
        "%ld\n",
        lon, pixels, overlap_b_nearer, overlap_a_nearer, depth_wrong, order_wrong);
    EXPECT_GT(pixels, W * H / 4) << lon;
    EXPECT_EQ(depth_wrong, 0) << lon;
    // The order-based composite shows a wherever both are there: wrong exactly where b is nearer.
    EXPECT_EQ(order_wrong, overlap_b_nearer) << lon;
    order_wrong_total += order_wrong;
    if (lon == 180) {
      EXPECT_GT(overlap_b_nearer, pixels / 40);
      // The reference interpreter draws the depth-aware program the same.
      const std::vector<float> cpu = render("crossing-depth.lsl", lon, "cpu");
      long differ = 0;
      for (size_t i = 0; i < cpu.size(); i += 4) differ += label(&cpu[i]) != label(&depth[i]);
      EXPECT_LE(differ, W * H / 100);
    }
  }
  EXPECT_GT(order_wrong_total, 0);
}

// examples/all-in-focus (docs/depth.md, "All in focus"): from the middle of the camera plane of a
// 17x17 capture, every pixel's centre ray is the centre view's ray through a texel centre, so a
// sharp all-in-focus image is that view. Inside each card the example's output is near it on
// every card. The earlier program (8x8 lens samples between the views, every sample counted)
// was off by 0.030, 0.0053 and 0.031 on the near, middle and far cards: blending neighbouring
// views at one st blurs a card off the st plane by its parallax, and occluders mixed in.
TEST_F(DepthCli, AllInFocusIsTheCentreViewOnEveryCard) {
  const fs::path cards = dir_ / "cards17.lsf";
  ASSERT_EQ(run(std::string(LSFIELD_PATH) + " synth refocus --views 17x17 --size 64x64 --samples 2 -o " +
                cards.string() + " -q"),
            0);
  const fs::path example = fs::path(EXAMPLES_SOURCE_DIR) / "all-in-focus";
  std::string toml;
  {
    std::ifstream in(example / "scene.toml");
    toml.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string from = "../refocus/data/cards.lsf";
  ASSERT_NE(toml.find(from), std::string::npos);
  toml.replace(toml.find(from), from.size(), cards.string());
  std::ofstream(dir_ / "aif.toml") << toml;
  const fs::path out = dir_ / "aif.exr";
  std::string log;
  ASSERT_EQ(
      run(std::string(LSRENDER_PATH) + " " + (dir_ / "aif.toml").string() + " " +
              (example / "all-in-focus.lsl").string() + " --set views=17 --size 64x64 -o " + out.string(),
          &log),
      0)
      << log;
  std::vector<float> px(64 * 64 * 4);
  auto in = OIIO::ImageInput::open(out.string());
  ASSERT_TRUE(in);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
  const lf::LightField l = lf::load_lsf(cards);
  const int centre = l.layer_index(8, 8);
  const auto depth = l.view_depth(centre);
  double error[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (int y = 3; y < 61; ++y)
    for (int x = 3; x < 61; ++x) {
      const float z = depth[static_cast<size_t>(y) * 64 + x];
      if (!std::isfinite(z)) continue;
      // Away from the card's edges: the centre view's depth is the same 3 pixels around.
      bool inside = true;
      for (int dy = -3; dy <= 3 && inside; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          inside = inside && depth[static_cast<size_t>(y + dy) * 64 + x + dx] == z;
      if (!inside) continue;
      const int k = z < 0.8f ? 0 : z < 1.2f ? 1 : 2;  // near (0.7), middle (1.0), far (1.6)
      const lf::Rgba c = l.texel(centre, x, y);
      const float* o = &px[(static_cast<size_t>(y) * 64 + x) * 4];
      error[k] += (std::abs(o[0] - c.r) + std::abs(o[1] - c.g) + std::abs(o[2] - c.b)) / 3;
      ++count[k];
    }
  // What is left: each view's texels resampled bilinearly where it sees the point.
  const double bound[3] = {0.025, 0.003, 0.015};
  for (int k = 0; k < 3; ++k) {
    ASSERT_GT(count[k], 50) << k;
    std::printf("card %d: %d pixels, mean |difference| %.4f\n", k, count[k], error[k] / count[k]);
    EXPECT_LT(error[k] / count[k], bound[k]) << "card " << k;
  }
}
