#pragma once
// Helpers for the runtime tests: a shared GL context per backend, GLSL assembled from the
// standard-library snippets the way docs/glsl-interface.md describes (so these tests exercise the
// runtime and the snippets without depending on the compiler), scenes built in code, and image
// comparisons.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"
#include "lightshop/scene/scene.h"
#include "lightshop/stdlib/snippets.h"

namespace lightshop::test {

namespace lf = lightshop::lightfield;
namespace rt = lightshop::runtime;

// 2×2 lens samples at ±0.5 through camera 0 into light field 0, so the lens attributes show in
// the image (a pinhole when the lens is 0).
inline const char* const kLensProgram =
    "LtColor main(LtVec2 p) {\n"
    "  LtColor c = LtVec4(0, 0, 0, 0);\n"
    "  for (LtFloat i = -0.5; i < 1; i += 1) for (LtFloat j = -0.5; j < 1; j += 1)\n"
    "    c += LiSampleLF(0, LiGetRay(0, p, LtVec2(i, j)));\n"
    "  return c / 4.0;\n"
    "}\n";

inline rt::Context& context(rt::Backend backend = rt::Backend::Egl) {
  static std::unique_ptr<rt::Context> egl, osmesa;
  std::unique_ptr<rt::Context>& slot = backend == rt::Backend::Egl ? egl : osmesa;
  if (!slot) {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    slot = rt::create_context(backend);
  }
  slot->make_current();
  return *slot;
}

// `user` defines `vec4 user_main(vec2 pixel)` (and any uniforms). Every shared snippet is
// emitted, then the per-light-field ones for each id in `lightfields`.
// With `layouts`, each light field's snippets are written for its layout (prepare_lightfields()).
inline std::string assemble(const std::string& user, const std::vector<int>& lightfields, int num_cameras,
                            bool ray_tables = false,
                            const std::map<int, stdlib::LightFieldLayout>* layouts = nullptr) {
  std::string glsl = "#version 450\nstruct LtRay { vec3 pos; vec3 dir; };\n";
  stdlib::SnippetParameters p;
  p.num_cameras = num_cameras;
  for (const char* name : {"interaction", "camera", "compositing", "warp", "lf_common"})
    glsl += stdlib::instantiate(*stdlib::find_snippet(name), p);
  for (int id : lightfields) {
    p.lightfield_id = id;
    p.layout = layouts && layouts->count(id) ? &layouts->at(id) : nullptr;
    glsl += stdlib::instantiate(*stdlib::find_snippet("sample_lf"), p);
    if (ray_tables) glsl += stdlib::instantiate(*stdlib::find_snippet("warp_lookup"), p);
  }
  glsl += user;
  glsl += "\nout vec4 ls_fragColor;\nvoid main() { ls_fragColor = user_main(gl_FragCoord.xy); }\n";
  return glsl;
}

inline compiler::ProgramInterface interface_for(const std::vector<int>& lightfields, int num_cameras) {
  compiler::ProgramInterface i;
  i.lightfields_used = lightfields;
  i.num_cameras = num_cameras;
  for (int c = 0; c < num_cameras; ++c) i.cameras_used.push_back(c);
  i.uses_resolution = true;
  return i;
}

inline compiler::UniformInfo uniform(const std::string& name, const std::string& type, int components,
                                     std::vector<double> value = {}) {
  compiler::UniformInfo u;
  u.name = name;
  u.glsl_name = name;
  u.type = type;
  u.components = components;
  u.default_value = std::move(value);
  return u;
}

// Compiles `glsl` into `r`, failing the test with the diagnostics otherwise.
inline void program(rt::Renderer& r, const std::string& glsl, compiler::ProgramInterface iface) {
  DiagnosticList d;
  ASSERT_TRUE(r.set_program_glsl(glsl, std::move(iface), d)) << render_human(d.all(), r.sources());
}

// Loads the light fields `iface` uses into `r`, then gives it `user` assembled for them as they
// are stored, failing the test otherwise.
inline void program_for(rt::Renderer& r, const std::string& user, compiler::ProgramInterface iface,
                        bool ray_tables = false) {
  DiagnosticList d;
  std::optional<std::map<int, stdlib::LightFieldLayout>> layouts =
      r.prepare_lightfields(iface.lightfields_used, d);
  ASSERT_TRUE(layouts) << render_human(d.all(), r.sources());
  iface.lightfield_layouts = *layouts;
  const std::string glsl = assemble(user, iface.lightfields_used, iface.num_cameras, ray_tables, &*layouts);
  ASSERT_TRUE(r.set_program_glsl(glsl, std::move(iface), d)) << render_human(d.all(), r.sources());
}

// A host framebuffer of W×H RGBA32F texels, cleared to a colour LightShop never produces.
struct HostTarget {
  static constexpr int W = 48, H = 40;
  const rt::Gl& gl;
  unsigned texture = 0, fbo = 0;
  explicit HostTarget(const rt::Gl& g) : gl(g) {
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, W, H);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  }
  ~HostTarget() {
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteTextures(1, &texture);
  }
  void clear() {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.Viewport(0, 0, W, H);
    gl.ClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  std::vector<float> read() {  // rows bottom-up
    std::vector<float> px(static_cast<size_t>(W) * H * 4);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, px.data());
    return px;
  }
};

// A pinhole (or thin-lens) camera whose image plane is the light field's st rectangle.
inline scene::Camera camera_on_st(const lf::Geometry& g, scene::Vec3 position) {
  scene::Camera c;
  const auto& t = g.two_plane;
  c.position = position;
  c.lower_left = {t.st_min.x, t.st_min.y, t.st_z};
  c.right = {t.st_max.x - t.st_min.x, 0, 0};
  c.up = {0, t.st_max.y - t.st_min.y, 0};
  return c;
}

// Position of view (col, row) on the uv plane.
inline scene::Vec3 view_position(const lf::Geometry& g, int col, int row) {
  const auto& t = g.two_plane;
  return {t.uv_min.x + col * (t.uv_max.x - t.uv_min.x) / (g.cols - 1),
          t.uv_max.y - row * (t.uv_max.y - t.uv_min.y) / (g.rows - 1), t.uv_z};
}

// A deterministic, asymmetric test light field (rgba8, premultiplied): every texel differs
// between views and positions, with alpha varying too.
inline lf::LightField pattern_lightfield(int cols, int rows, int w, int h) {
  lf::Geometry g;
  g.cols = cols;
  g.rows = rows;
  lf::LightField l(g, lf::Content::color, lf::Encoding::rgba8, w, h);
  auto bytes = l.mutable_payload();
  size_t i = 0;
  for (int layer = 0; layer < cols * rows; ++layer)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        uint32_t v = static_cast<uint32_t>(layer * 7919 + y * 104729 + x * 1299709);
        v ^= v >> 13;
        v *= 0x5bd1e995u;
        v ^= v >> 15;
        uint8_t a = static_cast<uint8_t>(128 + (v & 127));
        // Premultiplied in linear light, stored sRGB-encoded: channel <= alpha in linear terms.
        lf::Rgba c{static_cast<float>((v >> 8) & 255) / 255.0f, static_cast<float>((v >> 16) & 255) / 255.0f,
                   static_cast<float>((v >> 24) & 255) / 255.0f, a / 255.0f};
        c.r *= c.a;
        c.g *= c.a;
        c.b *= c.a;
        uint8_t out[4];
        lf::encode_premultiplied_srgb8(c, out);
        for (int k = 0; k < 4; ++k) bytes[i++] = static_cast<std::byte>(out[k]);
      }
  return l;
}

inline lf::Ray to_lf(const scene::Vec3& p, const scene::Vec3& d) {
  return {{p[0], p[1], p[2]}, {d[0], d[1], d[2]}};
}

// The camera ray of docs/scene-format.md, computed independently of camera.glsl (double precision).
inline lf::Ray camera_ray(const scene::CameraFrame& f, double px, double py, int width, int height,
                          double a = 0, double b = 0) {
  auto add = [](scene::Vec3 x, scene::Vec3 y, double s) {
    return scene::Vec3{x[0] + s * y[0], x[1] + s * y[1], x[2] + s * y[2]};
  };
  auto len = [](scene::Vec3 x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
  scene::Vec3 P = add(add(f.lower_left, f.right, px / width), f.up, py / height);
  scene::Vec3 n{f.right[1] * f.up[2] - f.right[2] * f.up[1], f.right[2] * f.up[0] - f.right[0] * f.up[2],
                f.right[0] * f.up[1] - f.right[1] * f.up[0]};
  double nl = len(n);
  scene::Vec3 toP = add(P, f.position, -1);
  double image_distance = std::abs((toP[0] * n[0] + toP[1] * n[1] + toP[2] * n[2]) / nl);
  scene::Vec3 F = add(f.position, toP, f.focal_distance / image_distance);
  scene::Vec3 L = add(add(f.position, f.right, a * f.lens_width / 2 / len(f.right)), f.up,
                      b * f.lens_height / 2 / len(f.up));
  scene::Vec3 d = add(F, L, -1);
  double dl = len(d);
  return to_lf(L, {d[0] / dl, d[1] / dl, d[2] / dl});
}

struct Difference {
  double max = 0;
  double mean = 0;
  double psnr = 0;
};

inline Difference compare(const rt::Image& image, const std::vector<float>& expected) {
  Difference d;
  double sum = 0, sq = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    double e = std::abs(static_cast<double>(image.rgba[i]) - expected[i]);
    d.max = std::max(d.max, e);
    sum += e;
    sq += e * e;
  }
  d.mean = sum / static_cast<double>(expected.size());
  double mse = sq / static_cast<double>(expected.size());
  d.psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : 999;
  return d;
}

inline std::filesystem::path data_folder() {
  if (const char* env = std::getenv("LIGHTSHOP_DATA")) return env;
  return LIGHTSHOP_DEFAULT_DATA;
}

}  // namespace lightshop::test
