// The paper's C calls (lightshop.h): every camera and light-field attribute takes effect at the next
// LiDraw whenever it is set — before the first draw, between draws, and across a later LiProgram.
// Each image is judged against the CPU sampler of the light-field library for a scene the test
// builds itself (the attribute's documented meaning), never against an earlier image.
#include <EGL/egl.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "harness.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/runtime/lightshop.h"

namespace lightshop::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// What the test believes the scene is: the camera and the one light field's attributes.
struct Model {
  scene::Camera camera;
  scene::Mat4 transform = scene::identity();
  lf::Sampling sampling = lf::Sampling::quadralinear;
  lf::Wrap wrap = lf::Wrap::border;
};

// The CPU image of `m` over the output rectangle (ox, oy, w, h) of the target, bottom-up rows.
std::vector<float> expected(const Model& m, const lf::LightField& l, int w, int h) {
  scene::CameraFrame f = scene::camera_frame(m.camera, static_cast<double>(w) / h);
  scene::Mat4 to_local = *scene::inverse(m.transform);
  std::vector<float> out(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc[4] = {0, 0, 0, 0};
      for (double a : {-0.5, 0.5})
        for (double b : {-0.5, 0.5}) {
          lf::Ray ray = camera_ray(f, x + 0.5, y + 0.5, w, h, a, b);
          scene::Vec3 p = scene::transform_point(to_local, {ray.pos.x, ray.pos.y, ray.pos.z});
          scene::Vec3 d = scene::transform_direction(to_local, {ray.dir.x, ray.dir.y, ray.dir.z});
          lf::Rgba s = lf::sample(l, to_lf(p, d), m.sampling, m.wrap);
          acc[0] += s.r / 4, acc[1] += s.g / 4, acc[2] += s.b / 4, acc[3] += s.a / 4;
        }
      for (int k = 0; k < 4; ++k) out[(static_cast<size_t>(y) * w + x) * 4 + k] = static_cast<float>(acc[k]);
    }
  return out;
}

double max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(static_cast<double>(a[i]) - b[i]));
  return worst;
}

scene::Mat4 translation(double x, double y, double z) {
  scene::Mat4 m = scene::identity();
  m[3] = x, m[7] = y, m[11] = z;
  return m;
}

// Rodrigues' rotation of `degrees` about the unit axis (x, y, z), row-major.
scene::Mat4 rotation(double degrees, double x, double y, double z) {
  const double a = degrees * kPi / 180, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {t * x * x + c,
          t * x * y - s * z,
          t * x * z + s * y,
          0,
          t * x * y + s * z,
          t * y * y + c,
          t * y * z - s * x,
          0,
          t * x * z - s * y,
          t * y * z + s * x,
          t * z * z + c,
          0,
          0,
          0,
          0,
          1};
}

scene::Mat4 scaling(double x, double y, double z) {
  scene::Mat4 m = scene::identity();
  m[0] = x, m[5] = y, m[10] = z;
  return m;
}

int set_cam(const char* name, std::vector<float> v) {
  return LiAttributeCam(0, name, v.data(), static_cast<int>(v.size()));
}
int set_lf(const char* name, std::vector<float> v) {
  return LiAttributeLF(0, name, v.data(), static_cast<int>(v.size()));
}

// The two base cameras: look-at and image-plane, both with a lens.
void look_at_base(Model& m) {
  m.camera = scene::Camera{};
  m.camera.form = scene::Camera::Form::LookAt;
  m.camera.eye = {0.2, 0.1, 1.0};
  m.camera.target = {0.0, 0.0, -1.0};
  m.camera.fov_degrees = 60;
  m.camera.aperture = 0.3;
  ASSERT_EQ(set_cam("eye", {0.2f, 0.1f, 1.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("target", {0.0f, 0.0f, -1.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("fov", {60.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("aperture", {0.3f}), 0) << LiGetError();
}

void image_plane_base(Model& m) {
  m.camera = scene::Camera{};
  m.camera.position = {0.1, 0.0, 1.0};
  m.camera.lower_left = {-1.0, -1.0, -1.0};
  m.camera.right = {2.0, 0.0, 0.0};
  m.camera.up = {0.0, 2.0, 0.0};
  m.camera.lens_width = 0.2;
  m.camera.lens_height = 0.2;
  ASSERT_EQ(set_cam("position", {0.1f, 0.0f, 1.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("lower_left", {-1.0f, -1.0f, -1.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("right", {2.0f, 0.0f, 0.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("up", {0.0f, 2.0f, 0.0f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("lens_width", {0.2f}), 0) << LiGetError();
  ASSERT_EQ(set_cam("lens_height", {0.2f}), 0) << LiGetError();
}

// A column-major inverse view-projection for a camera at `eye` looking down −z with a vertical
// field of view of 90° and aspect `aspect` (perspective with near plane n, far f): its near-plane
// corners are eye + (±n·aspect, ±n, −n).
std::vector<float> inverse_view_projection(scene::Vec3 eye, double aspect, double n, double f) {
  // P⁻¹ of the GL perspective matrix (tan(fov/2) = 1), then the view's inverse (a translation).
  scene::Mat4 p_inv = {aspect,
                       0,
                       0,
                       0,  //
                       0,
                       1,
                       0,
                       0,  //
                       0,
                       0,
                       0,
                       -1,  //
                       0,
                       0,
                       -(f - n) / (2 * f * n),
                       (f + n) / (2 * f * n)};
  scene::Mat4 m = scene::multiply(translation(eye[0], eye[1], eye[2]), p_inv);
  std::vector<float> column_major(16);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) column_major[col * 4 + row] = static_cast<float>(m[row * 4 + col]);
  return column_major;
}

struct Case {
  const char* attribute;
  std::function<void(Model&)> base;     // sets the base scene through the API and in the model
  std::function<void(Model&)> change;   // one change of the attribute, through the API and in the model
  std::function<void(Model&)> restore;  // back to the base value (absolute attributes)
};

std::vector<Case> cases() {
  auto cam3 = [](const char* name, scene::Vec3 scene::Camera::*field, scene::Vec3 value) {
    return [=](Model& m) {
      ASSERT_EQ(set_cam(name, {float(value[0]), float(value[1]), float(value[2])}), 0) << LiGetError();
      m.camera.*field = value;
    };
  };
  auto cam1 = [](const char* name, double scene::Camera::*field, double value) {
    return [=](Model& m) {
      ASSERT_EQ(set_cam(name, {float(value)}), 0) << LiGetError();
      m.camera.*field = value;
    };
  };
  auto cam_opt = [](const char* name, std::optional<double> scene::Camera::*field, double value) {
    return [=](Model& m) {
      ASSERT_EQ(set_cam(name, {float(value)}), 0) << LiGetError();
      m.camera.*field = value;
    };
  };
  auto lf_transform = [](scene::Mat4 t) {  // `transform`: replaces
    return [=](Model& m) {
      std::vector<float> v(t.begin(), t.end());
      ASSERT_EQ(set_lf("transform", v), 0) << LiGetError();
      m.transform = t;
    };
  };
  auto identity = lf_transform(scene::identity());
  using C = scene::Camera;
  std::vector<Case> all = {
      // Look-at cameras.
      {"eye", look_at_base, cam3("eye", &C::eye, {-0.15, 0.05, 1.1}), cam3("eye", &C::eye, {0.2, 0.1, 1.0})},
      {"target", look_at_base, cam3("target", &C::target, {0.15, -0.1, -1.0}),
       cam3("target", &C::target, {0, 0, -1})},
      {"up (look-at)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_cam("up", {0.3f, 1.0f, 0.0f}), 0) << LiGetError();
         m.camera.up_direction = {0.3f, 1.0f, 0.0f};
       },
       [](Model& m) {
         ASSERT_EQ(set_cam("up", {0.0f, 1.0f, 0.0f}), 0) << LiGetError();
         m.camera.up_direction = {0, 1, 0};
       }},
      {"fov", look_at_base, cam1("fov", &C::fov_degrees, 42), cam1("fov", &C::fov_degrees, 60)},
      {"aperture", look_at_base, cam1("aperture", &C::aperture, 0.7), cam1("aperture", &C::aperture, 0.3)},
      {"focus_distance", look_at_base, cam_opt("focus_distance", &C::focus_distance, 1.5),
       cam_opt("focus_distance", &C::focus_distance, std::hypot(0.2, 0.1, 2.0))},
      // Image-plane cameras.
      {"position", image_plane_base, cam3("position", &C::position, {-0.2, 0.1, 1.2}),
       cam3("position", &C::position, {0.1, 0.0, 1.0})},
      {"lower_left", image_plane_base, cam3("lower_left", &C::lower_left, {-0.8, -1.1, -1.0}),
       cam3("lower_left", &C::lower_left, {-1, -1, -1})},
      {"right", image_plane_base, cam3("right", &C::right, {1.6, 0.2, 0.0}),
       cam3("right", &C::right, {2, 0, 0})},
      {"up (image plane)", image_plane_base, cam3("up", &C::up, {0.0, 1.5, 0.1}),
       cam3("up", &C::up, {0, 2, 0})},
      {"lens_width", image_plane_base, cam1("lens_width", &C::lens_width, 1.2),
       cam1("lens_width", &C::lens_width, 0.2)},
      {"lens_height", image_plane_base, cam1("lens_height", &C::lens_height, 1.2),
       cam1("lens_height", &C::lens_height, 0.2)},
      {"focal_distance", image_plane_base, cam_opt("focal_distance", &C::focal_distance, 1.4),
       cam_opt("focal_distance", &C::focal_distance, 2.0)},
      {"inverse_view_projection", image_plane_base,
       [](Model& m) {
         const double aspect = double(HostTarget::W) / HostTarget::H, n = 0.5;
         ASSERT_EQ(
             set_cam("inverse_view_projection", inverse_view_projection({0.1, 0.0, 1.0}, aspect, n, 10)), 0)
             << LiGetError();
         m.camera.lower_left = {0.1 - n * aspect, -n, 1.0 - n};
         m.camera.right = {2 * n * aspect, 0, 0};
         m.camera.up = {0, 2 * n, 0};
       },
       [](Model& m) {
         ASSERT_EQ(set_cam("lower_left", {-1.0f, -1.0f, -1.0f}), 0) << LiGetError();
         ASSERT_EQ(set_cam("right", {2.0f, 0.0f, 0.0f}), 0) << LiGetError();
         ASSERT_EQ(set_cam("up", {0.0f, 2.0f, 0.0f}), 0) << LiGetError();
         m.camera.lower_left = {-1, -1, -1};
         m.camera.right = {2, 0, 0};
         m.camera.up = {0, 2, 0};
       }},
      // Light fields. The base transform is the identity, which the runtime specialises for.
      {"transform", look_at_base,
       lf_transform(scene::multiply(translation(0.1, -0.05, -0.2), rotation(10, 0, 0, 1))), identity},
      {"translate", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("translate", {0.15f, -0.05f, 0.2f}), 0) << LiGetError();
         m.transform = scene::multiply(translation(0.15f, -0.05f, 0.2f), m.transform);
       },
       identity},
      {"rotate (Euler)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("rotate", {0.0f, 8.0f, 12.0f}), 0) << LiGetError();
         // R = Rz · Ry · Rx (docs/scene-format.md).
         m.transform =
             scene::multiply(scene::multiply(rotation(12, 0, 0, 1), rotation(8, 0, 1, 0)), m.transform);
       },
       identity},
      {"rotate (angle, axis)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("rotate", {15.0f, 0.0f, 0.0f, 2.0f}), 0) << LiGetError();
         m.transform = scene::multiply(rotation(15, 0, 0, 1), m.transform);
       },
       identity},
      {"scale (uniform)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("scale", {1.3f}), 0) << LiGetError();
         m.transform = scene::multiply(scaling(1.3f, 1.3f, 1.3f), m.transform);
       },
       identity},
      {"scale (per axis)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("scale", {1.4f, 0.8f, 1.0f}), 0) << LiGetError();
         m.transform = scene::multiply(scaling(1.4f, 0.8f, 1.0f), m.transform);
       },
       identity},
      {"sampling", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("sampling", {0.0f}), 0) << LiGetError();
         m.sampling = lf::Sampling::nearest;
       },
       [](Model& m) {
         ASSERT_EQ(set_lf("sampling", {1.0f}), 0) << LiGetError();
         m.sampling = lf::Sampling::quadralinear;
       }},
      {"wrap (clamp)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("wrap", {1.0f}), 0) << LiGetError();
         m.wrap = lf::Wrap::clamp;
       },
       [](Model& m) {
         ASSERT_EQ(set_lf("wrap", {0.0f}), 0) << LiGetError();
         m.wrap = lf::Wrap::border;
       }},
      {"wrap (repeat)", look_at_base,
       [](Model& m) {
         ASSERT_EQ(set_lf("wrap", {2.0f}), 0) << LiGetError();
         m.wrap = lf::Wrap::repeat;
       },
       [](Model& m) {
         ASSERT_EQ(set_lf("wrap", {0.0f}), 0) << LiGetError();
         m.wrap = lf::Wrap::border;
       }},
  };
  return all;
}

struct CApiFixture {
  static void SetUpTestSuite() {
    dir = std::filesystem::temp_directory_path() / ("lightshop-capi-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    field = pattern_lightfield(4, 4, 24, 24);
    lf::save(field, dir / "lf.lsf");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }
  static inline std::filesystem::path dir;
  static inline lf::LightField field;
};

struct CApi : CApiFixture, ::testing::Test {
  static void SetUpTestSuite() { CApiFixture::SetUpTestSuite(); }
  static void TearDownTestSuite() { CApiFixture::TearDownTestSuite(); }
};

// One test per attribute (the parameter indexes cases()).
struct CApiAttribute : CApiFixture, ::testing::TestWithParam<size_t> {
  static void SetUpTestSuite() { CApiFixture::SetUpTestSuite(); }
  static void TearDownTestSuite() { CApiFixture::TearDownTestSuite(); }
};

// Draw, change the attribute, draw; load the program again, draw; set it back before a LiProgram,
// draw; change it again, draw. Every image must be the CPU image of what was set last.
TEST_P(CApiAttribute, TakesEffectAtTheNextDrawWheneverItIsSet) {
  rt::Context& host = context();
  HostTarget target(host.gl());
  const int W = HostTarget::W, H = HostTarget::H;
  {
    const Case c = cases()[GetParam()];
    ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
    ASSERT_EQ(LiCamera(), 0);
    ASSERT_EQ(LiLightField((dir / "lf.lsf").c_str()), 0);
    Model m;
    c.base(m);
    ASSERT_EQ(LiProgram(kLensProgram), 0) << LiGetError();
    const std::vector<float> base = expected(m, field, W, H);

    auto draw_and_check = [&](const char* when) {
      target.clear();
      ASSERT_EQ(LiDraw(0, 0, W, H, 0.0f), 0) << LiGetError();
      EXPECT_LT(max_difference(target.read(), expected(m, field, W, H)), 0.02) << when;
    };
    draw_and_check("first draw");
    c.change(m);
    // The change must be visible at all, or the test could not fail.
    ASSERT_GT(max_difference(expected(m, field, W, H), base), 0.05)
        << "the change does not show in the image";
    draw_and_check("after a change between draws");
    ASSERT_EQ(LiProgram(kLensProgram), 0) << LiGetError();
    draw_and_check("after LiProgram again");
    c.restore(m);
    ASSERT_EQ(LiProgram(kLensProgram), 0) << LiGetError();
    draw_and_check("set back, then LiProgram");
    c.change(m);
    draw_and_check("changed again");
    LiShutdown();
  }
}

INSTANTIATE_TEST_SUITE_P(Attributes, CApiAttribute, ::testing::Range<size_t>(0, cases().size()),
                         [](const ::testing::TestParamInfo<size_t>& param) {
                           std::string name;
                           for (char ch : std::string(cases()[param.param].attribute))
                             if (std::isalnum(static_cast<unsigned char>(ch)))
                               name += ch;
                             else if (!name.empty() && name.back() != '_')
                               name += '_';
                           while (!name.empty() && name.back() == '_') name.pop_back();
                           return name;
                         });

// The viewport may start anywhere in the window: the program sees it as its whole output, and the
// rectangle counts from its lower-left corner.
// LiSetFrame gives the program its frame index and count (LiFrameIndex(), LiFrameCount()), and
// refuses counts outside 1 to 4096 with R0107, as lsrender --accumulate and Python do.
TEST_F(CApi, TheFrameIndexAndCountReachTheProgram) {
  rt::Context& host = context();
  HostTarget target(host.gl());
  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  ASSERT_EQ(LiCamera(), 0);
  ASSERT_EQ(LiProgram("LtColor main(LtVec2 p) { return LtVec4(LtFloat(LiFrameIndex()) / 8.0, "
                      "LtFloat(LiFrameCount()) / 8.0, 0, 1); }"),
            0)
      << LiGetError();
  auto centre = [&] {
    std::vector<float> px = target.read();
    const size_t at = (static_cast<size_t>(HostTarget::H / 2) * HostTarget::W + HostTarget::W / 2) * 4;
    return std::array<float, 2>{px[at], px[at + 1]};
  };
  target.clear();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  EXPECT_EQ(centre(), (std::array<float, 2>{0.0f, 0.125f})) << "index 0 of 1 until set";
  ASSERT_EQ(LiSetFrame(3, 8), 0) << LiGetError();
  target.clear();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  EXPECT_EQ(centre(), (std::array<float, 2>{0.375f, 1.0f}));
  for (auto [index, count] : {std::pair{0, 0}, {0, 4097}, {8, 8}, {-1, 4}}) {
    EXPECT_EQ(LiSetFrame(index, count), -1);
    EXPECT_NE(std::string(LiGetError()).find("error[R0107]"), std::string::npos) << LiGetError();
  }
  LiShutdown();
}

// LiDepthWrite projects with the host's projection, which only an inverse_view_projection gives:
// without one LiDraw refuses (nothing drawn, the reason in LiGetError()); with one it draws, and
// off again it draws as before. (Per-pixel occlusion itself: tests/host, by pixels.)
TEST_F(CApi, LiDepthWriteNeedsTheHostsProjection) {
  rt::Context& host = context();
  HostTarget target(host.gl());
  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  ASSERT_EQ(LiCamera(), 0);
  ASSERT_EQ(set_cam("position", {0.0f, 0.0f, 1.0f}), 0) << LiGetError();
  ASSERT_EQ(LiProgram("LtColor main(LtVec2 p) { return LtVec4(0.25, 0.5, 0.75, 1); }"), 0) << LiGetError();
  ASSERT_EQ(LiDepthWrite(1), 0);
  target.clear();
  EXPECT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), -1);
  EXPECT_NE(std::string(LiGetError()).find("has no inverse_view_projection"), std::string::npos)
      << LiGetError();
  const std::vector<float> inverse =
      inverse_view_projection({0, 0, 1}, double(HostTarget::W) / HostTarget::H, 0.1, 10);
  ASSERT_EQ(LiAttributeCam(0, "inverse_view_projection", inverse.data(), 16), 0) << LiGetError();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  std::vector<float> px = target.read();
  EXPECT_FLOAT_EQ(px[0], 0.25f);
  ASSERT_EQ(LiDepthWrite(0), 0);
  target.clear();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  EXPECT_FLOAT_EQ(target.read()[2], 0.75f);
  LiShutdown();
}

TEST_F(CApi, ViewportsNeedNotStartAtTheWindowsOrigin) {
  rt::Context& host = context();
  const rt::Gl& gl = host.gl();
  HostTarget target(gl);
  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  ASSERT_EQ(LiCamera(), 0);
  ASSERT_EQ(LiLightField((dir / "lf.lsf").c_str()), 0);
  Model m;
  look_at_base(m);
  ASSERT_EQ(LiProgram(kLensProgram), 0) << LiGetError();
  target.clear();
  const int vx = 10, vy = 6, vw = 30, vh = 26;  // the viewport
  const int rx = 4, ry = 3, rw = 20, rh = 18;   // the billboard, within it
  gl.Viewport(vx, vy, vw, vh);
  ASSERT_EQ(LiDraw(rx, ry, rw, rh, 0.0f), 0) << LiGetError();
  LiShutdown();
  std::vector<float> px = target.read();
  std::vector<float> want = expected(m, field, vw, vh);
  double worst = 0;
  for (int y = 0; y < HostTarget::H; ++y)
    for (int x = 0; x < HostTarget::W; ++x) {
      const float* p = &px[(static_cast<size_t>(y) * HostTarget::W + x) * 4];
      const int lx = x - vx, ly = y - vy;
      if (lx < rx || lx >= rx + rw || ly < ry || ly >= ry + rh) {
        ASSERT_FLOAT_EQ(p[2], 0.75f) << "drawn outside the rectangle at " << x << "," << y;
        continue;
      }
      const float* e = &want[(static_cast<size_t>(ly) * vw + lx) * 4];
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(static_cast<double>(p[k]) - e[k]));
    }
  EXPECT_LT(worst, 0.02);
}

// A loop that does not finish in some pixel is reported by LiDraw too, though the host's
// framebuffer has no attachment for the status (its draw buffer 1 is GL_NONE): the error names
// the loop, counts the pixels of the rectangle that stopped and gives the first in reading order,
// as lsrender does. The host's storage-buffer binding is left as it was.
TEST_F(CApi, LoopsThatDoNotFinishAreReportedInTheHostsFramebuffer) {
  rt::Context& host = context();
  const rt::Gl& gl = host.gl();
  HostTarget target(gl);
  GLint draw_buffer_1 = -1;
  gl.GetIntegerv(GL_DRAW_BUFFER1, &draw_buffer_1);
  ASSERT_EQ(draw_buffer_1, GL_NONE) << "the host must have no attachment for the status";
  unsigned host_buffer = 0;
  gl.GenBuffers(1, &host_buffer);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, host_buffer);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, host_buffer);

  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  ASSERT_EQ(LiCamera(), 0);
  // Pixels whose centres lie right of x = 30 and above y = 20 (from the bottom) run one iteration
  // past the limit: columns 30–47 of rows 20–39.
  ASSERT_EQ(LiProgram("LtColor main(LtVec2 p) {\n"
                      "  LtInt n = p.x > 30.0 && p.y > 20.0 ? 100001 : 10;\n"
                      "  LtInt k = 0;\n"
                      "  for (LtInt i = 0; i < n; ++i) { k += 1; }\n"
                      "  return LtVec4(LtFloat(k) / 100.0);\n"
                      "}\n"),
            0)
      << LiGetError();
  const int W = HostTarget::W, H = HostTarget::H;
  target.clear();
  EXPECT_NE(LiDraw(0, 0, W, H, 0.0f), 0);
  std::string error = LiGetError();
  EXPECT_NE(error.find("<program>:4:3"), std::string::npos) << error;
  EXPECT_NE(error.find("did not finish within 100000 iterations"), std::string::npos) << error;
  // 18 × 20 pixels; the first read is in row 39 from the bottom, the top one.
  EXPECT_NE(error.find("at 360 of 1920 pixels; the first at x=30, y=39 from the lower left"),
            std::string::npos)
      << error;

  // Only the rectangle's pixels count: columns 30–39 of rows 20–29; the first read is row 29.
  target.clear();
  EXPECT_NE(LiDraw(0, 0, 40, 30, 0.0f), 0);
  error = LiGetError();
  EXPECT_NE(error.find("at 100 of 1200 pixels; the first at x=30, y=29 from the lower left"),
            std::string::npos)
      << error;

  // Outside the stopping pixels, the same program draws and reports nothing.
  target.clear();
  EXPECT_EQ(LiDraw(0, 0, 30, H, 0.0f), 0) << LiGetError();
  std::vector<float> px = target.read();
  EXPECT_FLOAT_EQ(px[0], 0.1f);  // ten iterations

  GLint bound = 0;
  gl.GetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &bound);
  EXPECT_EQ(static_cast<unsigned>(bound), host_buffer);
  gl.GetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &bound);
  EXPECT_EQ(static_cast<unsigned>(bound), host_buffer);
  LiShutdown();
  gl.DeleteBuffers(1, &host_buffer);
}

// LiUniform checks values as `lsrender --set` does, by the same check: an LtInt set to 1.5 (or
// 2**31, or NaN) is refused with R0102 instead of truncated, a uniform the program lacks with
// R0101 and the list of those it declares; an accepted value reaches the program.
TEST_F(CApi, LiUniformRefusesWhatLsrenderSetRefuses) {
  rt::Context& host = context();
  HostTarget target(host.gl());
  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  ASSERT_EQ(LiCamera(), 0);
  ASSERT_EQ(LiProgram("uniform LtInt count = 1;\n"
                      "LtColor main(LtVec2 p) { return LtVec4(LtFloat(count) / 8.0, 0, 0, 1); }"),
            0)
      << LiGetError();
  for (float bad : {1.5f, 2147483648.0f, std::numeric_limits<float>::quiet_NaN()}) {
    EXPECT_EQ(LiUniform("count", &bad, 1), -1) << bad;
    EXPECT_NE(std::string(LiGetError()).find("error[R0102]: uniform `count` is LtInt"), std::string::npos)
        << LiGetError();
  }
  const float two = 2;
  EXPECT_EQ(LiUniform("counts", &two, 1), -1);
  EXPECT_NE(std::string(LiGetError())
                .find("error[R0101]: the program has no uniform `counts` (it declares: count)"),
            std::string::npos)
      << LiGetError();
  ASSERT_EQ(LiUniform("count", &two, 1), 0) << LiGetError();
  target.clear();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  const std::vector<float> px = target.read();
  EXPECT_FLOAT_EQ(px[0], 0.25f);
  LiShutdown();
}

// LiGetWarnings is the C API's warnings channel: a value for a uniform the program declares but
// never reads is set (LiUniform succeeds) with R0101's warning, as `lsrender --set` and Python's
// Renderer.set_uniform warn; LiProgram's are the compiler's (W0001). A call without warnings
// leaves it empty.
TEST_F(CApi, LiGetWarningsSaysWhatWasAcceptedWithAWarning) {
  rt::Context& host = context();
  HostTarget target(host.gl());
  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  EXPECT_STREQ(LiGetWarnings(), "");
  ASSERT_EQ(LiCamera(), 0);
  ASSERT_EQ(LiProgram("uniform LtFloat gain = 0.25;\n"
                      "uniform LtFloat spare = 0.0;\n"
                      "LtColor main(LtVec2 p) { LtFloat unused = 1.0; return LtVec4(gain, 0, 0, 1); }"),
            0)
      << LiGetError();
  const std::string compiled = LiGetWarnings();
  EXPECT_NE(compiled.find("warning[W0001]: variable `unused` is never used"), std::string::npos) << compiled;
  const float half = 0.5f;
  ASSERT_EQ(LiUniform("spare", &half, 1), 0) << LiGetError();
  const std::string unread = LiGetWarnings();
  EXPECT_NE(unread.find("warning[R0101]: the program declares uniform `spare` but never reads it, so this "
                        "value changes nothing"),
            std::string::npos)
      << unread;
  EXPECT_EQ(unread.find("W0001"), std::string::npos) << unread;  // the last call's only
  ASSERT_EQ(LiUniform("gain", &half, 1), 0) << LiGetError();
  EXPECT_STREQ(LiGetWarnings(), "");
  // A refused value is an error, not a warning.
  EXPECT_EQ(LiUniform("gains", &half, 1), -1);
  EXPECT_STREQ(LiGetWarnings(), "");
  target.clear();
  ASSERT_EQ(LiDraw(0, 0, HostTarget::W, HostTarget::H, 0.0f), 0) << LiGetError();
  EXPECT_FLOAT_EQ(target.read()[0], 0.5f);  // the value read is the one set; the unread one changed nothing
  LiShutdown();
  EXPECT_STREQ(LiGetWarnings(), "");
}

}  // namespace
}  // namespace lightshop::test
