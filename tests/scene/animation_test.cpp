// Tracks and camera paths (docs/scene-format.md, "Animation") against values computed here by
// hand: the orbit's eye on its circle at the angle the time gives, linear and smooth focus pulls,
// the circle and lawnmower in the lens plane, light-field and uniform tracks; the limits.
#include "lightshop/scene/animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "lightshop/scene/scene.h"

namespace ls = lightshop;
using ls::scene::Scene;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Parsed {
  ls::SourceManager sources;
  ls::DiagnosticList diagnostics;
  std::optional<Scene> scene;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  const std::string path = "/scenes/anim/scene.toml";
  ls::FileId id = p->sources.add(path, text);
  p->scene = ls::scene::parse_scene(p->sources, id, path, p->diagnostics);
  return p;
}

Scene at(const Scene& scene, double t) {
  Scene s = scene;
  EXPECT_FALSE(ls::scene::animate(s, t).has_value());
  return s;
}

const char* kLookAt = R"([[camera]]
name = "view"
eye = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
focus_distance = 3.0
)";

}  // namespace

TEST(Animation, OrbitKeepsTheEyeOnItsCircleAtTheAngleOfTheTime) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "orbit"
start = 1.0
duration = 4.0
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  for (double t : {0.0, 1.0, 1.5, 2.0, 3.0, 4.25, 5.0, 7.0}) {
    const Scene s = at(*p->scene, t);
    const auto& c = s.cameras[0];
    // About the camera's up (y), right-handed: from +z towards +x.
    const double angle = 2 * kPi * std::clamp((t - 1.0) / 4.0, 0.0, 1.0);
    EXPECT_NEAR(c.eye[0], 3 * std::sin(angle), 1e-12) << t;
    EXPECT_NEAR(c.eye[1], 0.0, 1e-12) << t;
    EXPECT_NEAR(c.eye[2], 3 * std::cos(angle), 1e-12) << t;
    EXPECT_NEAR(std::hypot(c.eye[0], c.eye[2]), 3.0, 1e-12);
    EXPECT_NEAR(c.target[0], 0.0, 1e-12);  // it keeps looking at the centre
    EXPECT_EQ(c.focus_distance, 3.0);      // what the path does not drive stays
  }
}

TEST(Animation, FocusPullIsLinearOrSmoothstep) {
  for (const char* interpolation : {"linear", "smooth"}) {
    auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "focus_pull"
start = 1.0
duration = 2.0
from = 1.0
to = 5.0
interpolation = ")" +
                   interpolation + "\"\n");
    ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
    const bool smooth = std::string(interpolation) == "smooth";
    for (double t : {0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 9.0}) {
      double u = std::clamp((t - 1.0) / 2.0, 0.0, 1.0);
      if (smooth) u = u * u * (3 - 2 * u);
      EXPECT_NEAR(*at(*p->scene, t).cameras[0].focus_distance, 1.0 + 4.0 * u, 1e-12)
          << interpolation << " " << t;
    }
    // By hand: a quarter of the way, smoothstep gives 0.15625.
    EXPECT_NEAR(*at(*p->scene, 1.5).cameras[0].focus_distance, smooth ? 1.625 : 2.0, 1e-12);
  }
}

TEST(Animation, FocusPullDefaultsToSmoothAndFromTheCamerasFocus) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "focus_pull"
duration = 2.0
to = 1.0
)");
  ASSERT_TRUE(p->scene);
  EXPECT_NEAR(*at(*p->scene, 0.5).cameras[0].focus_distance, 3.0 - 2.0 * 0.15625, 1e-12);
}

TEST(Animation, KeyframesInterpolateVectorsAndHoldBeyondTheEnds) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
attribute = "eye"
keys = [{time = 0.5, value = [0.0, 0.0, 3.0]}, {time = 1.5, value = [1.0, 2.0, 3.0]}, {time = 3.5, value = [1.0, 0.0, 5.0]}]
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  auto eye = [&](double t) { return at(*p->scene, t).cameras[0].eye; };
  EXPECT_EQ(eye(0.0), (ls::scene::Vec3{0, 0, 3}));
  EXPECT_NEAR(eye(1.0)[0], 0.5, 1e-12);
  EXPECT_NEAR(eye(1.0)[1], 1.0, 1e-12);
  EXPECT_NEAR(eye(2.0)[1], 1.5, 1e-12);
  EXPECT_NEAR(eye(2.0)[2], 3.5, 1e-12);
  EXPECT_EQ(eye(10.0), (ls::scene::Vec3{1, 0, 5}));
}

TEST(Animation, CircleAndLawnmowerMoveTheLensInItsPlane) {
  auto p = parse(std::string(kLookAt) + R"(
[[camera]]
name = "plane"
position = [0.0, 0.0, 0.0]
lower_left = [-1.0, -1.0, -1.0]
right = [2.0, 0.0, 0.0]
up = [0.0, 2.0, 0.0]

[[track]]
camera = "view"
path = "circle"
radius = 0.5
duration = 4.0

[[track]]
camera = "plane"
path = "lawnmower"
width = 0.4
height = 0.2
rows = 3
duration = 1.4
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  // Circle: the eye (and the target with it) at radius 0.5 in the camera's right/up plane.
  const Scene s = at(*p->scene, 1.0);  // a quarter turn: straight up
  EXPECT_NEAR(s.cameras[0].eye[0], 0.0, 1e-12);
  EXPECT_NEAR(s.cameras[0].eye[1], 0.5, 1e-12);
  EXPECT_NEAR(s.cameras[0].target[1], 0.5, 1e-12);
  EXPECT_NEAR(at(*p->scene, 0.0).cameras[0].eye[0], 0.5, 1e-12);
  // Lawnmower of 3 rows 0.4 wide, 0.1 apart: 1.4 long, at 1 per second.
  auto position = [&](double t) { return at(*p->scene, t).cameras[1].position; };
  EXPECT_NEAR(position(0.0)[0], -0.2, 1e-12);
  EXPECT_NEAR(position(0.0)[1], -0.1, 1e-12);
  EXPECT_NEAR(position(0.2)[0], 0.0, 1e-12);   // half way along the first row
  EXPECT_NEAR(position(0.45)[0], 0.2, 1e-12);  // half way up to the second row
  EXPECT_NEAR(position(0.45)[1], -0.05, 1e-12);
  EXPECT_NEAR(position(0.7)[0], 0.0, 1e-12);  // the second row, right to left
  EXPECT_NEAR(position(0.7)[1], 0.0, 1e-12);
  EXPECT_NEAR(position(1.4)[0], 0.2, 1e-12);  // the end of the third row, left to right
  EXPECT_NEAR(position(1.4)[1], 0.1, 1e-12);
  // The image plane moves with the lens: the view direction is kept.
  EXPECT_NEAR(at(*p->scene, 0.7).cameras[1].lower_left[1], -1.0, 1e-12);
}

TEST(Animation, DollyMovesAlongTheViewDirection) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "dolly"
distance = 1.5
duration = 3.0
)");
  ASSERT_TRUE(p->scene);
  EXPECT_NEAR(at(*p->scene, 1.0).cameras[0].eye[2], 2.5, 1e-12);
  EXPECT_NEAR(at(*p->scene, 3.0).cameras[0].eye[2], 1.5, 1e-12);
}

TEST(Animation, LightFieldAndUniformTracks) {
  auto p = parse(R"([[lightfield]]
name = "lf"
path = "lf.lsf"
translate = [0.0, 0.0, -2.0]
scale = 2.0

[uniforms]
gain = 1.0

[[track]]
lightfield = "lf"
attribute = "rotate"
keys = [{time = 0, value = [0.0, 0.0, 0.0]}, {time = 1, value = [0.0, 90.0, 0.0]}]

[[track]]
uniform = "gain"
keys = [{time = 0, value = 1.0}, {time = 2, value = 3.0}]

[[track]]
uniform = "tint"
keys = [{time = 0, value = [1.0, 0.0, 0.0]}, {time = 2, value = [0.0, 0.0, 1.0]}]
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  const Scene s = at(*p->scene, 0.5);
  // T · Ry(45°) · S(2): the first column is 2·(cos 45°, 0, −sin 45°); the translation stays.
  const auto& m = s.lightfields[0].transform;
  EXPECT_NEAR(m[0], 2 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(m[8], -2 * std::sin(kPi / 4), 1e-12);
  EXPECT_NEAR(m[11], -2.0, 1e-12);
  EXPECT_NEAR(s.find_uniform("gain")->values[0], 1.5, 1e-12);
  // A uniform only a track sets is in the scene's values, from its first keyframe on.
  ASSERT_NE(p->scene->find_uniform("tint"), nullptr);
  EXPECT_NEAR(s.find_uniform("tint")->values[0], 0.75, 1e-12);
  EXPECT_NEAR(s.find_uniform("tint")->values[2], 0.25, 1e-12);
}

TEST(Animation, EvaluationDependsOnTheTimeAlone) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "orbit"
duration = 2.0

[[track]]
camera = "view"
attribute = "aperture"
keys = [{time = 0, value = 0.0}, {time = 2, value = 0.2}]
)");
  ASSERT_TRUE(p->scene);
  Scene s = *p->scene;
  for (double t : {1.7, 0.3, 1.1}) ASSERT_FALSE(ls::scene::animate(s, t));
  ASSERT_FALSE(ls::scene::animate(s, 0.5));
  const Scene fresh = at(*p->scene, 0.5);
  EXPECT_EQ(s.cameras[0].eye, fresh.cameras[0].eye);
  EXPECT_EQ(s.cameras[0].aperture, fresh.cameras[0].aperture);
  EXPECT_DOUBLE_EQ(ls::scene::animation_end(*p->scene), 2.0);
}

TEST(Animation, ACameraMadeImpossibleBetweenKeysIsReportedAtThatTime) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
attribute = "eye"
keys = [{time = 0, value = [0.0, 0.0, 3.0]}, {time = 1, value = [0.0, 0.0, -3.0]}]
)");
  ASSERT_TRUE(p->scene);
  Scene s = *p->scene;
  auto problem = ls::scene::animate(s, 0.5);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->code, "S0017");
  EXPECT_NE(problem->message.find("at time 0.5 s"), std::string::npos) << problem->message;
}

TEST(Animation, TheTimeMustBeFinite) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "dolly"
distance = 1.0
duration = 1.0
)");
  ASSERT_TRUE(p->scene);
  Scene s = *p->scene;
  for (double t : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    auto problem = ls::scene::animate(s, t);
    ASSERT_TRUE(problem) << t;
    EXPECT_EQ(problem->code, "S0016");
  }
  EXPECT_EQ(s.cameras[0].eye, p->scene->cameras[0].eye);  // nothing moved
}

TEST(Animation, PinningAnAttributeDropsTheTracksThatDriveIt) {
  auto p = parse(std::string(kLookAt) + R"(
[[track]]
camera = "view"
path = "focus_pull"
duration = 2.0
to = 1.0

[[track]]
camera = "view"
path = "orbit"
duration = 2.0
)");
  ASSERT_TRUE(p->scene);
  Scene s = *p->scene;
  ls::scene::pin_camera_attribute(s, 0, "focus_distance");
  ASSERT_EQ(s.tracks.size(), 1u);
  ls::scene::pin_camera_attribute(s, 0, "target");  // the orbit drives the target too
  EXPECT_TRUE(s.tracks.empty());
}

TEST(Animation, TooManyKeyframesAreRefusedBeforeTheyAreRead) {
  std::string keys;
  for (size_t i = 0; i <= ls::scene::kMaxKeyframes; ++i)
    keys += (i ? ", " : "") + std::string("{time = ") + std::to_string(i) + ", value = 1.0}";
  auto p = parse("[uniforms]\ngain = 1.0\n\n[[track]]\nuniform = \"gain\"\nkeys = [" + keys + "]\n");
  ASSERT_FALSE(p->scene);
  ASSERT_EQ(p->diagnostics.all().size(), 1u);
  EXPECT_EQ(p->diagnostics.all()[0].code, "S0012");
  EXPECT_NE(p->diagnostics.all()[0].message.find("4097"), std::string::npos);
  const auto lc =
      p->sources.file(p->diagnostics.all()[0].span.file).position(p->diagnostics.all()[0].span.begin);
  EXPECT_EQ(lc.line, 6u);
  EXPECT_EQ(lc.column, 8u);
}

TEST(Animation, AHostsTrackIsCheckedAsAFilesIs) {
  auto p = parse(kLookAt);
  ASSERT_TRUE(p->scene);
  Scene s = *p->scene;
  ls::scene::TrackSpec spec;
  spec.camera = "view";
  spec.attribute = "aperture";
  spec.keys = {{0.0, {0.1}, {}, {}, {}}, {0.0, {0.2}, {}, {}, {}}};
  auto problem = ls::scene::add_track(s, spec);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->code, "S0014");
  spec.keys[1].time = 1.0;
  spec.keys[1].value = {-0.2};
  problem = ls::scene::add_track(s, spec);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->code, "S0015");
  spec.keys[1].value = {0.2};
  EXPECT_FALSE(ls::scene::add_track(s, spec));
  EXPECT_NEAR(at(s, 0.5).cameras[0].aperture, 0.15, 1e-12);
}

TEST(Animation, TracksAndTheirLightFieldsPartsSurviveTheSceneWriter) {
  auto p = parse(std::string(kLookAt) + R"(
[[lightfield]]
name = "lf"
path = "lf.lsf"
translate = [0.5, 0.0, -2.0]
rotate = [180.0, 0.0, 1.0, 0.0]
scale = [1.0, 2.0, 1.0]

[[track]]
lightfield = "lf"
attribute = "translate"
interpolation = "smooth"
keys = [{time = 0, value = [0.0, 0.0, -2.0]}, {time = 2, value = [1.0, 0.0, -2.0]}]

[[track]]
camera = "view"
path = "orbit"
duration = 2.0
turns = 0.5
axis = [0.0, 1.0, 0.0]
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  const std::string text = ls::scene::to_toml(*p->scene, "/scenes/anim");
  auto again = parse(text);
  ASSERT_TRUE(again->scene) << text << ls::render_human(again->diagnostics.all(), again->sources);
  ASSERT_EQ(again->scene->tracks.size(), 2u) << text;
  for (double t : {0.0, 0.7, 2.0}) {
    const Scene a = at(*p->scene, t), b = at(*again->scene, t);
    for (int i = 0; i < 16; ++i)
      EXPECT_NEAR(a.lightfields[0].transform[i], b.lightfields[0].transform[i], 1e-12) << text;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.cameras[0].eye[i], b.cameras[0].eye[i], 1e-12);
  }
}
