#include "library.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace lightshop::interp {
namespace {

// LI_NO_DEPTH of library.def, as single precision holds it.
constexpr float kNoDepth = 1e30f;

// Every library function the interpreter implements, by its library.def name: the one list the
// operation codes and the name lookup are both made from (interp_test checks it against
// library.def).
#define LIGHTSHOP_INTERP_OPERATIONS(X) \
  /* Li functions */ \
  X(LiGetRay) X(LiWarpRay) X(LiWarpRayLookup) X(LiSampleLF) X(LiSampleDepth) X(LiOverByDepth) X(LiOver) X(LiIn) X(LiOut) X(LiAtop) X(LiXor) \
  X(LiPlus) X(LiTime) X(LiResolution) X(LiMouse) X(LiKeyDown) X(LiFrameIndex) X(LiFrameCount) X(LiRandom) \
  X(LiRandom2) X(LiLensSample) \
  /* angles and trigonometry */ \
  X(radians) X(degrees) X(sin) X(cos) X(tan) X(asin) X(acos) X(atan) X(sinh) X(cosh) X(tanh) X(asinh) \
  X(acosh) X(atanh) \
  /* exponentials */ \
  X(pow) X(exp) X(log) X(exp2) X(log2) X(sqrt) X(inversesqrt) \
  /* common */ \
  X(abs) X(sign) X(floor) X(trunc) X(round) X(roundEven) X(ceil) X(fract) X(mod) X(min) X(max) X(clamp) \
  X(mix) X(step) X(smoothstep) X(isnan) X(isinf) \
  /* geometry */ \
  X(length) X(distance) X(dot) X(cross) X(normalize) X(faceforward) X(reflect) X(refract) \
  /* matrices */ \
  X(matrixCompMult) X(outerProduct) X(transpose) X(determinant) X(inverse) \
  /* vector relations */ \
  X(lessThan) X(lessThanEqual) X(greaterThan) X(greaterThanEqual) X(equal) X(notEqual) X(any) X(all) X(not)

enum Op {
#define LIGHTSHOP_OP_CODE(name) op_##name,
  LIGHTSHOP_INTERP_OPERATIONS(LIGHTSHOP_OP_CODE)
#undef LIGHTSHOP_OP_CODE
};

const std::map<std::string, int, std::less<>>& op_names() {
  static const std::map<std::string, int, std::less<>> names = {
#define LIGHTSHOP_OP_NAME(name) {#name, op_##name},
      LIGHTSHOP_INTERP_OPERATIONS(LIGHTSHOP_OP_NAME)
#undef LIGHTSHOP_OP_NAME
  };
  return names;
}

// Lane k of `v`, broadcasting a scalar.
inline float fl(const Value& v, int k) { return v.type->is_scalar() ? v.lanes[0].f : v.lanes[k].f; }
inline int32_t il(const Value& v, int k) { return v.type->is_scalar() ? v.lanes[0].i : v.lanes[k].i; }

// stdlib/glsl/random.glsl, bit for bit: GLSL's unsigned arithmetic is modulo 2^32, as uint32_t's.
void pcg3d(uint32_t v[3]) {
  for (int k = 0; k < 3; ++k) v[k] = v[k] * 1664525u + 1013904223u;
  v[0] += v[1] * v[2];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  for (int k = 0; k < 3; ++k) v[k] ^= v[k] >> 16u;
  v[0] += v[1] * v[2];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
}

void random_words(const float pixel[2], int32_t index, uint32_t v[3]) {
  for (int k = 0; k < 2; ++k) {
    float f = std::clamp(std::floor(pixel[k]), -2147483520.0f, 2147483520.0f);
    if (std::isnan(f)) f = 0;
    v[k] = static_cast<uint32_t>(static_cast<int32_t>(f));
  }
  v[2] = static_cast<uint32_t>(index);
  pcg3d(v);
}

float lens_coordinate(uint32_t bits_value, int bits) {
  const float half_width = 1.0f / static_cast<float>(1 << bits);  // exact: a power of two
  return (static_cast<float>(bits_value) * 2.0f + 1.0f) * half_width - 1.0f;
}

void lens_sample(int32_t index, int32_t count, float out[2]) {
  const int bits = count >= 4096 ? 6 : count >= 1024 ? 5 : count >= 256 ? 4 : count >= 64 ? 3 : count >= 16 ? 2 : count >= 4 ? 1 : 0;
  const uint32_t cells = 1u << (2 * bits);
  const uint32_t c = static_cast<uint32_t>(index) & (cells - 1u);
  uint32_t r = 0;  // the 2b bits of c, reversed
  for (int i = 0; i < 2 * bits; ++i) r |= ((c >> i) & 1u) << (2 * bits - 1 - i);
  uint32_t x = 0, y = 0;
  for (int i = 0; i < bits; ++i) {
    x |= ((r >> (2 * i)) & 1u) << i;
    y |= ((r >> (2 * i + 1)) & 1u) << i;
  }
  out[0] = lens_coordinate(x, bits);
  out[1] = lens_coordinate(y, bits);
}

float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

float vdot(const Value& a, const Value& b) {
  const int n = a.type->components();
  float s = a.lanes[0].f * b.lanes[0].f;
  for (int k = 1; k < n; ++k) s += a.lanes[k].f * b.lanes[k].f;
  return s;
}

template <typename F>
Value per_float(const Value& r, int n, F&& f) {
  Value out = r;
  for (int k = 0; k < n; ++k) out.lanes[k].f = f(k);
  return out;
}

float smooth(float e0, float e1, float x) {
  float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// GLSL's min/max/clamp: the comparison decides, as the GLSL definitions (y < x ? y : x).
inline float fmin_glsl(float x, float y) { return y < x ? y : x; }
inline float fmax_glsl(float x, float y) { return x < y ? y : x; }

float det3(const float* m) {  // column-major 3x3
  return m[0] * (m[4] * m[8] - m[7] * m[5]) - m[3] * (m[1] * m[8] - m[7] * m[2]) + m[6] * (m[1] * m[5] - m[4] * m[2]);
}

// The 3x3 minor of a column-major 4x4 without column c and row r.
float minor4(const float* m, int c, int r) {
  float sub[9];
  int k = 0;
  for (int cc = 0; cc < 4; ++cc) {
    if (cc == c) continue;
    for (int rr = 0; rr < 4; ++rr) {
      if (rr == r) continue;
      sub[k++] = m[cc * 4 + rr];
    }
  }
  return det3(sub);
}

float det4(const float* m) {
  float d = 0;
  for (int c = 0; c < 4; ++c) {
    float cof = minor4(m, c, 0);
    d += ((c & 1) ? -1.0f : 1.0f) * m[c * 4] * cof;
  }
  return d;
}

void lanes_of(const Value& v, float* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = v.lanes[i].f;
}

Value ray_value(const compiler::Type* ray_type, const float pos[3], const float dir[3]) {
  Value r = make_value(ray_type);
  for (int i = 0; i < 3; ++i) {
    r.lanes[i].f = pos[i];
    r.lanes[3 + i].f = dir[i];
  }
  return r;
}

void transform(const std::array<double, 16>& m, const double in[3], double w, double out[3]) {
  for (int r = 0; r < 3; ++r) out[r] = m[r * 4] * in[0] + m[r * 4 + 1] * in[1] + m[r * 4 + 2] * in[2] + m[r * 4 + 3] * w;
}

// The ray in a light field's local frame, as the shader computes it (single precision in, the
// reference sampler's double precision after).
lightfield::Ray local_ray(const LightFieldInput& lf, const Value& ray) {
  double p[3] = {ray.lanes[0].f, ray.lanes[1].f, ray.lanes[2].f}, d[3] = {ray.lanes[3].f, ray.lanes[4].f, ray.lanes[5].f};
  double lp[3], ld[3];
  transform(lf.world_to_local, p, 1, lp);
  transform(lf.world_to_local, d, 0, ld);
  return {{lp[0], lp[1], lp[2]}, {ld[0], ld[1], ld[2]}};
}

Value get_ray(const compiler::BuiltinOverload& o, const std::vector<Value>& a, const LibraryContext& c) {
  const int camera = a[0].lanes[0].i;
  const float zero[3] = {0, 0, 0};
  if (camera < 0 || camera >= c.num_cameras) return ray_value(o.result, zero, zero);
  CameraInput fallback;
  const CameraInput& cam = camera < static_cast<int>(c.inputs.cameras.size()) ? c.inputs.cameras[camera] : fallback;
  const float x = a[1].lanes[0].f / static_cast<float>(c.inputs.width);
  const float y = a[1].lanes[1].f / static_cast<float>(c.inputs.height);
  const float lx = a[2].lanes[0].f, ly = a[2].lanes[1].f;
  float pos[3], dir[3];
  for (int i = 0; i < 3; ++i) {
    const float to_image = cam.lower_left[i] + x * cam.right[i] + y * cam.up[i] - cam.position[i];
    const float lens = lx * cam.lens_right[i] + ly * cam.lens_up[i];
    pos[i] = cam.position[i] + lens;
    dir[i] = to_image * cam.focal_scale - lens;
  }
  const float len = std::sqrt(dot3(dir, dir));
  for (float& d : dir) d = d / len;
  return ray_value(o.result, pos, dir);
}

Value sample_lf(const compiler::BuiltinOverload& o, const std::vector<Value>& a, const LibraryContext& c) {
  Value out = make_value(o.result);
  auto it = c.inputs.lightfields.find(a[0].lanes[0].i);
  if (it == c.inputs.lightfields.end() || !it->second.data ||
      it->second.data->content() != lightfield::Content::color)
    return out;
  lightfield::Rgba s = lightfield::sample(*it->second.data, local_ray(it->second, a[1]), it->second.sampling, it->second.wrap);
  out.lanes[0].f = s.r;
  out.lanes[1].f = s.g;
  out.lanes[2].f = s.b;
  out.lanes[3].f = s.a;
  return out;
}

// stdlib/glsl/sample_depth.glsl through the reference sampler: +infinity there is LI_NO_DEPTH.
Value sample_depth(const compiler::BuiltinOverload& o, const std::vector<Value>& a, const LibraryContext& c) {
  Value out = make_value(o.result);
  out.lanes[0].f = kNoDepth;
  auto it = c.inputs.lightfields.find(a[0].lanes[0].i);
  if (it == c.inputs.lightfields.end() || !it->second.data) return out;
  const double t = lightfield::sample_depth(*it->second.data, local_ray(it->second, a[1]), it->second.sampling,
                                            it->second.wrap);
  if (std::isfinite(t)) out.lanes[0].f = static_cast<float>(t);
  return out;
}

// stdlib/glsl/depth_compositing.glsl, comparison for comparison: the same adjacent swaps (only
// when the later depth is strictly nearer), then `over` from the back.
Value over_by_depth(const compiler::BuiltinOverload& o, const std::vector<Value>& a) {
  const size_t n = a.size() / 2;
  std::array<std::array<float, 4>, 4> col{};
  std::array<float, 4> depth{};
  for (size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 4; ++i) col[k][size_t(i)] = a[2 * k].lanes[i].f;
    depth[k] = a[2 * k + 1].lanes[0].f;
  }
  auto order = [&](size_t i) {
    if (depth[i + 1] < depth[i]) {
      std::swap(col[i], col[i + 1]);
      std::swap(depth[i], depth[i + 1]);
    }
  };
  for (size_t pass = n - 1; pass > 0; --pass)
    for (size_t i = 0; i < pass; ++i) order(i);
  std::array<float, 4> acc = col[n - 1];
  for (size_t k = n - 1; k-- > 0;) {
    const float alpha = col[k][3];
    for (int i = 0; i < 4; ++i) acc[size_t(i)] = col[k][size_t(i)] + (1.0f - alpha) * acc[size_t(i)];
  }
  Value out = make_value(o.result);
  for (int i = 0; i < 4; ++i) out.lanes[i].f = acc[size_t(i)];
  return out;
}

}  // namespace

bool sample_coordinates(const std::vector<Value>& a, const LibraryContext& c, float uvst[4]) {
  auto it = c.inputs.lightfields.find(a[0].lanes[0].i);
  if (it == c.inputs.lightfields.end() || !it->second.data ||
      it->second.data->content() != lightfield::Content::color ||
      it->second.data->geometry().parameterization != lightfield::Parameterization::two_plane)
    return false;
  const lightfield::TwoPlane& t = it->second.data->geometry().two_plane;
  const lightfield::Ray r = local_ray(it->second, a[1]);
  if (r.dir.z == 0) return false;
  const double tuv = (t.uv_z - r.pos.z) / r.dir.z, tst = (t.st_z - r.pos.z) / r.dir.z;
  uvst[0] = static_cast<float>(r.pos.x + tuv * r.dir.x);
  uvst[1] = static_cast<float>(r.pos.y + tuv * r.dir.y);
  uvst[2] = static_cast<float>(r.pos.x + tst * r.dir.x);
  uvst[3] = static_cast<float>(r.pos.y + tst * r.dir.y);
  return true;
}

namespace {

Value warp_lookup(const compiler::BuiltinOverload& o, const std::vector<Value>& a, const LibraryContext& c) {
  const float zero[3] = {0, 0, 0};
  auto it = c.inputs.lightfields.find(a[0].lanes[0].i);
  if (it == c.inputs.lightfields.end() || !it->second.data ||
      it->second.data->content() != lightfield::Content::ray_table)
    return ray_value(o.result, zero, zero);
  lightfield::RayLookup r = lightfield::lookup_ray(*it->second.data, local_ray(it->second, a[1]), it->second.sampling, it->second.wrap);
  if (r.valid < 0.5f) return ray_value(o.result, zero, zero);
  double p[3] = {r.ray.pos.x, r.ray.pos.y, r.ray.pos.z}, d[3] = {r.ray.dir.x, r.ray.dir.y, r.ray.dir.z};
  double wp[3], wd[3];
  transform(it->second.local_to_world, p, 1, wp);
  transform(it->second.local_to_world, d, 0, wd);
  const float pos[3] = {static_cast<float>(wp[0]), static_cast<float>(wp[1]), static_cast<float>(wp[2])};
  const float dir[3] = {static_cast<float>(wd[0]), static_cast<float>(wd[1]), static_cast<float>(wd[2])};
  return ray_value(o.result, pos, dir);
}

Value warp_ray(const compiler::BuiltinOverload& o, const std::vector<Value>& a) {
  const Value& m = a[0];
  const Value& r = a[1];
  float p[4], pos[3], dir[3];
  for (int row = 0; row < 4; ++row)
    p[row] = m.lanes[row].f * r.lanes[0].f + m.lanes[4 + row].f * r.lanes[1].f + m.lanes[8 + row].f * r.lanes[2].f +
             m.lanes[12 + row].f;
  for (int i = 0; i < 3; ++i) {
    pos[i] = p[i] / p[3];
    dir[i] = m.lanes[i].f * r.lanes[3].f + m.lanes[4 + i].f * r.lanes[4].f + m.lanes[8 + i].f * r.lanes[5].f;
  }
  return ray_value(o.result, pos, dir);
}

Value composite(int op, const compiler::BuiltinOverload& o, const std::vector<Value>& args) {
  Value out = make_value(o.result);
  const Value& a = args[0];
  const Value& b = args[1];
  const float aa = a.lanes[3].f, ba = b.lanes[3].f;
  for (int k = 0; k < 4; ++k) {
    const float x = a.lanes[k].f, y = b.lanes[k].f;
    float r = 0;
    switch (op) {
      case op_LiOver: r = x + (1.0f - aa) * y; break;
      case op_LiIn: r = ba * x; break;
      case op_LiOut: r = (1.0f - ba) * x; break;
      case op_LiAtop: r = ba * x + (1.0f - aa) * y; break;
      case op_LiXor: r = (1.0f - ba) * x + (1.0f - aa) * y; break;
      default: r = fmin_glsl(x + y, 1.0f); break;
    }
    out.lanes[k].f = r;
  }
  return out;
}

}  // namespace

bool implements_library_function(std::string_view name) { return library_op(name) >= 0; }

int library_op(std::string_view name) {
  auto it = op_names().find(name);
  return it == op_names().end() ? -1 : it->second;
}

void matrix_product(const Value& a, const Value& b, Value& out) {
  const int n = a.type->size;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) {
      float s = a.lanes[r].f * b.lanes[c * n].f;
      for (int k = 1; k < n; ++k) s += a.lanes[k * n + r].f * b.lanes[c * n + k].f;
      out.lanes[c * n + r].f = s;
    }
}

void matrix_times_vector(const Value& m, const Value& v, Value& out) {
  const int n = m.type->size;
  for (int r = 0; r < n; ++r) {
    float s = m.lanes[r].f * v.lanes[0].f;
    for (int k = 1; k < n; ++k) s += m.lanes[k * n + r].f * v.lanes[k].f;
    out.lanes[r].f = s;
  }
}

void vector_times_matrix(const Value& v, const Value& m, Value& out) {
  const int n = m.type->size;
  for (int c = 0; c < n; ++c) {
    float s = v.lanes[0].f * m.lanes[c * n].f;
    for (int k = 1; k < n; ++k) s += v.lanes[k].f * m.lanes[c * n + k].f;
    out.lanes[c].f = s;
  }
}

Value call_library(int op, const compiler::BuiltinOverload& o, const std::vector<Value>& a, const LibraryContext& c) {
  const compiler::Type* rt = o.result;
  Value r = make_value(rt);
  const int n = lane_count(rt);
  const bool ints = !a.empty() && a[0].type->base() == TypeKind::Int;
  auto unary = [&](float (*f)(float)) { return per_float(r, n, [&](int k) { return f(a[0].lanes[k].f); }); };
  switch (op) {
    case op_LiGetRay: return get_ray(o, a, c);
    case op_LiWarpRay: return warp_ray(o, a);
    case op_LiWarpRayLookup: return warp_lookup(o, a, c);
    case op_LiSampleLF: return sample_lf(o, a, c);
    case op_LiSampleDepth: return sample_depth(o, a, c);
    case op_LiOverByDepth: return over_by_depth(o, a);
    case op_LiOver: case op_LiIn: case op_LiOut: case op_LiAtop: case op_LiXor: case op_LiPlus: return composite(op, o, a);
    case op_LiTime: r.lanes[0].f = c.inputs.time; return r;
    case op_LiResolution:
      r.lanes[0].f = static_cast<float>(c.inputs.width);
      r.lanes[1].f = static_cast<float>(c.inputs.height);
      return r;
    case op_LiMouse:
      for (int k = 0; k < 4; ++k) r.lanes[k].f = c.inputs.mouse[k];
      return r;
    case op_LiFrameIndex: r.lanes[0].i = c.inputs.frame_index; return r;
    case op_LiFrameCount: r.lanes[0].i = c.inputs.frame_count; return r;
    case op_LiRandom: case op_LiRandom2: {
      const float pixel[2] = {a[0].lanes[0].f, a[0].lanes[1].f};
      uint32_t v[3];
      random_words(pixel, a[1].lanes[0].i, v);
      for (int k = 0; k < (op == op_LiRandom ? 1 : 2); ++k) r.lanes[k].f = static_cast<float>(v[k] >> 8u) * (1.0f / 16777216.0f);
      return r;
    }
    case op_LiLensSample: {
      float xy[2];
      lens_sample(a[0].lanes[0].i, a[1].lanes[0].i, xy);
      r.lanes[0].f = xy[0];
      r.lanes[1].f = xy[1];
      return r;
    }
    case op_LiKeyDown: {
      const int key = a[0].lanes[0].i;
      r.lanes[0].i = key >= 0 && key < 256 && ((c.inputs.keys[key / 32] >> (key % 32)) & 1u) ? 1 : 0;
      return r;
    }
    case op_radians: return per_float(r, n, [&](int k) { return a[0].lanes[k].f * 0.017453292519943295f; });
    case op_degrees: return per_float(r, n, [&](int k) { return a[0].lanes[k].f * 57.29577951308232f; });
    case op_sin: return unary([](float x) { return std::sin(x); });
    case op_cos: return unary([](float x) { return std::cos(x); });
    case op_tan: return unary([](float x) { return std::tan(x); });
    case op_asin: return unary([](float x) { return std::asin(x); });
    case op_acos: return unary([](float x) { return std::acos(x); });
    case op_atan:
      if (a.size() == 2) return per_float(r, n, [&](int k) { return std::atan2(a[0].lanes[k].f, a[1].lanes[k].f); });
      return unary([](float x) { return std::atan(x); });
    case op_sinh: return unary([](float x) { return std::sinh(x); });
    case op_cosh: return unary([](float x) { return std::cosh(x); });
    case op_tanh: return unary([](float x) { return std::tanh(x); });
    case op_asinh: return unary([](float x) { return std::asinh(x); });
    case op_acosh: return unary([](float x) { return std::acosh(x); });
    case op_atanh: return unary([](float x) { return std::atanh(x); });
    case op_pow: return per_float(r, n, [&](int k) { return std::pow(a[0].lanes[k].f, a[1].lanes[k].f); });
    case op_exp: return unary([](float x) { return std::exp(x); });
    case op_log: return unary([](float x) { return std::log(x); });
    case op_exp2: return unary([](float x) { return std::exp2(x); });
    case op_log2: return unary([](float x) { return std::log2(x); });
    case op_sqrt: return unary([](float x) { return std::sqrt(x); });
    case op_inversesqrt: return unary([](float x) { return 1.0f / std::sqrt(x); });
    case op_abs:
      if (ints) {
        for (int k = 0; k < n; ++k) r.lanes[k].i = a[0].lanes[k].i < 0 ? wrap_neg(a[0].lanes[k].i) : a[0].lanes[k].i;
        return r;
      }
      return unary([](float x) { return std::fabs(x); });
    case op_sign:
      if (ints) {
        for (int k = 0; k < n; ++k) r.lanes[k].i = a[0].lanes[k].i > 0 ? 1 : a[0].lanes[k].i < 0 ? -1 : 0;
        return r;
      }
      return unary([](float x) { return x > 0.0f ? 1.0f : x < 0.0f ? -1.0f : 0.0f; });
    case op_floor: return unary([](float x) { return std::floor(x); });
    case op_trunc: return unary([](float x) { return std::trunc(x); });
    // GLSL lets round() pick either way at halves; like llvmpipe, the interpreter rounds them to even.
    case op_round: case op_roundEven: return unary([](float x) { return std::nearbyint(x); });
    case op_ceil: return unary([](float x) { return std::ceil(x); });
    case op_fract: return unary([](float x) { return x - std::floor(x); });
    case op_mod:
      return per_float(r, n, [&](int k) {
        const float x = a[0].lanes[k].f, y = fl(a[1], k);
        return x - y * std::floor(x / y);
      });
    case op_min: case op_max:
      if (ints) {
        for (int k = 0; k < n; ++k) {
          const int32_t x = a[0].lanes[k].i, y = il(a[1], k);
          r.lanes[k].i = op == op_min ? (y < x ? y : x) : (x < y ? y : x);
        }
        return r;
      }
      return per_float(r, n, [&](int k) {
        return op == op_min ? fmin_glsl(a[0].lanes[k].f, fl(a[1], k)) : fmax_glsl(a[0].lanes[k].f, fl(a[1], k));
      });
    case op_clamp:
      if (ints) {
        for (int k = 0; k < n; ++k) {
          int32_t x = a[0].lanes[k].i;
          const int32_t lo = il(a[1], k), hi = il(a[2], k);
          x = x < lo ? lo : x;
          r.lanes[k].i = hi < x ? hi : x;
        }
        return r;
      }
      return per_float(r, n, [&](int k) { return fmin_glsl(fmax_glsl(a[0].lanes[k].f, fl(a[1], k)), fl(a[2], k)); });
    case op_mix:
      if (a[2].type->base() == TypeKind::Bool)
        return per_float(r, n, [&](int k) { return a[2].lanes[k].i ? a[1].lanes[k].f : a[0].lanes[k].f; });
      return per_float(r, n, [&](int k) {
        const float t = fl(a[2], k);
        return a[0].lanes[k].f * (1.0f - t) + a[1].lanes[k].f * t;
      });
    case op_step: return per_float(r, n, [&](int k) { return a[1].lanes[k].f < fl(a[0], k) ? 0.0f : 1.0f; });
    case op_smoothstep: return per_float(r, n, [&](int k) { return smooth(fl(a[0], k), fl(a[1], k), a[2].lanes[k].f); });
    case op_isnan:
      for (int k = 0; k < n; ++k) r.lanes[k].i = std::isnan(a[0].lanes[k].f) ? 1 : 0;
      return r;
    case op_isinf:
      for (int k = 0; k < n; ++k) r.lanes[k].i = std::isinf(a[0].lanes[k].f) ? 1 : 0;
      return r;
    case op_length: r.lanes[0].f = std::sqrt(vdot(a[0], a[0])); return r;
    case op_distance: {
      Value d = a[0];
      for (int k = 0; k < a[0].type->components(); ++k) d.lanes[k].f = a[0].lanes[k].f - a[1].lanes[k].f;
      r.lanes[0].f = std::sqrt(vdot(d, d));
      return r;
    }
    case op_dot: r.lanes[0].f = vdot(a[0], a[1]); return r;
    case op_cross: {
      const float x0 = a[0].lanes[0].f, x1 = a[0].lanes[1].f, x2 = a[0].lanes[2].f;
      const float y0 = a[1].lanes[0].f, y1 = a[1].lanes[1].f, y2 = a[1].lanes[2].f;
      r.lanes[0].f = x1 * y2 - y1 * x2;
      r.lanes[1].f = x2 * y0 - y2 * x0;
      r.lanes[2].f = x0 * y1 - y0 * x1;
      return r;
    }
    case op_normalize: {
      const float len = std::sqrt(vdot(a[0], a[0]));
      return per_float(r, n, [&](int k) { return a[0].lanes[k].f / len; });
    }
    case op_faceforward: {
      const bool keep = vdot(a[2], a[1]) < 0.0f;
      return per_float(r, n, [&](int k) { return keep ? a[0].lanes[k].f : -a[0].lanes[k].f; });
    }
    case op_reflect: {
      const float d = vdot(a[1], a[0]);
      return per_float(r, n, [&](int k) { return a[0].lanes[k].f - 2.0f * d * a[1].lanes[k].f; });
    }
    case op_refract: {
      const float d = vdot(a[1], a[0]), eta = a[2].lanes[0].f;
      const float k2 = 1.0f - eta * eta * (1.0f - d * d);
      if (k2 < 0.0f) return r;
      const float s = std::sqrt(k2);
      return per_float(r, n, [&](int k) { return eta * a[0].lanes[k].f - (eta * d + s) * a[1].lanes[k].f; });
    }
    case op_matrixCompMult: return per_float(r, n, [&](int k) { return a[0].lanes[k].f * a[1].lanes[k].f; });
    case op_outerProduct: {
      const int m = a[0].type->size;
      for (int col = 0; col < m; ++col)
        for (int row = 0; row < m; ++row) r.lanes[col * m + row].f = a[0].lanes[row].f * a[1].lanes[col].f;
      return r;
    }
    case op_transpose: {
      const int m = rt->size;
      for (int col = 0; col < m; ++col)
        for (int row = 0; row < m; ++row) r.lanes[col * m + row].f = a[0].lanes[row * m + col].f;
      return r;
    }
    case op_determinant: {
      float m[16];
      lanes_of(a[0], m, a[0].type->components());
      r.lanes[0].f = a[0].type->size == 3 ? det3(m) : det4(m);
      return r;
    }
    case op_inverse: {
      float m[16];
      const int s = rt->size;
      lanes_of(a[0], m, s * s);
      if (s == 3) {
        const float d = det3(m);
        // adjugate / det, column-major: inv[c][r] = cofactor(r, c) / d
        for (int col = 0; col < 3; ++col)
          for (int row = 0; row < 3; ++row) {
            const int c0 = (row + 1) % 3, c1 = (row + 2) % 3, r0 = (col + 1) % 3, r1 = (col + 2) % 3;
            const float cof = m[c0 * 3 + r0] * m[c1 * 3 + r1] - m[c1 * 3 + r0] * m[c0 * 3 + r1];
            r.lanes[col * 3 + row].f = cof / d;
          }
      } else {
        const float d = det4(m);
        for (int col = 0; col < 4; ++col)
          for (int row = 0; row < 4; ++row) {
            // inv[col][row] = (-1)^(row+col) * minor(column=row, row=col) / det
            const float cof = (((row + col) & 1) ? -1.0f : 1.0f) * minor4(m, row, col);
            r.lanes[col * 4 + row].f = cof / d;
          }
      }
      return r;
    }
    case op_lessThan: case op_lessThanEqual: case op_greaterThan: case op_greaterThanEqual: case op_equal: case op_notEqual: {
      const TypeKind base = a[0].type->base();
      for (int k = 0; k < n; ++k) {
        bool v = false;
        if (base == TypeKind::Float) {
          const float x = a[0].lanes[k].f, y = a[1].lanes[k].f;
          v = op == op_lessThan ? x < y : op == op_lessThanEqual ? x <= y : op == op_greaterThan ? x > y
            : op == op_greaterThanEqual ? x >= y : op == op_equal ? x == y : x != y;
        } else {
          const int32_t x = a[0].lanes[k].i, y = a[1].lanes[k].i;
          v = op == op_lessThan ? x < y : op == op_lessThanEqual ? x <= y : op == op_greaterThan ? x > y
            : op == op_greaterThanEqual ? x >= y : op == op_equal ? x == y : x != y;
        }
        r.lanes[k].i = v ? 1 : 0;
      }
      return r;
    }
    case op_any: case op_all: {
      const int m = a[0].type->components();
      bool v = op == op_all;
      for (int k = 0; k < m; ++k) v = op == op_any ? (v || a[0].lanes[k].i) : (v && a[0].lanes[k].i);
      r.lanes[0].i = v ? 1 : 0;
      return r;
    }
    case op_not:
      for (int k = 0; k < n; ++k) r.lanes[k].i = a[0].lanes[k].i ? 0 : 1;
      return r;
    default: break;
  }
  return r;
}

}  // namespace lightshop::interp
