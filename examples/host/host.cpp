// A host OpenGL program with light-field objects: the paper's game integration (its Vega Strike
// demo), small. A ground plane, moving cubes and a flying camera are ordinary polygons; two light
// fields are drawn into the same framebuffer through LightShop's C API (lightshop.h) as 3D
// billboards, depth-tested against the polygons both ways. With a third light field with depth
// (`lsfield synth refocus`: three cards), a cube is pushed half into its nearest card, and the
// light fields write their depth per pixel (LiDepthWrite), so the card cuts the cube where they
// meet rather than at the billboard's one plane.
//
//   host STATUE.lsf FLOWER.lsf [CARDS.lsf]           a window: WASD/arrows fly, Q/E up/down,
//                                                   L toggles the light fields, Esc quits
//   host STATUE.lsf FLOWER.lsf --bench 120          frame times with and without light fields
//   host STATUE.lsf FLOWER.lsf [CARDS.lsf] --probe OUT
//                                                   frames of the fixed test layout as PAM files
//                                                   (what tests/host reads): OUT-polygons.pam,
//                                                   OUT-lightfields.pam, OUT-both.pam, and the same
//                                                   half-size view at two viewport origins,
//                                                   OUT-corner.pam and OUT-inset.pam; with CARDS,
//                                                   the pushed cube with per-pixel depth
//                                                   (OUT-pushed.pam), at the billboard's plane
//                                                   (OUT-pushed-plane.pam), and the layout's
//                                                   numbers (OUT-pushed.txt)
//
// What it takes to embed LightShop, as the code below does:
//   1. LiInit(glfwGetProcAddress) once the host's context is current.
//   2. One camera that follows the host's: its inverse view-projection and eye, every frame.
//   3. One light field per object (LiLightField, LiAttributeLF "translate"/"scale"/...), and one
//      program that samples a run-time id (`uniform LtInt object`), so switching objects is a
//      uniform, not a recompilation.
//   4. Per object and frame: its screen rectangle (the projected corners of its st rectangle) and
//      its depth (the projected centre), then LiDraw after the opaque polygons, with blending for
//      premultiplied colour.
//   5. For occlusion per pixel, LiDepthWrite(1): each LiDraw writes the light field's own depth,
//      projected with the camera's inverse_view_projection inverted (the host's projection).
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "lightshop/runtime/lightshop.h"

// The GL entry points this program uses, loaded through GLFW (no loader library).
#define HOST_GL(X)                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                 \
  X(PFNGLCLEARPROC, Clear)                           \
  X(PFNGLENABLEPROC, Enable)                         \
  X(PFNGLDISABLEPROC, Disable)                       \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                   \
  X(PFNGLDEPTHMASKPROC, DepthMask)                   \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                   \
  X(PFNGLVIEWPORTPROC, Viewport)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)             \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)             \
  X(PFNGLCOMPILESHADERPROC, CompileShader)           \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)               \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)           \
  X(PFNGLATTACHSHADERPROC, AttachShader)             \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)               \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)     \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                 \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)       \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)       \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                 \
  X(PFNGLREADPIXELSPROC, ReadPixels)                 \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)               \
  X(PFNGLFINISHPROC, Finish)

namespace gl {
#define HOST_GL_DECLARE(type, name) type name = nullptr;
HOST_GL(HOST_GL_DECLARE)
#undef HOST_GL_DECLARE
bool load() {
#define HOST_GL_LOAD(type, name)                                             \
  name = reinterpret_cast<type>(glfwGetProcAddress("gl" #name));             \
  if (!name) {                                                               \
    std::fprintf(stderr, "host: error: the GL context lacks gl%s\n", #name); \
    return false;                                                            \
  }
  HOST_GL(HOST_GL_LOAD)
#undef HOST_GL_LOAD
  return true;
}
}  // namespace gl

namespace {

// ------------------------------------------------------------------ small linear algebra
// Column-major 4×4, as GL keeps matrices.
using Mat4 = std::array<float, 16>;
struct Vec3 {
  float x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(Vec3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 normalize(Vec3 a) {
  return a * (1.0f / std::sqrt(dot(a, a)));
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}

Mat4 perspective(float fovy_degrees, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(fovy_degrees * 3.14159265f / 360.0f);
  Mat4 m{};
  m[0] = t / aspect;
  m[5] = t;
  m[10] = (f + n) / (n - f);
  m[11] = -1;
  m[14] = 2 * f * n / (n - f);
  return m;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 f = normalize(target - eye), s = normalize(cross(f, up)), u = cross(s, f);
  return {s.x, u.x, -f.x, 0, s.y,          u.y,          -f.y,        0,
          s.z, u.z, -f.z, 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 model(Vec3 at, float size, float angle) {
  const float c = std::cos(angle) * size, s = std::sin(angle) * size;
  return {c, 0, -s, 0, 0, size, 0, 0, s, 0, c, 0, at.x, at.y, at.z, 1};
}

// General inverse (cofactors), for the inverse view-projection LightShop's camera takes.
Mat4 inverse(const Mat4& m) {
  Mat4 inv;
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
           m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] -
           m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
           m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] -
            m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] -
           m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
           m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
           m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
            m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
           m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
           m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
            m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
            m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
           m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
           m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
            m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
            m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  for (float& x : inv) x /= det;
  return inv;
}

// Clip coordinates of a world point.
std::array<float, 4> project(const Mat4& m, Vec3 p) {
  std::array<float, 4> r{};
  for (int row = 0; row < 4; ++row) r[row] = m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row];
  return r;
}

// ------------------------------------------------------------------ the polygons
// Cubes and the ground are generated from gl_VertexID: no vertex buffers to manage.
const char* kVertex = R"(#version 450
uniform mat4 view_projection;
uniform mat4 model;
uniform int shape;  // 0 cube (36 vertices), 1 ground (6)
out vec3 world;
out vec3 normal;
const vec3 corners[8] = vec3[](vec3(-1,-1,-1), vec3(1,-1,-1), vec3(1,1,-1), vec3(-1,1,-1),
                               vec3(-1,-1,1), vec3(1,-1,1), vec3(1,1,1), vec3(-1,1,1));
const int faces[36] = int[](0,2,1, 0,3,2,  4,5,6, 4,6,7,  0,1,5, 0,5,4,  3,6,2, 3,7,6,  0,4,7, 0,7,3,  1,2,6, 1,6,5);
const vec3 normals[6] = vec3[](vec3(0,0,-1), vec3(0,0,1), vec3(0,-1,0), vec3(0,1,0), vec3(-1,0,0), vec3(1,0,0));
void main() {
  vec3 p;
  vec3 n;
  if (shape == 0) {
    p = corners[faces[gl_VertexID]] * 0.5;
    n = normals[gl_VertexID / 6];
  } else {
    const vec2 q[6] = vec2[](vec2(-1,-1), vec2(1,-1), vec2(1,1), vec2(-1,-1), vec2(1,1), vec2(-1,1));
    p = vec3(q[gl_VertexID].x, 0.0, -q[gl_VertexID].y) * 20.0;
    n = vec3(0, 1, 0);
  }
  world = (model * vec4(p, 1.0)).xyz;
  normal = mat3(model) * n;
  gl_Position = view_projection * vec4(world, 1.0);
}
)";

const char* kFragment = R"(#version 450
uniform vec3 color;
uniform int shape;
in vec3 world;
in vec3 normal;
out vec4 out_color;
void main() {
  vec3 c = color;
  if (shape == 1) c *= (int(floor(world.x * 2.0) + floor(world.z * 2.0)) & 1) == 0 ? 1.0 : 0.8;
  float light = 0.35 + 0.65 * max(dot(normalize(normal), normalize(vec3(0.4, 1.0, 0.6))), 0.0);
  out_color = vec4(c * (shape == 1 ? 1.0 : light), 1.0);
}
)";

unsigned compile(unsigned stage, const char* text) {
  unsigned s = gl::CreateShader(stage);
  gl::ShaderSource(s, 1, &text, nullptr);
  gl::CompileShader(s);
  int ok = 0;
  gl::GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl::GetShaderInfoLog(s, sizeof log, nullptr, log);
    std::fprintf(stderr, "host: error: shader: %s\n", log);
    std::exit(1);
  }
  return s;
}

struct Cube {
  Vec3 at;
  float size;
  Vec3 color;
};

// The cubes at time t: two fixed ones that the test layout needs (red in front of the statue,
// green behind the flower) and three that move.
std::vector<Cube> cubes(double t) {
  const float s = static_cast<float>(t);
  return {
      {{-0.55f, -0.15f, 0.05f}, 0.3f, {0.9f, 0.1f, 0.1f}},  // red: in front of the statue's plane
      {{0.6f, 0.05f, -1.2f}, 0.45f, {0.1f, 0.85f, 0.15f}},  // green: behind the flower's plane
      {{std::sin(s) * 2.0f, -0.25f, -2.5f + std::cos(s) * 0.8f}, 0.5f, {0.95f, 0.7f, 0.1f}},
      {{-2.2f, -0.25f + 0.3f * std::sin(2 * s), -1.5f}, 0.5f, {0.2f, 0.4f, 0.95f}},
      {{2.4f, 0.1f, -0.5f + std::sin(0.7f * s)}, 0.4f, {0.8f, 0.3f, 0.9f}},
  };
}

// ------------------------------------------------------------------ the light-field objects
struct Object {
  const char* path;
  Vec3 at;      // where the light field's local origin goes
  float scale;  // of its local frame
};

// Local geometry of the synthetic light fields (docs/lightfield-format.md defaults): the st
// rectangle [-1, 1]² at z = -1, where the figures stand.
Vec3 local_to_world(const Object& o, Vec3 p) {
  return o.at + p * o.scale;
}

// A run-time light-field id, so one program serves every object (a uniform, not a recompile).
const char* kProgram =
    "uniform LtInt object = 0;\n"
    "LtColor main(LtVec2 p) { return LiSampleLF(object, LiGetRay(0, p, LtVec2(0, 0))); }\n";

// The pushed cube: the cards light field placed here, a cube half through its nearest card
// (synth refocus's card at local (-0.45, 0.35, -0.7), half-size 0.3, facing z), and the probe's
// camera close in front of it.
constexpr Vec3 kCardsAt{-1.8f, 0.05f, -1.2f};
constexpr float kCardsScale = 0.45f;
constexpr Vec3 kPushedCube{-1.8f - 0.45f * 0.45f, 0.05f + 0.45f * 0.35f, -1.2f - 0.45f * 0.7f};
constexpr float kPushedSize = 0.16f, kPushedAngle = 0.1f;
constexpr Vec3 kPushedEye{-1.125f, 0.275f, -0.75f};
constexpr float kPushedFovy = 30.0f;

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  float depth = 0;
  bool visible = false;
};

// The object's billboard: the bounds of its st rectangle's projected corners (in the viewport,
// from its lower-left corner), at the depth of the rectangle's centre.
Rect billboard(const Object& o, const Mat4& view_projection, int vw, int vh) {
  Rect r;
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (Vec3 corner : {Vec3{-1, -1, -1}, Vec3{1, -1, -1}, Vec3{1, 1, -1}, Vec3{-1, 1, -1}}) {
    auto c = project(view_projection, local_to_world(o, corner));
    if (c[3] <= 1e-4f) return {0, 0, vw, vh, -1.0f, true};  // a corner behind the eye: the whole view
    x0 = std::min(x0, c[0] / c[3]), x1 = std::max(x1, c[0] / c[3]);
    y0 = std::min(y0, c[1] / c[3]), y1 = std::max(y1, c[1] / c[3]);
  }
  auto centre = project(view_projection, local_to_world(o, {0, 0, -1}));
  r.depth = centre[2] / centre[3];
  r.x = std::max(0, static_cast<int>(std::floor((x0 * 0.5f + 0.5f) * vw)));
  r.y = std::max(0, static_cast<int>(std::floor((y0 * 0.5f + 0.5f) * vh)));
  int xe = std::min(vw, static_cast<int>(std::ceil((x1 * 0.5f + 0.5f) * vw)));
  int ye = std::min(vh, static_cast<int>(std::ceil((y1 * 0.5f + 0.5f) * vh)));
  r.w = xe - r.x;
  r.h = ye - r.y;
  r.visible = r.w > 0 && r.h > 0 && r.depth > -1 && r.depth < 1;
  return r;
}

struct Host {
  GLFWwindow* window = nullptr;
  int cards = -1;  // the cards' light-field id, when given
  unsigned program = 0, vao = 0;
  int loc_vp = -1, loc_model = -1, loc_color = -1, loc_shape = -1;
  std::vector<Object> objects;
  Vec3 eye{0, 0.25f, 3.2f};
  float yaw = 0, pitch = -0.05f;  // radians; yaw 0 looks down -z
};

bool check(int result, const char* what) {
  if (result < 0) std::fprintf(stderr, "host: error: %s: %s\n", what, LiGetError());
  return result >= 0;
}

// One frame into the current viewport (vx, vy, vw, vh): polygons, then the light fields.
bool draw_frame(Host& h, double t, int vx, int vy, int vw, int vh, bool polygons, bool lightfields,
                bool with_cards = true) {
  gl::Viewport(vx, vy, vw, vh);
  const Vec3 forward{std::sin(h.yaw) * std::cos(h.pitch), std::sin(h.pitch),
                     -std::cos(h.yaw) * std::cos(h.pitch)};
  const Mat4 view = look_at(h.eye, h.eye + forward, {0, 1, 0});
  const Mat4 projection = perspective(50.0f, static_cast<float>(vw) / vh, 0.1f, 50.0f);
  const Mat4 vp = multiply(projection, view);
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  if (polygons) {
    gl::UseProgram(h.program);
    gl::BindVertexArray(h.vao);
    gl::UniformMatrix4fv(h.loc_vp, 1, GL_FALSE, vp.data());
    const Mat4 ground = model({0, -0.6f, 0}, 1, 0);
    gl::UniformMatrix4fv(h.loc_model, 1, GL_FALSE, ground.data());
    const float grey[3] = {0.55f, 0.55f, 0.5f};
    gl::Uniform3fv(h.loc_color, 1, grey);
    gl::Uniform1i(h.loc_shape, 1);
    gl::DrawArrays(GL_TRIANGLES, 0, 6);
    gl::Uniform1i(h.loc_shape, 0);
    int i = 0;
    std::vector<Cube> all = cubes(t);
    if (h.cards >= 0 && with_cards) all.push_back({kPushedCube, kPushedSize, {0.1f, 0.85f, 0.15f}});
    for (const Cube& c : all) {
      const bool pushed = i >= static_cast<int>(cubes(t).size());
      const Mat4 m =
          model(c.at, c.size, pushed ? kPushedAngle : static_cast<float>(t) * 0.6f + static_cast<float>(i));
      ++i;
      gl::UniformMatrix4fv(h.loc_model, 1, GL_FALSE, m.data());
      const float color[3] = {c.color.x, c.color.y, c.color.z};
      gl::Uniform3fv(h.loc_color, 1, color);
      gl::DrawArrays(GL_TRIANGLES, 0, 36);
    }
  }
  if (!lightfields) return true;
  // LightShop's camera is the host's: its inverse view-projection (the near plane becomes the
  // image plane) and its eye.
  const Mat4 inv = inverse(vp);
  const float eye[3] = {h.eye.x, h.eye.y, h.eye.z};
  if (!check(LiAttributeCam(0, "inverse_view_projection", inv.data(), 16), "camera")) return false;
  if (!check(LiAttributeCam(0, "position", eye, 3), "camera")) return false;
  // Premultiplied colour over the scene; depth-tested against the polygons, after them, far to near.
  gl::Enable(GL_BLEND);
  gl::BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  std::vector<std::pair<Rect, int>> order;
  for (size_t k = 0; k < h.objects.size(); ++k)
    if (static_cast<int>(k) != h.cards || with_cards)
      order.push_back({billboard(h.objects[k], vp, vw, vh), static_cast<int>(k)});
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first.depth > b.first.depth; });
  for (const auto& [rect, k] : order) {
    if (!rect.visible) continue;
    const float id = static_cast<float>(k);
    if (!check(LiUniform("object", &id, 1), "uniform")) return false;
    if (!check(LiDraw(rect.x, rect.y, rect.w, rect.h, rect.depth), "LiDraw")) return false;
  }
  gl::Disable(GL_BLEND);
  return true;
}

// The probe's pushed cube: the cube, then the cards over the whole viewport, from a camera close
// in front, with the light field's depth per pixel or (per_pixel false) at its billboard's plane.
bool draw_pushed(Host& h, int vw, int vh, bool per_pixel) {
  gl::Viewport(0, 0, vw, vh);
  const Mat4 vp = multiply(perspective(kPushedFovy, static_cast<float>(vw) / vh, 0.1f, 50.0f),
                           look_at(kPushedEye, kPushedCube, {0, 1, 0}));
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::UseProgram(h.program);
  gl::BindVertexArray(h.vao);
  gl::UniformMatrix4fv(h.loc_vp, 1, GL_FALSE, vp.data());
  gl::Uniform1i(h.loc_shape, 0);
  const Mat4 m = model(kPushedCube, kPushedSize, kPushedAngle);
  gl::UniformMatrix4fv(h.loc_model, 1, GL_FALSE, m.data());
  const float green[3] = {0.1f, 0.85f, 0.15f};
  gl::Uniform3fv(h.loc_color, 1, green);
  gl::DrawArrays(GL_TRIANGLES, 0, 36);
  const Mat4 inv = inverse(vp);
  const float eye[3] = {kPushedEye.x, kPushedEye.y, kPushedEye.z};
  if (!check(LiAttributeCam(0, "inverse_view_projection", inv.data(), 16), "camera") ||
      !check(LiAttributeCam(0, "position", eye, 3), "camera") ||
      !check(LiDepthWrite(per_pixel ? 1 : 0), "LiDepthWrite"))
    return false;
  gl::Enable(GL_BLEND);
  gl::BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const float id = static_cast<float>(h.cards);
  const Rect r = billboard(h.objects[static_cast<size_t>(h.cards)], vp, vw, vh);
  const bool ok =
      check(LiUniform("object", &id, 1), "uniform") && check(LiDraw(0, 0, vw, vh, r.depth), "LiDraw");
  gl::Disable(GL_BLEND);
  return ok && check(LiDepthWrite(0), "LiDepthWrite");
}

// Writes the back buffer's RGBA as a PAM file (P7, top row first): 8-bit, no library needed.
bool write_pam(const std::string& path, int w, int h) {
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  std::ofstream out(path, std::ios::binary);
  out << "P7\nWIDTH " << w << "\nHEIGHT " << h << "\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n";
  for (int y = h - 1; y >= 0; --y)
    out.write(reinterpret_cast<const char*>(&px[static_cast<size_t>(y) * w * 4]), w * 4);
  return static_cast<bool>(out);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

int usage() {
  std::fprintf(
      stderr,
      "usage: host STATUE.lsf FLOWER.lsf [CARDS.lsf] [--size WxH] [--bench FRAMES | --probe OUT | --frames "
      "N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  std::string probe;
  int bench = 0, frames = 0, width = 640, height = 400;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--bench" && i + 1 < argc)
      bench = std::atoi(argv[++i]);
    else if (a == "--frames" && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (a == "--probe" && i + 1 < argc)
      probe = argv[++i];
    else if (a == "--size" && i + 1 < argc && std::sscanf(argv[++i], "%dx%d", &width, &height) == 2)
      continue;
    else if (!a.empty() && a[0] == '-')
      return usage();
    else
      paths.push_back(a);
  }
  if (paths.size() < 2 || paths.size() > 3 || width < 16 || height < 16 || width > 4096 || height > 4096)
    return usage();

  if (!glfwInit()) {
    std::fprintf(stderr, "host: error: GLFW cannot start (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_ALPHA_BITS, 8);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  Host h;
  h.window = glfwCreateWindow(width, height, "LightShop in a host program", nullptr, nullptr);
  if (!h.window) {
    std::fprintf(stderr, "host: error: no OpenGL 4.5 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(h.window);
  glfwSwapInterval(0);
  if (!gl::load()) return 1;
  h.program = gl::CreateProgram();
  gl::AttachShader(h.program, compile(GL_VERTEX_SHADER, kVertex));
  gl::AttachShader(h.program, compile(GL_FRAGMENT_SHADER, kFragment));
  gl::LinkProgram(h.program);
  h.loc_vp = gl::GetUniformLocation(h.program, "view_projection");
  h.loc_model = gl::GetUniformLocation(h.program, "model");
  h.loc_color = gl::GetUniformLocation(h.program, "color");
  h.loc_shape = gl::GetUniformLocation(h.program, "shape");
  gl::GenVertexArrays(1, &h.vao);

  // LightShop on the host's context: one camera, the objects, one program.
  if (!check(LiInit(reinterpret_cast<LiGetProcAddress>(glfwGetProcAddress)), "LiInit")) return 1;
  LiCamera();
  h.objects = {{paths[0].c_str(), {-0.55f, 0.05f, 0.0f}, 0.45f},
               {paths[1].c_str(), {0.6f, 0.05f, 0.0f}, 0.45f}};
  if (paths.size() == 3) {
    h.cards = static_cast<int>(h.objects.size());
    h.objects.push_back({paths[2].c_str(), kCardsAt, kCardsScale});
  }
  for (const Object& o : h.objects) {
    int id = LiLightField(o.path);
    const float at[3] = {o.at.x, o.at.y, o.at.z}, clamp = 1;
    if (!check(id, o.path) || !check(LiAttributeLF(id, "scale", &o.scale, 1), "scale") ||
        !check(LiAttributeLF(id, "translate", at, 3), "translate") ||
        !check(LiAttributeLF(id, "wrap", &clamp, 1), "wrap"))
      return 1;
  }
  if (!check(LiProgram(kProgram), "LiProgram")) return 1;

  int fw = 0, fh = 0;
  glfwGetFramebufferSize(h.window, &fw, &fh);
  auto clear = [&](float alpha) {
    gl::Viewport(0, 0, fw, fh);
    gl::ClearColor(0.45f * alpha, 0.65f * alpha, 0.9f * alpha, alpha);
    gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  };

  int status = 0;
  if (!probe.empty()) {
    // The test layout at t = 0: polygons alone, light fields alone (over transparent black, so
    // alpha is their coverage), and both; a picture-in-picture viewport checks the origin too.
    struct Pass {
      const char* name;
      bool polygons, lightfields;
      int vx, vy, vw, vh;
    };
    // The last two: the same half-size view at the window's origin and a quarter in from it.
    for (Pass p :
         {Pass{"polygons", true, false, 0, 0, fw, fh}, Pass{"lightfields", false, true, 0, 0, fw, fh},
          Pass{"both", true, true, 0, 0, fw, fh}, Pass{"corner", true, true, 0, 0, fw / 2, fh / 2},
          Pass{"inset", true, true, fw / 4, fh / 4, fw / 2, fh / 2}}) {
      clear(p.polygons ? 1.0f : 0.0f);
      if (!draw_frame(h, 0.0, p.vx, p.vy, p.vw, p.vh, p.polygons, p.lightfields, false)) status = 1;
      gl::Finish();
      if (!write_pam(probe + "-" + p.name + ".pam", fw, fh)) {
        std::fprintf(stderr, "host: error: cannot write %s-%s.pam\n", probe.c_str(), p.name);
        status = 1;
      }
    }
    // The pushed cube, per pixel and at the billboard's plane, and where everything is.
    for (bool per_pixel : {true, false}) {
      if (h.cards < 0) break;
      clear(1.0f);
      if (!draw_pushed(h, fw, fh, per_pixel)) status = 1;
      gl::Finish();
      const std::string name = probe + (per_pixel ? "-pushed.pam" : "-pushed-plane.pam");
      if (!write_pam(name, fw, fh)) {
        std::fprintf(stderr, "host: error: cannot write %s\n", name.c_str());
        status = 1;
      }
    }
    if (h.cards >= 0) {
      std::ofstream out(probe + "-pushed.txt");
      out << "size " << fw << " " << fh << "\neye " << kPushedEye.x << " " << kPushedEye.y << " "
          << kPushedEye.z << "\ntarget " << kPushedCube.x << " " << kPushedCube.y << " " << kPushedCube.z
          << "\nfovy " << kPushedFovy << "\ncards " << kCardsAt.x << " " << kCardsAt.y << " " << kCardsAt.z
          << " " << kCardsScale << "\ncube " << kPushedCube.x << " " << kPushedCube.y << " " << kPushedCube.z
          << " " << kPushedSize << " " << kPushedAngle << "\n";
      if (!out) status = 1;
    }
  } else if (bench > 0) {
    // Frame time with and without the light fields, the same camera path; glFinish each frame so
    // the times are the frames' own.
    for (bool with : {false, true}) {
      std::vector<double> ms;
      for (int f = 0; f < bench; ++f) {
        const double t = f / 30.0;
        h.eye = {std::sin(static_cast<float>(t) * 0.5f) * 1.2f, 0.25f, 3.2f};
        h.yaw = -std::sin(static_cast<float>(t) * 0.5f) * 0.3f;
        auto start = std::chrono::steady_clock::now();
        clear(1.0f);
        if (!draw_frame(h, t, 0, 0, fw, fh, true, with)) status = 1;
        glfwSwapBuffers(h.window);
        gl::Finish();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        glfwPollEvents();
      }
      std::printf("frame_ms %s light fields: median=%.2f min=%.2f (%dx%d, %d frames)\n",
                  with ? "with" : "without", median(ms), *std::min_element(ms.begin(), ms.end()), fw, fh,
                  bench);
    }
  } else {
    // The game loop: fly with WASD/arrows, Q/E; L toggles the light fields. The light fields
    // occlude per pixel.
    if (!check(LiDepthWrite(1), "LiDepthWrite")) return 1;
    bool show = true, l_was_down = false;
    double last = glfwGetTime(), report = last;
    std::vector<double> ms;
    for (int f = 0; !glfwWindowShouldClose(h.window) && (frames == 0 || f < frames); ++f) {
      const double now = glfwGetTime();
      const float dt = static_cast<float>(now - last);
      last = now;
      auto down = [&](int key) { return glfwGetKey(h.window, key) == GLFW_PRESS; };
      if (down(GLFW_KEY_ESCAPE)) break;
      if (down(GLFW_KEY_LEFT)) h.yaw -= 1.2f * dt;
      if (down(GLFW_KEY_RIGHT)) h.yaw += 1.2f * dt;
      if (down(GLFW_KEY_UP)) h.pitch = std::min(1.2f, h.pitch + 0.8f * dt);
      if (down(GLFW_KEY_DOWN)) h.pitch = std::max(-1.2f, h.pitch - 0.8f * dt);
      const Vec3 forward{std::sin(h.yaw), 0, -std::cos(h.yaw)}, right{std::cos(h.yaw), 0, std::sin(h.yaw)};
      if (down(GLFW_KEY_W)) h.eye = h.eye + forward * (1.5f * dt);
      if (down(GLFW_KEY_S)) h.eye = h.eye - forward * (1.5f * dt);
      if (down(GLFW_KEY_D)) h.eye = h.eye + right * (1.5f * dt);
      if (down(GLFW_KEY_A)) h.eye = h.eye - right * (1.5f * dt);
      if (down(GLFW_KEY_E)) h.eye.y += 1.0f * dt;
      if (down(GLFW_KEY_Q)) h.eye.y -= 1.0f * dt;
      if (down(GLFW_KEY_L) && !l_was_down) show = !show;
      l_was_down = down(GLFW_KEY_L);
      clear(1.0f);
      if (!draw_frame(h, now, 0, 0, fw, fh, true, show)) {
        status = 1;
        break;
      }
      glfwSwapBuffers(h.window);
      ms.push_back(dt * 1000.0);
      if (now - report > 1.0) {
        char title[160];
        std::snprintf(title, sizeof title,
                      "LightShop in a host program: %.1f ms a frame (%s light fields; L toggles)", median(ms),
                      show ? "with" : "without");
        glfwSetWindowTitle(h.window, title);
        ms.clear();
        report = now;
      }
      glfwPollEvents();
    }
  }
  LiShutdown();
  glfwDestroyWindow(h.window);
  glfwTerminate();
  return status;
}
