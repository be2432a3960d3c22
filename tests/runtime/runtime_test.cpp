// Rendering tests: the GL path against the light-field library's CPU reference sampler and
// against analytic expectations, with tolerances. Never against pictures this renderer made.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>

#include "harness.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/lightfield/synth.h"
#include "lightshop/runtime/accumulate.h"
#include "synthetic.h"

namespace lightshop::test {
namespace {

const char* kPinhole = R"(
vec4 user_main(vec2 pixel) { return ls_sample_lf_0(ls_get_ray(0, pixel, vec2(0.0))); }
)";

// A lens loop like the paper's §7.2 program: N×N lens samples over [-1, 1]².
std::string lens_loop(int n) {
  return "vec4 user_main(vec2 pixel) {\n  vec4 c = vec4(0.0);\n  for (int j = 0; j < " + std::to_string(n) +
         "; ++j)\n    for (int i = 0; i < " + std::to_string(n) + "; ++i) {\n      vec2 l = " +
         (n == 1 ? std::string("vec2(0.0)")
                 : "vec2(-1.0) + 2.0 * vec2(float(i), float(j)) / " + std::to_string(n - 1) + ".0") +
         ";\n      c += ls_sample_lf_0(ls_get_ray(0, pixel, l));\n    }\n  return c / " +
         std::to_string(n * n) + ".0;\n}\n";
}

scene::Scene one_lightfield_scene(const scene::Camera& camera,
                                  scene::Sampling sampling = scene::Sampling::quadralinear,
                                  scene::Wrap wrap = scene::Wrap::border,
                                  scene::Mat4 transform = scene::identity()) {
  scene::Scene s;
  s.cameras.push_back(camera);
  scene::LightFieldRef ref;
  ref.name = "lf";
  ref.sampling = sampling;
  ref.wrap = wrap;
  ref.transform = transform;
  s.lightfields.push_back(ref);
  return s;
}

rt::Image render(const scene::Scene& s, const lf::LightField& l, const std::string& user, int w, int h,
                 rt::Backend backend = rt::Backend::Egl, rt::TextureLayout layout = rt::TextureLayout::Auto) {
  rt::Renderer r(context(backend));
  r.set_texture_layout(layout);
  r.set_scene(s);
  r.set_lightfield(0, l);
  rt::Image image;
  program_for(r, user, interface_for({0}, static_cast<int>(std::max<size_t>(1, s.cameras.size()))));
  if (!r.has_program()) return image;
  if (layout != rt::TextureLayout::Auto) {
    EXPECT_EQ(r.texture_layout(0), layout);
  }
  return r.render(w, h);
}

// CPU reference image of a pinhole or lens-sampled camera.
std::vector<float> reference(const scene::Scene& s, const lf::LightField& l, int w, int h, int lens_n,
                             lf::Sampling sampling = lf::Sampling::quadralinear,
                             lf::Wrap wrap = lf::Wrap::border) {
  scene::CameraFrame f = scene::camera_frame(s.cameras[0], static_cast<double>(w) / h);
  scene::Mat4 to_local = *scene::inverse(s.lightfields[0].transform);
  std::vector<float> out(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc[4] = {0, 0, 0, 0};
      for (int j = 0; j < lens_n; ++j)
        for (int i = 0; i < lens_n; ++i) {
          double a = lens_n == 1 ? 0 : -1 + 2.0 * i / (lens_n - 1),
                 b = lens_n == 1 ? 0 : -1 + 2.0 * j / (lens_n - 1);
          // Output row y counts from the bottom; the image rows are stored top first.
          lf::Ray ray = camera_ray(f, x + 0.5, (h - 1 - y) + 0.5, w, h, a, b);
          scene::Vec3 p = scene::transform_point(to_local, {ray.pos.x, ray.pos.y, ray.pos.z});
          scene::Vec3 d = scene::transform_direction(to_local, {ray.dir.x, ray.dir.y, ray.dir.z});
          lf::Rgba c = lf::sample(l, to_lf(p, d), sampling, wrap);
          acc[0] += c.r, acc[1] += c.g, acc[2] += c.b, acc[3] += c.a;
        }
      for (int k = 0; k < 4; ++k)
        out[(static_cast<size_t>(y) * w + x) * 4 + k] = static_cast<float>(acc[k] / (lens_n * lens_n));
    }
  return out;
}

TEST(Render, PinholeAtAViewReproducesThatView) {
  lf::LightField l = pattern_lightfield(4, 3, 24, 16);
  for (auto [col, row] : {std::pair{0, 0}, std::pair{3, 0}, std::pair{1, 2}}) {
    scene::Scene s = one_lightfield_scene(camera_on_st(l.geometry(), view_position(l.geometry(), col, row)));
    rt::Image image = render(s, l, kPinhole, l.width(), l.height());
    ASSERT_EQ(image.width, l.width());
    double worst = 0;
    for (int y = 0; y < l.height(); ++y)
      for (int x = 0; x < l.width(); ++x) {
        lf::Rgba t = l.texel(l.layer_index(col, row), x, y);
        const float* p = image.pixel(x, y);
        worst = std::max<double>(
            {worst, std::abs(p[0] - t.r), std::abs(p[1] - t.g), std::abs(p[2] - t.b), std::abs(p[3] - t.a)});
      }
    // Rays through texel centres of the view's own camera: no interpolation at all, so only the
    // storage can differ: the default texel format re-quantises the sRGB bytes to linear 8-bit
    // (at most half a step, 1/510, plus float rounding).
    EXPECT_LT(worst, 0.5 / 255 + 1e-5) << "view " << col << "," << row;
  }
}

TEST(Render, PlaneOnTheStPlaneRendersExactlyFromAnywhereAndIsNotMirrored) {
  lf::LightField l = test_support::synthetic("plane", 5, 5, 32, 32);
  // Left-right and top-bottom asymmetric marks: the checker alone is symmetric.
  {
    auto* px = reinterpret_cast<float*>(l.mutable_payload().data());
    for (int layer = 0; layer < l.layer_count(); ++layer)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
          float* p = px + ((static_cast<size_t>(layer) * 32 + y) * 32 + x) * 4;  // top-left corner
          p[0] = 1, p[1] = 0, p[2] = 0, p[3] = 1;
        }
  }
  for (scene::Vec3 eye : {scene::Vec3{0, 0, 0}, scene::Vec3{0.31, -0.22, 0}, scene::Vec3{-0.2, 0.4, 1.5}}) {
    // Rays from a far eye cross the uv plane outside the views; every view of a plane on the st
    // plane is the same image, so clamping the view index keeps the answer exact.
    scene::Scene s = one_lightfield_scene(camera_on_st(l.geometry(), eye), scene::Sampling::quadralinear,
                                          scene::Wrap::clamp);
    rt::Image image = render(s, l, kPinhole, 32, 32);
    double worst = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        lf::Rgba t = l.texel(0, x, y);
        const float* p = image.pixel(x, y);
        worst = std::max<double>(
            {worst, std::abs(p[0] - t.r), std::abs(p[1] - t.g), std::abs(p[2] - t.b), std::abs(p[3] - t.a)});
      }
    EXPECT_LT(worst, 1e-3) << "eye " << eye[0] << "," << eye[1] << "," << eye[2];
    // The red mark is in the image's top-left corner: not mirrored in either axis.
    EXPECT_NEAR(image.pixel(1, 1)[0], 1.0, 1e-3);
    EXPECT_NEAR(image.pixel(1, 1)[1], 0.0, 1e-3);
    EXPECT_GT(std::abs(image.pixel(30, 30)[1] - 0.0f) + std::abs(image.pixel(30, 30)[2]), 0.05);
  }
}

TEST(Render, MatchesTheCpuSamplerForEveryWrapAndSamplingMode) {
  lf::LightField l = pattern_lightfield(5, 4, 20, 20);
  // A camera off to the side and behind the uv plane, with a lens: rays leave the data on all
  // sides, so the wrap modes matter, and views and texels are interpolated.
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.4, -0.3, 1.2};
  c.target = {0.1, 0.1, -1};
  c.fov_degrees = 75;
  c.aperture = 0.6;
  c.focus_distance = 1.8;
  for (auto layout : {rt::TextureLayout::Array, rt::TextureLayout::Volume})
    for (auto sampling : {scene::Sampling::quadralinear, scene::Sampling::nearest})
      for (auto wrap : {scene::Wrap::border, scene::Wrap::clamp, scene::Wrap::repeat}) {
        SCOPED_TRACE(layout == rt::TextureLayout::Array ? "2D array layout" : "volume layout");
        scene::Scene s = one_lightfield_scene(c, sampling, wrap);
        rt::Image image = render(s, l, lens_loop(3), 48, 40, rt::Backend::Egl, layout);
        std::vector<float> expected = reference(s, l, 48, 40, 3, sampling, wrap);
        Difference d = compare(image, expected);
        // Float rounding at cell boundaries can pick a different nearest texel or view for a few
        // rays; interpolation differs by the texture unit's weight precision.
        EXPECT_GT(d.psnr, 40) << modes::name(sampling) << " " << modes::name(wrap) << " max " << d.max
                              << " mean " << d.mean;
        EXPECT_LT(d.mean, 2e-3) << modes::name(sampling) << " " << modes::name(wrap);
      }
}

TEST(Render, TranslatedLightFieldAndCameraGiveTheSameImage) {
  lf::LightField l = pattern_lightfield(4, 4, 24, 24);
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.2, 0.1, 1.0};
  c.target = {0, 0, -1};
  c.fov_degrees = 60;
  c.aperture = 0.3;
  scene::Scene s = one_lightfield_scene(c);
  rt::Image base = render(s, l, lens_loop(2), 32, 32);
  std::vector<float> expected = reference(s, l, 32, 32, 2);
  EXPECT_GT(compare(base, expected).psnr, 40);

  scene::Mat4 moved = scene::identity();
  moved[3] = 3.0, moved[7] = -2.0, moved[11] = 5.0;
  scene::Camera c2 = c;
  c2.eye = {c.eye[0] + 3.0, c.eye[1] - 2.0, c.eye[2] + 5.0};
  c2.target = {c.target[0] + 3.0, c.target[1] - 2.0, c.target[2] + 5.0};
  rt::Image shifted =
      render(one_lightfield_scene(c2, scene::Sampling::quadralinear, scene::Wrap::border, moved), l,
             lens_loop(2), 32, 32);
  EXPECT_GT(compare(shifted, expected).psnr, 40);
}

TEST(Render, ThinLensFocusedOnAPlaneGivesItSharp) {
  lf::LightField l = test_support::synthetic("plane", 5, 5, 32, 32);
  scene::Camera c = camera_on_st(l.geometry(), {0.05, -0.05, 0.5});
  c.lens_width = 0.8;
  c.lens_height = 0.8;
  // Focused on the st plane (distance 1.5 from the lens): every lens ray meets the same point.
  c.focal_distance = 1.5;
  auto clamped = [](const scene::Camera& cam) {
    return one_lightfield_scene(cam, scene::Sampling::quadralinear, scene::Wrap::clamp);
  };
  rt::Image sharp = render(clamped(c), l, lens_loop(4), 32, 32);
  c.focal_distance = 0.7;
  rt::Image blurred = render(clamped(c), l, lens_loop(4), 32, 32);
  scene::Camera pinhole = c;
  pinhole.lens_width = pinhole.lens_height = 0;
  std::vector<float> expected =
      reference(clamped(pinhole), l, 32, 32, 1, lf::Sampling::quadralinear, lf::Wrap::clamp);
  Difference ds = compare(sharp, expected), db = compare(blurred, expected);
  EXPECT_GT(ds.psnr, 45) << "max " << ds.max;
  EXPECT_LT(db.psnr, ds.psnr - 10);
}

// Porter–Duff on premultiplied colours: each output pixel is one operator applied to two mattes.
TEST(Render, PorterDuffOperatorsMatchTheirFormulas) {
  const char* user = R"(
uniform vec4 colorA;
uniform vec4 colorB;
vec4 user_main(vec2 pixel) {
  int op = int(pixel.x);
  if (op == 0) return ls_over(colorA, colorB);
  if (op == 1) return ls_in(colorA, colorB);
  if (op == 2) return ls_out(colorA, colorB);
  if (op == 3) return ls_atop(colorA, colorB);
  if (op == 4) return ls_xor(colorA, colorB);
  return ls_plus(colorA, colorB);
}
)";
  rt::Renderer r(context());
  compiler::ProgramInterface iface = interface_for({}, 1);
  iface.uniforms = {uniform("colorA", "LtColor", 4), uniform("colorB", "LtColor", 4)};
  program_for(r, user, iface);
  const std::array<std::array<float, 4>, 4> mattes = {{{0.5f, 0.25f, 0.1f, 0.5f},
                                                       {0.9f, 0.0f, 0.3f, 0.9f},
                                                       {0.0f, 0.0f, 0.0f, 0.0f},
                                                       {0.2f, 0.6f, 0.4f, 1.0f}}};
  for (const auto& a : mattes)
    for (const auto& b : mattes) {
      r.set_uniform("colorA", {a[0], a[1], a[2], a[3]});
      r.set_uniform("colorB", {b[0], b[1], b[2], b[3]});
      rt::Image image = r.render(6, 1);
      for (int op = 0; op < 6; ++op)
        for (int k = 0; k < 4; ++k) {
          // Porter & Duff 1984: result = Fa·A + Fb·B.
          double fa[6] = {1, b[3], 1 - b[3], b[3], 1 - b[3], 1};
          double fb[6] = {1 - a[3], 0, 0, 1 - a[3], 1 - a[3], 1};
          double expected = fa[op] * a[k] + fb[op] * b[k];
          if (op == 5) expected = std::min(expected, 1.0);  // plus saturates
          EXPECT_NEAR(image.pixel(op, 0)[k], expected, 1e-6) << "op " << op;
        }
    }
}

TEST(Render, EglAndOsMesaGiveIdenticalImages) {
  lf::LightField l = pattern_lightfield(4, 4, 16, 16);
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.1, 0.2, 0.8};
  c.aperture = 0.4;
  scene::Scene s = one_lightfield_scene(c);
  rt::Image a = render(s, l, lens_loop(3), 40, 30, rt::Backend::Egl);
  rt::Image b = render(s, l, lens_loop(3), 40, 30, rt::Backend::OsMesa);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(a.rgba, b.rgba);
}

// A white opaque square on transparency, seen half a texel off: edge pixels are partly covered.
// Premultiplied filtering keeps their un-premultiplied colour white (straight-alpha filtering
// would darken them toward the transparent texels' black).
TEST(Render, PremultipliedEdgesHaveNoHalos) {
  lf::Geometry g;
  g.cols = 2;
  g.rows = 2;
  lf::LightField l(g, lf::Content::color, lf::Encoding::rgba8, 16, 16);
  auto bytes = l.mutable_payload();
  for (int layer = 0; layer < 4; ++layer)
    for (int y = 4; y < 12; ++y)
      for (int x = 4; x < 12; ++x)
        for (int k = 0; k < 4; ++k)
          bytes[((static_cast<size_t>(layer) * 16 + y) * 16 + x) * 4 + k] = std::byte{255};
  scene::Camera c = camera_on_st(l.geometry(), {0.013, -0.021, 0});
  c.lower_left[0] += 0.06;  // a fraction of a texel (2/16 wide)
  c.lower_left[1] -= 0.04;
  rt::Renderer r(context());
  r.set_scene(one_lightfield_scene(c));
  r.set_lightfield(0, l);
  program_for(r, kPinhole, interface_for({0}, 1));
  rt::Image image = r.render(16, 16);
  auto path =
      std::filesystem::temp_directory_path() / ("lightshop-halo-" + std::to_string(getpid()) + ".png");
  rt::write_image(image, path);
  OIIO::ImageSpec straight;
  straight.attribute("oiio:UnassociatedAlpha", 1);  // read the file's own (straight) values
  auto in = OIIO::ImageInput::open(path.string(), &straight);
  ASSERT_TRUE(in);
  std::vector<unsigned char> png(16 * 16 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, png.data()));
  in->close();
  std::filesystem::remove(path);
  int partial = 0;
  for (size_t i = 0; i < 16 * 16; ++i) {
    unsigned char a = png[i * 4 + 3];
    if (a == 0 || a == 255) continue;
    ++partial;
    if (a < 16) continue;  // 8-bit rounding of a nearly transparent pixel's colour is coarse
    for (int k = 0; k < 3; ++k) EXPECT_GE(png[i * 4 + k], 253) << "pixel " << i << " alpha " << int(a);
  }
  EXPECT_GT(partial, 8);
}

TEST(Output, ImagesAreWrittenAtomicallyAndRejectUnknownTypes) {
  rt::Image image;
  image.width = 2;
  image.height = 1;
  image.rgba = {0.5f, 0.25f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f};
  auto dir = std::filesystem::temp_directory_path() / ("lightshop-out-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  rt::write_image(image, dir / "a.png");
  rt::write_image(image, dir / "a.exr");
  EXPECT_THROW(rt::write_image(image, dir / "a.bmpx"), rt::Error);
  EXPECT_THROW(rt::write_image(image, dir / "missing" / "a.png"), rt::Error);
  std::vector<std::string> names;
  for (auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.exr", "a.png"}));
  // PNG: straight alpha sRGB. Linear 0.5/0.5 un-premultiplies to 1.0 → 255; 0.25/0.5 → 0.5 → 188.
  OIIO::ImageSpec straight;
  straight.attribute("oiio:UnassociatedAlpha", 1);  // read the file's own (straight) values
  auto in = OIIO::ImageInput::open((dir / "a.png").string(), &straight);
  ASSERT_TRUE(in);
  unsigned char px[8];
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px));
  in->close();
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 188);
  EXPECT_EQ(px[3], 128);
  // EXR: linear premultiplied, as rendered.
  auto exr = OIIO::ImageInput::open((dir / "a.exr").string());
  ASSERT_TRUE(exr);
  float f[8];
  ASSERT_TRUE(exr->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, f));
  exr->close();
  EXPECT_FLOAT_EQ(f[0], 0.5f);
  EXPECT_FLOAT_EQ(f[1], 0.25f);
  std::filesystem::remove_all(dir);
}

// LiWarpRayLookup on a `lsfield warp`-style table (the glass ball) against the CPU lookup.
TEST(Render, RayTableLookupMatchesTheCpuLookup) {
  lf::SphereWarpOptions o;
  o.cols = 6;
  o.rows = 6;
  o.width = 48;
  o.height = 48;
  o.radius = 0.5;
  o.center = {0.1, -0.05, -0.2};
  lf::LightField table = lf::warp_sphere(o);
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.05, 0.0, 2.6};
  c.target = {0.1, -0.05, -0.2};
  c.fov_degrees = 30;
  scene::Scene s = one_lightfield_scene(c);
  // Output: .xyz the warped direction, .w 1 where a ray exists; then the position.
  const std::string dir_program = R"(
vec4 user_main(vec2 pixel) {
  LtRay r = ls_warp_lookup_0(ls_get_ray(0, pixel, vec2(0.0)));
  return r.dir == vec3(0.0) ? vec4(0.0) : vec4(r.dir, 1.0);
})";
  const std::string pos_program = R"(
vec4 user_main(vec2 pixel) {
  LtRay r = ls_warp_lookup_0(ls_get_ray(0, pixel, vec2(0.0)));
  return vec4(r.pos, 1.0);
})";
  const int w = 40, h = 40;
  rt::Renderer r(context());
  r.set_scene(s);
  r.set_lightfield(0, table);
  program_for(r, dir_program, interface_for({0}, 1), true);
  rt::Image dirs = r.render(w, h);
  program_for(r, pos_program, interface_for({0}, 1), true);
  rt::Image positions = r.render(w, h);

  scene::CameraFrame f = scene::camera_frame(c, 1.0);
  int both = 0, disagree = 0, hits = 0;
  double worst_dir = 0, worst_pos = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      lf::RayLookup ref = lf::lookup_ray(table, camera_ray(f, x + 0.5, (h - 1 - y) + 0.5, w, h));
      bool cpu = ref.valid >= 0.5f, gpu = dirs.pixel(x, y)[3] > 0.5f;
      hits += cpu;
      if (cpu != gpu) {
        ++disagree;  // only where the blended existence flag is within rounding of 0.5
        continue;
      }
      if (!cpu) continue;
      ++both;
      const float* d = dirs.pixel(x, y);
      const float* p = positions.pixel(x, y);
      worst_dir = std::max({worst_dir, std::abs(d[0] - ref.ray.dir.x), std::abs(d[1] - ref.ray.dir.y),
                            std::abs(d[2] - ref.ray.dir.z)});
      worst_pos = std::max({worst_pos, std::abs(p[0] - ref.ray.pos.x), std::abs(p[1] - ref.ray.pos.y),
                            std::abs(p[2] - ref.ray.pos.z)});
    }
  EXPECT_GT(hits, w * h / 5) << "the ball should fill a good part of the view";
  EXPECT_LE(disagree, w * h / 100);
  EXPECT_GT(both, 0);
  // rgba16f table values; the texture unit's weights differ from the CPU's in the last bits.
  EXPECT_LT(worst_dir, 5e-3);
  EXPECT_LT(worst_pos, 5e-3);
}

// The same lookup from a LightShop program, which the runtime specialises for the table's layout
// (LS_RT_0_*: docs/glsl-interface.md, "Specialisation"), with the table where it was made and
// moved by a translation: the CPU lookup of the ray in the table's frame, moved back.
TEST(Render, SpecialisedRayTableLookupMatchesTheCpuLookup) {
  lf::SphereWarpOptions o;
  o.cols = 6;
  o.rows = 6;
  o.width = 48;
  o.height = 48;
  o.radius = 0.5;
  o.center = {0.1, -0.05, -0.2};
  const lf::LightField table = lf::warp_sphere(o);
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.05, 0.0, 2.6};
  c.target = {0.1, -0.05, -0.2};
  c.fov_degrees = 30;
  const std::string dir_program = R"(LtColor main(LtVec2 p) {
  LtRay r = LiWarpRayLookup(0, LiGetRay(0, p, LtVec2(0, 0)));
  if (r.dir != 0) return LtVec4(r.dir, 1);
  return LtVec4(0, 0, 0, 0);
})";
  const std::string pos_program = R"(LtColor main(LtVec2 p) {
  return LtVec4(LiWarpRayLookup(0, LiGetRay(0, p, LtVec2(0, 0))).pos, 1);
})";
  const int w = 40, h = 40;
  for (const std::array<double, 3> t :
       {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{0.08, -0.05, 0.1}}) {
    SCOPED_TRACE("translation " + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," +
                 std::to_string(t[2]));
    scene::Mat4 m = scene::identity();
    m[3] = t[0], m[7] = t[1], m[11] = t[2];
    rt::Renderer r(context());
    r.set_scene(one_lightfield_scene(c, scene::Sampling::quadralinear, scene::Wrap::border, m));
    r.set_lightfield(0, table);
    DiagnosticList d;
    ASSERT_TRUE(r.set_program_source("dir.lsl", dir_program, d)) << render_human(d.all(), r.sources());
    const bool identity = t == std::array<double, 3>{0, 0, 0};
    EXPECT_NE(r.glsl().find(std::string("#define LS_RT_0_IDENTITY ") + (identity ? "true" : "false")),
              std::string::npos);
    rt::Image dirs = r.render(w, h);
    ASSERT_TRUE(r.set_program_source("pos.lsl", pos_program, d)) << render_human(d.all(), r.sources());
    rt::Image positions = r.render(w, h);
    const scene::CameraFrame f = scene::camera_frame(c, 1.0);
    int both = 0, disagree = 0;
    double worst_dir = 0, worst_pos = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        lf::Ray ray = camera_ray(f, x + 0.5, (h - 1 - y) + 0.5, w, h);
        ray.pos.x -= t[0], ray.pos.y -= t[1], ray.pos.z -= t[2];
        const lf::RayLookup ref = lf::lookup_ray(table, ray);
        const bool cpu = ref.valid >= 0.5f, gpu = dirs.pixel(x, y)[3] > 0.5f;
        if (cpu != gpu) {
          ++disagree;
          continue;
        }
        if (!cpu) continue;
        ++both;
        const float* dv = dirs.pixel(x, y);
        const float* pv = positions.pixel(x, y);
        worst_dir = std::max({worst_dir, std::abs(dv[0] - ref.ray.dir.x), std::abs(dv[1] - ref.ray.dir.y),
                              std::abs(dv[2] - ref.ray.dir.z)});
        worst_pos =
            std::max({worst_pos, std::abs(pv[0] - (ref.ray.pos.x + t[0])),
                      std::abs(pv[1] - (ref.ray.pos.y + t[1])), std::abs(pv[2] - (ref.ray.pos.z + t[2]))});
      }
    EXPECT_GT(both, w * h / 5);
    EXPECT_LE(disagree, w * h / 100);
    EXPECT_LT(worst_dir, 5e-3);
    EXPECT_LT(worst_pos, 5e-3);
  }
}

// PFM (one channel): "Pf", width height, scale (negative: little-endian), rows bottom-up.
std::vector<float> read_pfm(const std::filesystem::path& path, int& w, int& h) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  double scale = 0;
  in >> magic >> w >> h >> scale;
  in.get();
  if (magic != "Pf" || w <= 0 || h <= 0 || scale >= 0) return {};
  std::vector<float> bottom_up(static_cast<size_t>(w) * h);
  in.read(reinterpret_cast<char*>(bottom_up.data()),
          static_cast<std::streamsize>(bottom_up.size() * sizeof(float)));
  if (!in) return {};
  std::vector<float> top_down(bottom_up.size());
  for (int y = 0; y < h; ++y)
    std::copy_n(&bottom_up[static_cast<size_t>(h - 1 - y) * w], w, &top_down[static_cast<size_t>(y) * w]);
  return top_down;
}

// The default texel path (8-bit data filtered on the driver's fast path, docs/glsl-interface.md
// "Texel formats") must stay faithful to linear light on real captures: a thin-lens refocus with
// 16 lens samples against the CPU reference sampler, which decodes and filters exactly.
TEST(Data, DefaultTexelPathIsFaithfulToLinearLightOnRealCaptures) {
  struct Capture {
    const char* folder;
    const char* format;
  };
  int found = 0;
  for (Capture capture :
       {Capture{"stanford-lego-knights-17x17-256", "stanford"}, Capture{"hci-antinous-9x9-512", "hci"}}) {
    const std::filesystem::path folder = data_folder() / capture.folder;
    if (!std::filesystem::is_directory(folder)) continue;
    ++found;
    lf::LoadOptions options;
    options.format = capture.format;
    lf::LightField field = lf::load(folder, options);
    const lf::TwoPlane& tp = field.geometry().two_plane;
    // A lens as wide as the camera plane, focused a little beyond the st plane: rays spread over
    // many views and texels, so both the view blend and the texture filter are exercised.
    scene::Camera c = camera_on_st(
        field.geometry(), {0.5 * (tp.uv_min.x + tp.uv_max.x), 0.5 * (tp.uv_min.y + tp.uv_max.y), tp.uv_z});
    c.lens_width = tp.uv_max.x - tp.uv_min.x;
    c.lens_height = tp.uv_max.y - tp.uv_min.y;
    c.focal_distance = (tp.uv_z - tp.st_z) * 1.1;
    scene::Scene s = one_lightfield_scene(c);
    const int w = 160, h = 160;
    rt::Image image = render(s, field, lens_loop(4), w, h);
    Difference d = compare(image, reference(s, field, w, h, 4));
    std::printf("%s: PSNR %.1f dB against the CPU reference\n", capture.folder, d.psnr);
    EXPECT_GT(d.psnr, 45) << capture.folder << ": max " << d.max << " mean " << d.mean;
  }
  if (found == 0) GTEST_SKIP() << "the captures are absent from " << data_folder() << " (set LIGHTSHOP_DATA)";
}

// Refocusing the HCI "antinous" scene at disparity d (shift-and-add through a thin lens whose
// samples sit on the 9×9 cameras) must be sharpest where the ground-truth disparity is near d.
TEST(Data, HciRefocusIsSharpestWhereTheGroundTruthDisparitySays) {
  const std::filesystem::path folder = data_folder() / "hci-antinous-9x9-512";
  if (!std::filesystem::exists(folder / "gt_disp_lowres.pfm"))
    GTEST_SKIP() << folder << " is absent (set LIGHTSHOP_DATA to the folder holding it)";
  lf::LoadOptions options;
  options.format = "hci";
  lf::LightField field = lf::load(folder, options);
  int gw = 0, gh = 0;
  std::vector<float> gt = read_pfm(folder / "gt_disp_lowres.pfm", gw, gh);
  ASSERT_EQ(gw, field.width());
  ASSERT_EQ(gh, field.height());

  const lf::TwoPlane& tp = field.geometry().two_plane;
  const double pixel = (tp.st_max.x - tp.st_min.x) / field.width();
  const double baseline = (tp.uv_max.x - tp.uv_min.x) / (field.cols() - 1);
  const double F = tp.uv_z - tp.st_z;
  // A point of disparity d (pixels per view step; positive nearer than the focus plane) shifts
  // by -d pixels per camera step to the right: 1 - F/Z = -d·pixel/baseline.
  auto focal_distance = [&](double d) { return F / (1 + d * pixel / baseline); };

  // Three disparities the scene has plenty of: its 15th, 50th and 85th percentiles.
  std::vector<float> sorted = gt;
  std::sort(sorted.begin(), sorted.end());
  const std::array<double, 3> ds = {sorted[sorted.size() * 15 / 100], sorted[sorted.size() / 2],
                                    sorted[sorted.size() * 85 / 100]};
  ASSERT_GT(ds[2] - ds[0], 1.0) << "the disparities should be spread";

  rt::Renderer r(context());
  scene::Scene s = one_lightfield_scene(camera_on_st(field.geometry(), {0, 0, tp.uv_z}),
                                        scene::Sampling::quadralinear, scene::Wrap::clamp);
  const int W = field.width(), H = field.height();
  std::array<std::vector<float>, 3> luminance;
  for (size_t k = 0; k < ds.size(); ++k) {
    s.cameras[0].lens_width = tp.uv_max.x - tp.uv_min.x;
    s.cameras[0].lens_height = tp.uv_max.y - tp.uv_min.y;
    s.cameras[0].focal_distance = focal_distance(ds[k]);
    r.set_scene(s);
    r.set_lightfield(0, field);
    program_for(r, lens_loop(9), interface_for({0}, 1));
    rt::Image image = r.render(W, H);
    luminance[k].resize(static_cast<size_t>(W) * H);
    for (size_t i = 0; i < luminance[k].size(); ++i)
      luminance[k][i] =
          0.2126f * image.rgba[i * 4] + 0.7152f * image.rgba[i * 4 + 1] + 0.0722f * image.rgba[i * 4 + 2];
  }
  // Sharpness of each refocused image over the pixels whose disparity is within 0.3 of each d:
  // the mean squared Laplacian, which defocus blur lowers.
  for (size_t region = 0; region < ds.size(); ++region) {
    std::array<double, 3> sharpness{};
    int count = 0;
    for (int y = 2; y < H - 2; ++y)
      for (int x = 2; x < W - 2; ++x) {
        if (std::abs(gt[static_cast<size_t>(y) * W + x] - ds[region]) > 0.3) continue;
        ++count;
        for (size_t k = 0; k < ds.size(); ++k) {
          const float* L = luminance[k].data();
          auto at = [&](int xx, int yy) { return L[static_cast<size_t>(yy) * W + xx]; };
          double lap = 4 * at(x, y) - at(x - 1, y) - at(x + 1, y) - at(x, y - 1) - at(x, y + 1);
          sharpness[k] += lap * lap;
        }
      }
    ASSERT_GT(count, 1000) << "region " << region;
    for (size_t k = 0; k < ds.size(); ++k) {
      if (k == region) continue;
      EXPECT_GT(sharpness[region], 1.2 * sharpness[k])
          << "pixels of disparity " << ds[region] << " should be sharpest focused at " << ds[region]
          << ", not " << ds[k];
    }
  }
}

// Sphere-plane light fields (docs/lightfield-format.md) against the CPU sampler, from inside and
// outside the camera sphere, with the longitudes closing the circle and not.
TEST(Render, SpherePlaneMatchesTheCpuSampler) {
  lf::LightField full =
      test_support::synthetic("statue", 12, 4, 32, 32, 1, lf::Parameterization::sphere_plane);
  lf::LightField partial = full;
  partial.geometry().sphere.longitude = {-60, 60};
  for (const lf::LightField* l : {&full, &partial})
    for (auto sampling : {scene::Sampling::quadralinear, scene::Sampling::nearest}) {
      scene::Camera c;
      c.form = scene::Camera::Form::LookAt;
      c.eye = {1.2, 0.6, 4.0};
      c.target = l->geometry().sphere.center.x == 0 ? scene::Vec3{0, 0, -1} : scene::Vec3{0, 0, 0};
      c.fov_degrees = 35;
      scene::Scene s = one_lightfield_scene(c, sampling, scene::Wrap::border);
      rt::Image image = render(s, *l, kPinhole, 40, 40);
      std::vector<float> expected = reference(s, *l, 40, 40, 1, sampling, lf::Wrap::border);
      Difference d = compare(image, expected);
      EXPECT_GT(d.psnr, 38) << (l == &full ? "full circle " : "partial ") << modes::name(sampling) << " max "
                            << d.max;
      double coverage = 0;
      for (size_t i = 3; i < expected.size(); i += 4) coverage += expected[i];
      EXPECT_GT(coverage, 40) << "the figure should be in view";
    }
}

}  // namespace
}  // namespace lightshop::test

#include <EGL/egl.h>

#include "lightshop/runtime/lightshop.h"

namespace lightshop::test {
namespace {

// The paper's C calls in a "host" program: its own framebuffer, its own clear colour; LightShop
// draws a billboard rectangle into it and leaves the rest alone.
TEST(Embedding, PaperCallsDrawIntoTheHostFramebuffer) {
  rt::Context& host = context();
  const rt::Gl& gl = host.gl();
  HostTarget framebuffer(gl);
  const int W = HostTarget::W, H = HostTarget::H;
  framebuffer.clear();

  lf::LightField l = pattern_lightfield(4, 4, 24, 24);
  auto dir = std::filesystem::temp_directory_path() / ("lightshop-embed-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  lf::save(l, dir / "lf.lsf");

  ASSERT_EQ(LiInit([](const char* name) -> LiProc { return eglGetProcAddress(name); }), 0) << LiGetError();
  int cam = LiCamera();
  ASSERT_EQ(cam, 0);
  const float eye[3] = {0.2f, 0.1f, 1.0f}, target[3] = {0.0f, 0.0f, -1.0f}, fov = 60.0f, aperture = 0.3f;
  ASSERT_EQ(LiAttributeCam(cam, "eye", eye, 3), 0) << LiGetError();
  ASSERT_EQ(LiAttributeCam(cam, "target", target, 3), 0) << LiGetError();
  ASSERT_EQ(LiAttributeCam(cam, "fov", &fov, 1), 0) << LiGetError();
  ASSERT_EQ(LiAttributeCam(cam, "aperture", &aperture, 1), 0) << LiGetError();
  EXPECT_EQ(LiAttributeCam(cam, "zoom", &fov, 1), -1);
  EXPECT_NE(std::string(LiGetError()).find("unknown camera attribute `zoom`"), std::string::npos);
  int field = LiLightField((dir / "lf.lsf").c_str());
  ASSERT_EQ(field, 0);
  const float wrap = 1;
  ASSERT_EQ(LiAttributeLF(field, "wrap", &wrap, 1), 0) << LiGetError();
  EXPECT_EQ(LiProgram("LtColor main(LtVec2 p) { return LiSampleLF(0, LiGetRay(7, p, LtVec2(0, 0))) }"), -1);
  EXPECT_NE(std::string(LiGetError()).find("error["), std::string::npos) << LiGetError();
  ASSERT_EQ(LiProgram(kLensProgram), 0) << LiGetError();
  // The billboard: the right half of the viewport only.
  ASSERT_EQ(LiDraw(W / 2, 0, W / 2, H, 0.0f), 0) << LiGetError();
  std::vector<float> px = framebuffer.read();
  LiShutdown();

  // Expected: the CPU sampler for the same camera and lens samples, on the right half.
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {eye[0], eye[1], eye[2]};
  c.target = {target[0], target[1], target[2]};
  c.fov_degrees = fov;
  c.aperture = aperture;
  scene::CameraFrame f = scene::camera_frame(c, static_cast<double>(W) / H);
  double worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float* p = &px[(static_cast<size_t>(y) * W + x) * 4];  // bottom-up rows
      if (x < W / 2) {
        EXPECT_FLOAT_EQ(p[2], 0.75f) << "LightShop drew outside its rectangle at " << x << "," << y;
        continue;
      }
      double acc[4] = {0, 0, 0, 0};
      for (double a : {-0.5, 0.5})
        for (double b : {-0.5, 0.5}) {
          lf::Rgba s = lf::sample(l, camera_ray(f, x + 0.5, y + 0.5, W, H, a, b), lf::Sampling::quadralinear,
                                  lf::Wrap::clamp);
          acc[0] += s.r / 4, acc[1] += s.g / 4, acc[2] += s.b / 4, acc[3] += s.a / 4;
        }
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(p[k] - acc[k]));
    }
  EXPECT_LT(worst, 0.02);
  std::filesystem::remove_all(dir);
}

// The code of a renderer call's failure, thrown or reported; "" when it succeeds.
std::string code_of_failure(const std::function<bool(DiagnosticList&)>& call) {
  DiagnosticList d;
  try {
    if (call(d)) return "";
  } catch (const rt::Error& e) {
    return e.code();
  }
  return d.all().empty() ? "?" : d.all()[0].code;
}

// GLSL the driver rejects (a host's own text; lsc's never is) is R0003; a program file that
// cannot be read is R0202.
TEST(Errors, DriverRejectionAndUnreadableProgramNameTheirCodes) {
  rt::Renderer r(context());
  r.set_scene(one_lightfield_scene(scene::Camera{}));
  EXPECT_EQ(code_of_failure([&](DiagnosticList& d) {
              return r.set_program_glsl("#version 450\nvoid main() { this is not GLSL }\n",
                                        interface_for({}, 1), d);
            }),
            "R0003");
  EXPECT_EQ(code_of_failure([&](DiagnosticList& d) { return r.load_program("/nonexistent/shader.lsl", d); }),
            "R0202");
}

// A GL call that fails is R0002 and says what was being done: here the host's framebuffer has no
// attachment, so the draw into it fails (GL_INVALID_FRAMEBUFFER_OPERATION) after every check of
// LightShop's own has passed.
TEST(Errors, AFailingGlCallIsR0002AndNamesWhatWasBeingDone) {
  rt::Context& host = context();
  const rt::Gl& gl = host.gl();
  rt::Renderer r(host);
  scene::Scene s;
  s.cameras.push_back(scene::Camera{});
  r.set_scene(s);
  program(r, assemble("vec4 user_main(vec2 pixel) { return vec4(1.0); }\n", {}, 1), interface_for({}, 1));
  unsigned incomplete = 0;
  gl.GenFramebuffers(1, &incomplete);
  gl.BindFramebuffer(GL_FRAMEBUFFER, incomplete);
  gl.Viewport(0, 0, 8, 8);
  std::string code, message;
  try {
    r.draw_into_current_framebuffer(0, 0, 8, 8);
  } catch (const rt::Error& e) {
    code = e.code();
    message = e.message();
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &incomplete);
  EXPECT_EQ(code, "R0002") << message;
  EXPECT_EQ(message, "drawing into the host's framebuffer failed: GL_INVALID_FRAMEBUFFER_OPERATION");
}

// Limits are checked before memory is spent, and the message names the light field and the limit.
TEST(Limits, ALightFieldBeyondTheGlLimitsIsAClearError) {
  lf::Geometry g;
  g.cols = 1024;
  g.rows = 3;  // 3072 layers: beyond llvmpipe's 2048 array layers, and too deep for a volume
  lf::LightField big(g, lf::Content::color, lf::Encoding::rgba8, 1, 1);
  scene::Scene s = one_lightfield_scene(scene::Camera{});
  s.lightfields[0].name = "huge";
  rt::Renderer r(context());
  r.set_scene(s);
  r.set_lightfield(0, big);
  DiagnosticList d;
  EXPECT_FALSE(r.set_program_glsl(assemble(kPinhole, {0}, 1), interface_for({0}, 1), d));
  ASSERT_EQ(d.all().size(), 1u);
  EXPECT_EQ(d.all()[0].code, "R0005");
  EXPECT_NE(d.all()[0].message.find("light field `huge`"), std::string::npos) << d.all()[0].message;
  EXPECT_NE(d.all()[0].message.find("GL_MAX_ARRAY_TEXTURE_LAYERS"), std::string::npos) << d.all()[0].message;
}

// S3TC packs are uploaded as they are (the texture unit decodes them) and sample like the CPU's
// decode of the same blocks.
TEST(Render, CompressedPacksAreUploadedCompressedAndSampleLikeTheCpu) {
  lf::LightField source = test_support::synthetic("toy", 4, 4, 32, 32);
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0.1, 0.05, 1.0};
  c.target = {0, 0, -1};
  c.fov_degrees = 50;
  for (lf::Encoding e : {lf::Encoding::bc1, lf::Encoding::bc3}) {
    lf::LightField packed = source.converted(e);
    ASSERT_EQ(packed.encoding(), e);
    scene::Scene s = one_lightfield_scene(c);
    rt::Renderer r(context());
    r.set_scene(s);
    r.set_lightfield(0, packed);
    program_for(r, kPinhole, interface_for({0}, 1));
    EXPECT_EQ(r.texture_layout(0), rt::TextureLayout::Array) << "S3TC has no 3D form";
    rt::Image image = r.render(40, 40);
    Difference d = compare(image, reference(s, packed, 40, 40, 1));
    // BC endpoints interpolate with a decoder-specific rounding; sRGB decode order differs too.
    EXPECT_GT(d.psnr, 36) << lf::to_string(e) << " max " << d.max;
  }
}

TEST(Render, TheDriverCompilesExactlyTheTextTheCompilerValidated) {
  lf::LightField l = test_support::synthetic("plane", 5, 5, 32, 32);
  scene::Scene s = one_lightfield_scene(camera_on_st(l.geometry(), view_position(l.geometry(), 2, 2)),
                                        scene::Sampling::nearest, scene::Wrap::clamp);
  rt::Renderer r(context());
  r.set_texture_layout(rt::TextureLayout::Volume);
  r.set_scene(s);
  r.set_lightfield(0, l);
  DiagnosticList d;
  const std::string source =
      "LtColor main(LtVec2 p) { return LiSampleLF(0, LiGetRay(0, p, LtVec2(0.0))); }\n";
  ASSERT_TRUE(r.set_program_source("exact.lsl", source, d)) << render_human(d.all(), r.sources());
  ASSERT_EQ(r.texture_layout(0), rt::TextureLayout::Volume);
  // The program was written for the light field as it is stored...
  const std::map<int, compiler::LightFieldLayout> layouts = r.interface().lightfield_layouts;
  ASSERT_EQ(layouts.count(0), 1u);
  EXPECT_TRUE(layouts.at(0).volume);
  EXPECT_EQ(layouts.at(0).sampling, scene::Sampling::nearest);
  EXPECT_EQ(layouts.at(0).wrap, scene::Wrap::clamp);
  EXPECT_NE(r.glsl().find("#define LS_LF_0_VOLUME\n"), std::string::npos);
  // ...and the driver got the compiler's own, validated, text for those layouts, nothing added.
  SourceManager sources;
  compiler::CompileOptions options;
  options.lightfield_layouts = layouts;
  compiler::CompileResult again = compiler::compile(sources, sources.add("exact.lsl", source), options);
  ASSERT_TRUE(again.ok);
  EXPECT_EQ(r.glsl(), again.glsl);
  // A scene update that changes the layout writes the program again for the new one.
  s.lightfields[0].sampling = scene::Sampling::quadralinear;
  ASSERT_TRUE(r.update_scene(s, d)) << render_human(d.all(), r.sources());
  EXPECT_EQ(r.interface().lightfield_layouts.at(0).sampling, scene::Sampling::quadralinear);
  EXPECT_NE(r.glsl().find("#define LS_LF_0_SAMPLING 1\n"), std::string::npos);
  // GLSL given as it is that was not written for the volume layout is refused, not sampled wrong.
  EXPECT_THROW(r.set_program_glsl(assemble(kPinhole, {0}, 1), interface_for({0}, 1), d), rt::Error);
}

}  // namespace
}  // namespace lightshop::test

namespace lightshop::test {
namespace {

// Progressive refinement's limits and mean (runtime/accumulate.h): every entry point refuses the
// same counts with R0107, before anything is drawn; the mean is the plain average.
TEST(Accumulate, FrameCountsOutsideTheLimitAreRefusedAndTheMeanIsTheAverage) {
  rt::Renderer renderer(context());
  for (int count : {0, -1, rt::kMaxFrameCount + 1}) {
    std::string code;
    try {
      rt::render_accumulated(renderer, 4, 4, count);
    } catch (const rt::Error& e) {
      code = e.code();
    }
    EXPECT_EQ(code, "R0107") << count;
    EXPECT_FALSE(rt::frame_count_error(count).empty());
  }
  EXPECT_TRUE(rt::frame_count_error(1).empty());
  EXPECT_TRUE(rt::frame_count_error(rt::kMaxFrameCount).empty());
  rt::Image a{1, 1, {0.25f, 0.5f, 1.0f, 1.0f}}, b{1, 1, {0.75f, 0.0f, 0.0f, 1.0f}};
  rt::Accumulator sum;
  sum.reset(1, 1);
  sum.add(a);
  sum.add(b);
  EXPECT_EQ(sum.count(), 2);
  EXPECT_EQ(sum.mean().rgba, (std::vector<float>{0.5f, 0.25f, 0.5f, 1.0f}));
}

// A program linked before is used again when its text comes back (an edit undone): the driver
// does not compile it again, and it draws with the values set now, not those of its last use.
TEST(ProgramReuse, AProgramThatComesBackIsNotCompiledAgainAndTakesTodaysValues) {
  rt::Renderer r(context());
  scene::Scene s;
  s.cameras.emplace_back();
  r.set_scene(s);
  auto program = [](const std::string& channels) {
    return "uniform LtFloat level = 0.25;\nLtColor main(LtVec2 p) { return LtVec4(" + channels + ", 1); }\n";
  };
  auto set = [&](const std::string& text) {
    DiagnosticList d;
    EXPECT_TRUE(r.set_program_source("p.lsl", text, d)) << render_human(d.all(), r.sources());
  };
  set(program("level, 0, 0"));
  r.set_uniform("level", {0.5});
  EXPECT_FLOAT_EQ(r.render(2, 2).rgba[0], 0.5f);
  EXPECT_GT(r.startup_times().driver_compile, 0.0);
  set(program("0, level, 0"));
  EXPECT_GT(r.startup_times().driver_compile, 0.0);
  EXPECT_FLOAT_EQ(r.render(2, 2).rgba[1], 0.5f);
  set(program("level, 0, 0"));
  EXPECT_EQ(r.startup_times().driver_compile, 0.0);
  set(program("level, 0, 0"));  // the same text as the program in use
  EXPECT_EQ(r.startup_times().driver_compile, 0.0);
  r.set_uniform("level", {0.75});
  const rt::Image again = r.render(2, 2);
  EXPECT_FLOAT_EQ(again.rgba[0], 0.75f);
  EXPECT_FLOAT_EQ(again.rgba[1], 0.0f);
  // Only the last few are kept: after more distinct programs than that, it is compiled afresh.
  for (const char* other :
       {"0, 0, level", "level, level, 0", "0, level, level", "level, 0, level", "level, level, level"})
    set(program(other));
  set(program("level, 0, 0"));
  EXPECT_GT(r.startup_times().driver_compile, 0.0);
  EXPECT_FLOAT_EQ(r.render(2, 2).rgba[0], 0.75f);
}

}  // namespace
}  // namespace lightshop::test
