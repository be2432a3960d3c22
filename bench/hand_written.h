#pragma once
// The hand-written refocus shader the benchmarks compare LightShop with (refocus_bench,
// compile_bench): what a GLSL programmer writes for the paper's loop without LightShop, and the
// interface it implements (docs/glsl-interface.md) for a two-plane light field seen through a
// thin-lens camera.
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/scene/scene.h"

namespace lightshop::bench {

// The baseline: what a GLSL programmer writes for this job without LightShop. Plain uniforms,
// per-pixel focal point, the 2×2 views and their bilinear fetches, border views skipped.
inline const char* kHandWrittenRefocus = R"(#version 450
uniform sampler2DArray ls_lf_tex_0;
uniform vec2 resolution;
uniform vec3 camPos;
uniform vec3 lowerLeft;
uniform vec3 rightVec;
uniform vec3 upVec;
uniform vec2 lensSize;
uniform float focalDistance;
uniform vec4 uvRect;
uniform vec4 stRect;
uniform vec2 planeZ;
uniform ivec2 grid;
uniform int lensSide;
out vec4 fragColor;

void main() {
  vec2 xy = gl_FragCoord.xy / resolution;
  vec3 P = lowerLeft + xy.x * rightVec + xy.y * upVec;
  vec3 n = normalize(cross(rightVec, upVec));
  float imageDistance = abs(dot(lowerLeft - camPos, n));
  vec3 F = camPos + (P - camPos) * (focalDistance / imageDistance);
  vec3 rHat = normalize(rightVec);
  vec3 uHat = normalize(upVec);
  vec4 sum = vec4(0.0);
  for (int j = 0; j < lensSide; ++j) {
    for (int i = 0; i < lensSide; ++i) {
      vec2 l = (vec2(float(i), float(j)) + 0.5) / float(lensSide) * 2.0 - 1.0;
      vec3 L = camPos + l.x * 0.5 * lensSize.x * rHat + l.y * 0.5 * lensSize.y * uHat;
      vec3 d = normalize(F - L);
      vec2 uv = L.xy + (planeZ.x - L.z) / d.z * d.xy;
      vec2 st = L.xy + (planeZ.y - L.z) / d.z * d.xy;
      vec2 view = vec2((uv.x - uvRect.x) / (uvRect.z - uvRect.x) * float(grid.x - 1),
                       (uvRect.w - uv.y) / (uvRect.w - uvRect.y) * float(grid.y - 1));
      vec2 tc = vec2((st.x - stRect.x) / (stRect.z - stRect.x), (stRect.w - st.y) / (stRect.w - stRect.y));
      vec2 v0 = floor(view);
      vec2 f = view - v0;
      for (int b = 0; b < 2; ++b) {
        for (int a = 0; a < 2; ++a) {
          ivec2 v = ivec2(v0) + ivec2(a, b);
          if (v.x < 0 || v.y < 0 || v.x >= grid.x || v.y >= grid.y) continue;
          float w = (a == 1 ? f.x : 1.0 - f.x) * (b == 1 ? f.y : 1.0 - f.y);
          sum += w * texture(ls_lf_tex_0, vec3(tc, float(v.y * grid.x + v.x)));
        }
      }
    }
  }
  fragColor = sum / float(lensSide * lensSide);
}
)";

inline compiler::UniformInfo uniform(const std::string& name, std::vector<double> value,
                                     bool integer = false) {
  compiler::UniformInfo u;
  u.name = u.glsl_name = name;
  u.components = static_cast<int>(value.size());
  u.is_integer = integer;
  u.type = integer ? "LtInt" : "LtFloat";
  u.default_value = std::move(value);
  return u;
}

// The uniforms of kHandWrittenRefocus for camera frame `f` on geometry `tp` (`cols`×`rows` views),
// drawn `width`×`height`; `lensSide` starts at 1.
inline compiler::ProgramInterface hand_written_interface(const lightfield::TwoPlane& tp,
                                                         const scene::CameraFrame& f, int cols, int rows,
                                                         int width, int height) {
  compiler::ProgramInterface bi;
  bi.lightfields_used = {0};
  bi.uniforms = {uniform("resolution", {double(width), double(height)}),
                 uniform("camPos", {f.position[0], f.position[1], f.position[2]}),
                 uniform("lowerLeft", {f.lower_left[0], f.lower_left[1], f.lower_left[2]}),
                 uniform("rightVec", {f.right[0], f.right[1], f.right[2]}),
                 uniform("upVec", {f.up[0], f.up[1], f.up[2]}),
                 uniform("lensSize", {f.lens_width, f.lens_height}),
                 uniform("focalDistance", {f.focal_distance}),
                 uniform("uvRect", {tp.uv_min.x, tp.uv_min.y, tp.uv_max.x, tp.uv_max.y}),
                 uniform("stRect", {tp.st_min.x, tp.st_min.y, tp.st_max.x, tp.st_max.y}),
                 uniform("planeZ", {tp.uv_z, tp.st_z}),
                 uniform("grid", {double(cols), double(rows)}, true),
                 uniform("lensSide", {1.0}, true)};
  return bi;
}

}  // namespace lightshop::bench
