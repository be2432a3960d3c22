#include "lightshop/lightfield/synth.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "lightshop/lightfield/error.h"
#include "parallel.h"

namespace lightshop::lightfield {
namespace {

struct V {
  double x = 0, y = 0, z = 0;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V norm(V a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? a * (1 / l) : a;
}
V from(const Vec3& v) { return {v.x, v.y, v.z}; }

enum class Pattern { plain, checker, stripes, rings };

struct Material {
  V color{0.8, 0.8, 0.8};
  V color2{0.1, 0.1, 0.1};
  Pattern pattern = Pattern::plain;
  double scale = 4;       // pattern frequency
  double specular = 0;    // Blinn-Phong weight
  bool highlight_only = false;  // only the specular highlight, over transparency
  bool two_sided = false;       // lit alike from both sides (cards seen from behind)
};

// Ellipsoids (spheres when the radii agree), vertical cylinders and z-facing rectangles cover
// every stand-in scene; all intersections are closed-form.
struct Prim {
  enum Kind { ellipsoid, cylinder, rect } kind;
  V center;
  V radii;   // ellipsoid radii; cylinder (radius, half height, -); rect (half width, half height, -)
  Material mat;
};

struct Hit {
  double t = 1e300;
  V n;
  V p;
  const Prim* prim = nullptr;
};

bool intersect(const Prim& pr, V o, V d, Hit& h) {
  switch (pr.kind) {
    case Prim::ellipsoid: {
      V r = pr.radii;
      V oo = {(o.x - pr.center.x) / r.x, (o.y - pr.center.y) / r.y, (o.z - pr.center.z) / r.z};
      V dd = {d.x / r.x, d.y / r.y, d.z / r.z};
      double a = dot(dd, dd), b = dot(oo, dd), c = dot(oo, oo) - 1;
      double disc = b * b - a * c;
      if (disc < 0) return false;
      double s = std::sqrt(disc);
      double t = (-b - s) / a;
      if (t <= 1e-9) t = (-b + s) / a;
      if (t <= 1e-9 || t >= h.t) return false;
      V p = o + d * t;
      V q = p - pr.center;
      h = {t, norm({q.x / (r.x * r.x), q.y / (r.y * r.y), q.z / (r.z * r.z)}), p, &pr};
      return true;
    }
    case Prim::cylinder: {
      double R = pr.radii.x, hh = pr.radii.y;
      double ox = o.x - pr.center.x, oz = o.z - pr.center.z;
      double a = d.x * d.x + d.z * d.z, b = ox * d.x + oz * d.z, c = ox * ox + oz * oz - R * R;
      if (a == 0) return false;
      double disc = b * b - a * c;
      if (disc < 0) return false;
      double t = (-b - std::sqrt(disc)) / a;
      if (t <= 1e-9 || t >= h.t) return false;
      V p = o + d * t;
      if (std::abs(p.y - pr.center.y) > hh) return false;
      h = {t, norm({p.x - pr.center.x, 0, p.z - pr.center.z}), p, &pr};
      return true;
    }
    case Prim::rect: {
      if (d.z == 0) return false;
      double t = (pr.center.z - o.z) / d.z;
      if (t <= 1e-9 || t >= h.t) return false;
      V p = o + d * t;
      // On the plane exactly: a z one rounding off would flip the 3D checker's z cell at random.
      p.z = pr.center.z;
      if (std::abs(p.x - pr.center.x) > pr.radii.x || std::abs(p.y - pr.center.y) > pr.radii.y) return false;
      h = {t, {0, 0, d.z < 0 ? 1.0 : -1.0}, p, &pr};
      return true;
    }
  }
  return false;
}

struct Scene {
  std::vector<Prim> prims;
};

const V kLight = norm({-0.4, 0.7, 0.6});

// The first surface ray o + t d meets, t > 0 (h.prim null where it meets none).
Hit first_hit(const Scene& s, V o, V d) {
  Hit h;
  for (const Prim& p : s.prims) intersect(p, o, d, h);
  return h;
}

// Linear premultiplied colour of one ray.
Rgba shade(const Scene& s, V o, V d) {
  Hit h;
  for (const Prim& p : s.prims) intersect(p, o, d, h);
  if (!h.prim) return {};
  const Material& m = h.prim->mat;
  V dir = norm(d);
  V hv = norm(kLight - dir);
  double spec = m.specular > 0 ? m.specular * std::pow(std::fmax(0.0, dot(h.n, hv)), 60) : 0;
  if (m.highlight_only) {
    float a = static_cast<float>(std::fmin(1.0, spec));
    return {a, a, a, a};
  }
  V base = m.color;
  if (m.pattern != Pattern::plain) {
    V q = h.p - h.prim->center;
    bool alt = false;
    switch (m.pattern) {
      case Pattern::checker:
        alt = (static_cast<long long>(std::floor(q.x * m.scale)) +
               static_cast<long long>(std::floor(q.y * m.scale)) +
               static_cast<long long>(std::floor(q.z * m.scale))) & 1;
        break;
      case Pattern::stripes: alt = static_cast<long long>(std::floor(q.y * m.scale)) & 1; break;
      case Pattern::rings:
        alt = static_cast<long long>(std::floor(std::sqrt(q.x * q.x + q.y * q.y) * m.scale)) & 1;
        break;
      case Pattern::plain: break;
    }
    if (alt) base = m.color2;
  }
  const double facing = m.two_sided ? std::abs(dot(h.n, kLight)) : std::fmax(0.0, dot(h.n, kLight));
  double diffuse = 0.25 + 0.75 * facing;
  V c = base * diffuse + V{1, 1, 1} * spec;
  return {static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z), 1.0f};
}

Material mat(V c, double spec = 0) {
  Material m;
  m.color = c;
  m.specular = spec;
  return m;
}

void add_statue(Scene& s, V at) {
  // A seated figure of stacked ellipsoids in the Buddha's place: golden, a little glossy.
  Material gold = mat({0.75, 0.52, 0.18}, 0.4);
  s.prims.push_back({Prim::cylinder, at + V{0, -0.78, 0}, {0.42, 0.06, 0}, mat({0.35, 0.33, 0.3})});
  s.prims.push_back({Prim::ellipsoid, at + V{0, -0.55, 0}, {0.42, 0.2, 0.3}, gold});
  s.prims.push_back({Prim::ellipsoid, at + V{0, -0.15, 0}, {0.26, 0.32, 0.2}, gold});
  s.prims.push_back({Prim::ellipsoid, at + V{0, 0.32, 0}, {0.16, 0.18, 0.16}, gold});
  s.prims.push_back({Prim::ellipsoid, at + V{0, 0.52, 0}, {0.06, 0.06, 0.06}, gold});
}

void add_flower(Scene& s, V at) {
  s.prims.push_back({Prim::cylinder, at + V{0, -0.45, 0}, {0.025, 0.45, 0}, mat({0.12, 0.45, 0.1})});
  s.prims.push_back({Prim::ellipsoid, at + V{0.12, -0.45, 0}, {0.12, 0.03, 0.06}, mat({0.15, 0.5, 0.12})});
  Material petal = mat({0.85, 0.15, 0.3}, 0.1);
  for (int i = 0; i < 6; ++i) {
    double a = i * 3.14159265358979323846 / 3;
    V c = at + V{0.13 * std::cos(a), 0.13 * std::sin(a), -0.01};
    double rx = std::abs(std::cos(a)) * 0.06 + 0.05, ry = std::abs(std::sin(a)) * 0.06 + 0.05;
    s.prims.push_back({Prim::ellipsoid, c, {rx, ry, 0.03}, petal});
  }
  s.prims.push_back({Prim::ellipsoid, at, {0.07, 0.07, 0.05}, mat({0.95, 0.8, 0.1})});
}

// The crossing scene's two cards (docs/depth.md, "Visibility that changes with the view"): square,
// facing +z, lit from both sides, A in front of B and offset up-left, so that from the front A
// hides part of B and from behind B hides part of A.
void add_crossing_card(Scene& s, bool a) {
  Material m = mat(a ? V{0.9, 0.25, 0.1} : V{0.1, 0.35, 0.9});
  m.pattern = Pattern::checker;
  m.color2 = a ? V{0.95, 0.65, 0.2} : V{0.3, 0.8, 0.95};
  m.scale = 5;
  m.two_sided = true;
  s.prims.push_back({Prim::rect, a ? V{-0.2, 0.1, -0.75} : V{0.2, -0.1, -1.25}, {0.45, 0.45, 0}, m});
}

Scene build(const std::string& name) {
  Scene s;
  if (name == "statue") {
    add_statue(s, {0, 0, -1});
  } else if (name == "flower") {
    add_flower(s, {0, 0.2, -1});
  } else if (name == "highlight") {
    Material m;
    m.specular = 1.5;
    m.highlight_only = true;
    s.prims.push_back({Prim::ellipsoid, {0, 0, -1}, {0.5, 0.5, 0.5}, m});
  } else if (name == "toy") {
    add_statue(s, {-0.35, 0, -1.1});
    add_flower(s, {0.5, -0.1, -0.8});
    Material m = mat({0.2, 0.25, 0.3}, 1.0);
    s.prims.push_back({Prim::ellipsoid, {0.45, 0.55, -1.3}, {0.22, 0.22, 0.22}, m});
  } else if (name == "refocus") {
    Material a = mat({0.9, 0.2, 0.15});
    a.pattern = Pattern::checker;
    a.color2 = {0.95, 0.9, 0.8};
    a.scale = 8;
    Material b = mat({0.15, 0.35, 0.9});
    b.pattern = Pattern::stripes;
    b.color2 = {0.9, 0.9, 0.95};
    b.scale = 10;
    Material c = mat({0.2, 0.7, 0.25});
    c.pattern = Pattern::rings;
    c.color2 = {0.05, 0.2, 0.05};
    c.scale = 6;
    s.prims.push_back({Prim::rect, {-0.45, 0.35, -0.7}, {0.3, 0.3, 0}, a});
    s.prims.push_back({Prim::rect, {0.0, 0.0, -1.0}, {0.35, 0.35, 0}, b});
    s.prims.push_back({Prim::rect, {0.5, -0.4, -1.6}, {0.6, 0.5, 0}, c});
  } else if (name == "plane") {
    // Fills the default st rectangle at z = -1 exactly: every view sees the same image.
    Material a = mat({0.9, 0.6, 0.1});
    a.pattern = Pattern::checker;
    a.color2 = {0.1, 0.3, 0.8};
    a.scale = 2.5;
    s.prims.push_back({Prim::rect, {0, 0, -1}, {1.0, 1.0, 0}, a});
  } else if (name == "crossing") {
    add_crossing_card(s, true);
    add_crossing_card(s, false);
  } else if (name == "crossing-a") {
    add_crossing_card(s, true);
  } else if (name == "crossing-b") {
    add_crossing_card(s, false);
  } else {
    throw Error(ErrorKind::io, codes::usage, "", "unknown scene `" + name + "` (see `lsfield synth --list`)");
  }
  return s;
}

}  // namespace

const std::vector<SynthScene>& synth_scenes() {
  static const std::vector<SynthScene> scenes = {
      {"statue", "a seated golden figure in the Buddha's place, over transparency"},
      {"flower", "a flower on a stem, over transparency"},
      {"highlight", "the glass ball's specular highlight alone, over transparency"},
      {"toy", "the paper's toy scene from stand-ins: figure, flower, glossy ball"},
      {"refocus", "three patterned cards at z = -0.7, -1.0 (the st plane) and -1.6"},
      {"plane", "a checkered plane lying exactly on the st plane (renders exactly from anywhere)"},
      {"crossing", "two cards that pass in front of each other as the camera orbits: crossing-a and crossing-b together"},
      {"crossing-a", "the crossing scene's front card alone: orange, 0.9 square, centre (-0.2, 0.1, -0.75)"},
      {"crossing-b", "the crossing scene's back card alone: blue, 0.9 square, centre (0.2, -0.1, -1.25)"},
  };
  return scenes;
}

LightField synthesize(const std::string& name, const SynthOptions& o) {
  Scene scene = build(name);
  check_limits("synth", o.cols, o.rows, o.width, o.height, 1);
  if (o.samples < 1 || o.samples > 16)
    throw Error(ErrorKind::io, codes::usage, "synth", "samples per pixel side must be 1..16");
  Geometry g;
  g.parameterization = o.parameterization;
  g.cols = o.cols;
  g.rows = o.rows;
  double aspect = static_cast<double>(o.height) / o.width;
  g.two_plane.uv_min = {-0.5, -0.5};
  g.two_plane.uv_max = {0.5, 0.5};
  g.two_plane.st_min = {-1, -aspect};
  g.two_plane.st_max = {1, aspect};
  g.sphere.center = {0, 0, -1};
  g.sphere.radius = 3;
  g.sphere.longitude = {-180, 180};
  g.sphere.latitude = {-30, 60};
  g.sphere.image_extent = {2, 2 * aspect};
  LightField lf(g, Content::color, Encoding::rgba32f, o.width, o.height);
  auto* out = reinterpret_cast<float*>(lf.mutable_payload().data());
  const int W = o.width, H = o.height, S = o.samples;
  // Exact depth: the pixel centre's ray, to the first surface it meets, along the camera's axis.
  std::vector<float> depth(o.depth ? static_cast<std::size_t>(W) * H * g.view_count() : 0);
  detail::parallel_for(
      g.view_count(), o.threads,
      [&](int view) {
        int col = view % g.cols, row = view / g.cols;
        float* dst = out + static_cast<std::size_t>(view) * W * H * 4;
        V eye;
        SphereCamera cam{};
        const TwoPlane& t = g.two_plane;
        if (g.parameterization == Parameterization::two_plane) {
          double u = g.cols > 1 ? t.uv_min.x + col * (t.uv_max.x - t.uv_min.x) / (g.cols - 1) : 0.5 * (t.uv_min.x + t.uv_max.x);
          double v = g.rows > 1 ? t.uv_max.y - row * (t.uv_max.y - t.uv_min.y) / (g.rows - 1) : 0.5 * (t.uv_min.y + t.uv_max.y);
          eye = {u, v, t.uv_z};
        } else {
          cam = sphere_camera(g.sphere, g.cols, g.rows, col, row);
          eye = from(cam.position);
        }
        for (int y = 0; y < H; ++y)
          for (int x = 0; x < W; ++x) {
            double acc[4] = {0, 0, 0, 0};
            for (int j = 0; j < S; ++j)
              for (int i = 0; i < S; ++i) {
                double fx = (x + (i + 0.5) / S) / W, fy = (y + (j + 0.5) / S) / H;
                V target;
                if (g.parameterization == Parameterization::two_plane) {
                  target = {t.st_min.x + fx * (t.st_max.x - t.st_min.x),
                            t.st_max.y - fy * (t.st_max.y - t.st_min.y), t.st_z};
                } else {
                  const SpherePlane& sp = g.sphere;
                  double a = (fx - 0.5) * sp.image_extent.x, b = (0.5 - fy) * sp.image_extent.y;
                  target = from(sp.center) + from(cam.right) * a + from(cam.up) * b;
                }
                Rgba c = shade(scene, eye, target - eye);
                acc[0] += c.r;
                acc[1] += c.g;
                acc[2] += c.b;
                acc[3] += c.a;
              }
            float* p = dst + (static_cast<std::size_t>(y) * W + x) * 4;
            for (int k = 0; k < 4; ++k) p[k] = static_cast<float>(acc[k] / (S * S));
            if (o.depth) {
              V target, axis;
              const double fx = (x + 0.5) / W, fy = (y + 0.5) / H;
              if (g.parameterization == Parameterization::two_plane) {
                target = {t.st_min.x + fx * (t.st_max.x - t.st_min.x), t.st_max.y - fy * (t.st_max.y - t.st_min.y),
                          t.st_z};
                axis = {0, 0, t.st_z < t.uv_z ? -1.0 : 1.0};
              } else {
                const SpherePlane& sp = g.sphere;
                target = from(sp.center) + from(cam.right) * ((fx - 0.5) * sp.image_extent.x) +
                         from(cam.up) * ((0.5 - fy) * sp.image_extent.y);
                axis = from(cam.forward);
              }
              Hit h = first_hit(scene, eye, target - eye);
              depth[(static_cast<std::size_t>(view) * H + y) * W + x] =
                  h.prim ? static_cast<float>(dot(h.p - eye, axis)) : std::numeric_limits<float>::infinity();
            }
          }
      },
      o.progress);
  if (o.depth) lf.set_depth(std::move(depth), "synth");
  return lf;
}

namespace {
// Snell refraction of unit `d` at unit normal `n` (facing against d), eta = n1 / n2. Returns
// false on total internal reflection.
bool refract(V d, V n, double eta, V& out) {
  double cosi = -dot(n, d);
  double k = 1 - eta * eta * (1 - cosi * cosi);
  if (k < 0) return false;
  out = norm(d * eta + n * (eta * cosi - std::sqrt(k)));
  return true;
}
}  // namespace

LightField warp_sphere(const SphereWarpOptions& o) {
  check_limits("warp", o.cols, o.rows, o.width, o.height, 2);
  if (!(o.radius > 0) || !(o.ior > 0) || !std::isfinite(o.radius) || !std::isfinite(o.ior))
    throw Error(ErrorKind::io, codes::usage, "warp", "radius and ior must be positive numbers");
  if (!(o.coverage >= 1 && o.coverage <= 16))
    throw Error(ErrorKind::io, codes::usage, "warp", "coverage must be a number from 1 to 16 (radii)");
  const V c = from(o.center);
  const double R = o.radius;
  Geometry g;
  g.cols = o.cols;
  g.rows = o.rows;
  double aspect = static_cast<double>(o.height) / o.width;
  TwoPlane& t = g.two_plane;
  t.st_z = c.z;
  const double K = o.coverage;
  t.st_min = {c.x - K * R, c.y - K * R * aspect};
  t.st_max = {c.x + K * R, c.y + K * R * aspect};
  t.uv_z = c.z + 4 * R;
  t.uv_min = {c.x - 1.6 * K * R, c.y - 1.6 * K * R};
  t.uv_max = {c.x + 1.6 * K * R, c.y + 1.6 * K * R};
  LightField lf(g, Content::ray_table, Encoding::rgba32f, o.width, o.height);
  auto* out = reinterpret_cast<float*>(lf.mutable_payload().data());
  const int W = o.width, H = o.height;
  const std::size_t layer_floats = static_cast<std::size_t>(W) * H * 4;
  detail::parallel_for(
      g.view_count(), o.threads,
      [&](int view) {
        int col = view % g.cols, row = view / g.cols;
        double u = g.cols > 1 ? t.uv_min.x + col * (t.uv_max.x - t.uv_min.x) / (g.cols - 1) : c.x;
        double v = g.rows > 1 ? t.uv_max.y - row * (t.uv_max.y - t.uv_min.y) / (g.rows - 1) : c.y;
        float* pos = out + static_cast<std::size_t>(2 * view) * layer_floats;
        float* dir = pos + layer_floats;
        V eye{u, v, t.uv_z};
        for (int y = 0; y < H; ++y)
          for (int x = 0; x < W; ++x) {
            V target{t.st_min.x + (x + 0.5) / W * (t.st_max.x - t.st_min.x),
                     t.st_max.y - (y + 0.5) / H * (t.st_max.y - t.st_min.y), t.st_z};
            V d = norm(target - eye);
            std::size_t i = (static_cast<std::size_t>(y) * W + x) * 4;
            V oc = eye - c;
            double b = dot(oc, d), cc = dot(oc, oc) - R * R, disc = b * b - cc;
            if (disc <= 0) continue;  // misses: all zero, dir.w = 0
            double t1 = -b - std::sqrt(disc);
            V p1 = eye + d * t1;
            V n1 = norm(p1 - c);
            V d1, d2;
            if (!refract(d, n1, 1 / o.ior, d1)) continue;
            // Inside the ball: the chord ends where the ray leaves.
            double t2 = -2 * dot(p1 - c, d1);
            V p2 = p1 + d1 * t2;
            V n2 = norm(c - p2);
            if (!refract(d1, n2, o.ior, d2)) {
              d2 = d1 - n2 * (2 * dot(d1, n2));  // total internal reflection (not for a sphere)
            }
            float pv[4] = {static_cast<float>(p2.x), static_cast<float>(p2.y), static_cast<float>(p2.z), 1};
            float dv[4] = {static_cast<float>(d2.x), static_cast<float>(d2.y), static_cast<float>(d2.z), 1};
            std::memcpy(pos + i, pv, sizeof pv);
            std::memcpy(dir + i, dv, sizeof dv);
          }
      },
      o.progress);
  return lf;
}

}  // namespace lightshop::lightfield
