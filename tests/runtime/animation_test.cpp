// Scene tracks rendered by lsrender (docs/animation.md): frame N at --time + N/--fps; a focus pull
// whose frames match stills of the same focus (--set of the value at that frame's time, and the
// scene's own near and far cameras at its ends) and move the sharp plane from near to far; an
// orbit whose rendered lens centre is on its circle at the angle of the time; bad tracks and an
// impossible camera at a time reported at their place.
#include <cmath>

#include "cli_test_support.h"

using namespace lsrender_cli_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Picture {
  int width = 0, height = 0;
  std::vector<float> pixels;  // RGBA
};

Picture picture(const fs::path& path) {
  Picture p;
  p.pixels = read_image(path, p.width, p.height);
  return p;
}

double mean_difference(const Picture& a, const Picture& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1e9;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / a.pixels.size();
}

double max_difference(const Picture& a, const Picture& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1e9;
  double worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
  return worst;
}

// examples/refocus with its middle camera's focus pulled from the near card (0.7) to the far
// one (1.6) over 2 s, linearly: frame N of --fps 2 is at N/2 s, focus 0.7 + 0.225·N.
const char* kPull = R"(
[[track]]
camera = "middle"
path = "focus_pull"
from = 0.7
to = 1.6
duration = 2.0
interpolation = "linear"
)";

}  // namespace

TEST(Animation, FocusPullFramesAreTheStillsOfTheirFocus) {
  const fs::path refocus = kExamples / "refocus";
  ASSERT_TRUE(fs::exists(refocus / "data" / "cards.lsf")) << "the examples fixture did not run";
  const fs::path dir = temp_dir("pull");
  std::string scene = read_text(refocus / "scene.toml") + kPull;
  const std::string relative = "path = \"data/cards.lsf\"";
  ASSERT_NE(scene.find(relative), std::string::npos);
  scene.replace(scene.find(relative), relative.size(),
                "path = \"" + (refocus / "data" / "cards.lsf").string() + "\"");
  write(dir / "pull.toml", scene);
  const std::string base = kLsrender + " " + (dir / "pull.toml").string() + " " +
                           (refocus / "refocus.lsl").string() + " --size 48x48 -q";
  std::string out;
  ASSERT_EQ(run(base + " --frames 0-4 --fps 2 -o " + (dir / "f%d.png").string(), &out), 0) << out;
  std::vector<Picture> frames;
  for (int n = 0; n <= 4; ++n) frames.push_back(picture(dir / ("f" + std::to_string(n) + ".png")));

  // Each frame is the still of its focus: --set pins the attribute, so the track no longer applies.
  for (int n = 0; n <= 4; ++n) {
    char focus[32];
    std::snprintf(focus, sizeof focus, "%.6g", 0.7 + 0.225 * n);
    const fs::path still = dir / ("still" + std::to_string(n) + ".png");
    ASSERT_EQ(run(base + " --set middle.focal_distance=" + focus + " -o " + still.string(), &out), 0) << out;
    EXPECT_LE(max_difference(frames[size_t(n)], picture(still)), 1.5 / 255)
        << "frame " << n << " focus " << focus;
  }
  // The ends are the scene's own near and far cameras, which no track drives.
  ASSERT_EQ(run(base + " --camera near -o " + (dir / "near.png").string(), &out), 0) << out;
  ASSERT_EQ(run(base + " --camera far -o " + (dir / "far.png").string(), &out), 0) << out;
  const Picture near = picture(dir / "near.png"), far = picture(dir / "far.png");
  EXPECT_LE(max_difference(frames[0], near), 1.5 / 255);
  EXPECT_LE(max_difference(frames[4], far), 1.5 / 255);
  // The sharp plane moves from near to far: each frame further from the near still, nearer the far.
  for (int n = 1; n <= 4; ++n) {
    EXPECT_GT(mean_difference(frames[size_t(n)], near), mean_difference(frames[size_t(n - 1)], near)) << n;
    EXPECT_LT(mean_difference(frames[size_t(n)], far), mean_difference(frames[size_t(n - 1)], far)) << n;
  }
  // A single image is the scene at --time: 0.5 s is frame 1.
  ASSERT_EQ(run(base + " --time 0.5 -o " + (dir / "t.png").string(), &out), 0) << out;
  EXPECT_LE(max_difference(picture(dir / "t.png"), frames[1]), 1.5 / 255);
  fs::remove_all(dir);
}

TEST(Animation, OrbitRendersTheLensCentreOnItsCircle) {
  const fs::path dir = temp_dir("orbit");
  write(dir / "scene.toml", R"([[camera]]
name = "view"
eye = [0.0, 0.0, 2.0]
target = [0.0, 0.0, 0.0]

[[track]]
camera = "view"
path = "orbit"
duration = 4.0
)");
  // The ray's origin as the colour, linear in a 32-bit float EXR: the lens centre of the pinhole.
  write(dir / "pos.lsl", R"(LtColor main(LtVec2 currentPixel)
{
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0, 0));
  return LtVec4(ray.pos.x / 4 + 0.5, ray.pos.y / 4 + 0.5, ray.pos.z / 4 + 0.5, 1);
}
)");
  std::string out;
  ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "pos.lsl").string() +
                    " --size 8x8 -q --depth float --frames 0-8 --fps 2 -o " + (dir / "o%d.exr").string(),
                &out),
            0)
      << out;
  for (int n = 0; n <= 8; ++n) {
    const Picture p = picture(dir / ("o" + std::to_string(n) + ".exr"));
    ASSERT_EQ(p.pixels.size(), 8u * 8 * 4);
    const double angle = 2 * kPi * std::min(1.0, n / 2.0 / 4.0);  // a turn in 4 s
    const double x = (p.pixels[0] - 0.5) * 4, y = (p.pixels[1] - 0.5) * 4, z = (p.pixels[2] - 0.5) * 4;
    EXPECT_NEAR(x, 2 * std::sin(angle), 1e-5) << n;
    EXPECT_NEAR(y, 0.0, 1e-5) << n;
    EXPECT_NEAR(z, 2 * std::cos(angle), 1e-5) << n;
  }
  fs::remove_all(dir);
}

TEST(Animation, BadTracksAndImpossibleTimesAreReportedAtTheirPlace) {
  const fs::path dir = temp_dir("bad");
  write(dir / "pos.lsl",
        "LtColor main(LtVec2 p) { LtRay r = LiGetRay(0, p, LtVec2(0, 0)); return LtVec4(r.dir.x, 0, 0, 1); "
        "}\n");
  write(dir / "unsorted.toml", R"([[camera]]
eye = [0.0, 0.0, 2.0]

[[track]]
camera = 0
attribute = "fov"
keys = [{time = 1, value = 40.0}, {time = 1, value = 30.0}]
)");
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " " + (dir / "unsorted.toml").string() + " " + (dir / "pos.lsl").string() +
                           " -o " + (dir / "x.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find("unsorted.toml:7:43: error[S0014]: two keyframes at time 1"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));

  write(dir / "through.toml", R"([[camera]]
eye = [0.0, 0.0, 2.0]

[[track]]
camera = 0
attribute = "eye"
keys = [{time = 0, value = [0.0, 0.0, 2.0]}, {time = 1, value = [0.0, 0.0, -2.0]}]
)");
  const std::string through =
      kLsrender + " " + (dir / "through.toml").string() + " " + (dir / "pos.lsl").string() + " --size 4x4 ";
  EXPECT_EQ(run_stderr(through + "--time 0.25 -o " + (dir / "ok.png").string(), &err), 0) << err;
  EXPECT_EQ(run_stderr(through + "--time 0.5 -o " + (dir / "y.png").string(), &err), 1);
  EXPECT_NE(err.find("through.toml:4:1: error[S0017]: at time 0.5 s, the tracks make camera `0` impossible"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "y.png"));
  // A sequence stops at that frame with the same error; frames before it are written.
  EXPECT_EQ(run_stderr(through + "-q --frames 0-3 --fps 4 -o " + (dir / "s%d.png").string(), &err), 1);
  EXPECT_TRUE(fs::exists(dir / "s1.png"));
  EXPECT_FALSE(fs::exists(dir / "s2.png"));
  EXPECT_NE(err.find("error[S0017]"), std::string::npos) << err;
  fs::remove_all(dir);
}
