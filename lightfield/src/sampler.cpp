#include "lightshop/lightfield/sampler.h"

#include <cmath>
#include <limits>
#include <span>

namespace lightshop::lightfield {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 madd(const Vec3& o, const Vec3& d, double t) {
  return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z};
}

struct Acc {
  float v[8] = {};
  void add(const Rgba& c, double w, int slot) {
    v[slot * 4 + 0] += static_cast<float>(w * c.r);
    v[slot * 4 + 1] += static_cast<float>(w * c.g);
    v[slot * 4 + 2] += static_cast<float>(w * c.b);
    v[slot * 4 + 3] += static_cast<float>(w * c.a);
  }
  Rgba get(int slot) const { return {v[slot * 4], v[slot * 4 + 1], v[slot * 4 + 2], v[slot * 4 + 3]}; }
};

// Applies the wrap mode to an index; false means "outside: transparent black" (border).
bool wrap_index(long long i, int n, Wrap wrap, int& out) {
  if (i >= 0 && i < n) {
    out = static_cast<int>(i);
    return true;
  }
  switch (wrap) {
    case Wrap::border:
      return false;
    case Wrap::clamp:
      out = i < 0 ? 0 : n - 1;
      return true;
    case Wrap::repeat:
      out = static_cast<int>(((i % n) + n) % n);
      return true;
  }
  return false;
}

// Fractional indices are kept finite and within a range where floor() fits a long long.
bool finite_index(double& f) {
  if (!std::isfinite(f)) return false;
  if (f < -1e12) f = -1e12;
  if (f > 1e12) f = 1e12;
  return true;
}

// Visits the 1 (nearest) or up to 4 (bilinear) points of a W × H grid around fractional point
// (xf, yf) as f(x, y, wx, wy), wx and wy its weights along each axis. An index outside the grid
// follows its axis's wrap mode (border: the point is skipped).
template <typename F>
void visit_grid(double xf, double yf, int W, int H, Sampling sampling, Wrap wrap_x, Wrap wrap_y, F&& f) {
  if (!finite_index(xf) || !finite_index(yf)) return;
  if (sampling == Sampling::nearest) {
    int x, y;
    if (wrap_index(static_cast<long long>(std::floor(xf + 0.5)), W, wrap_x, x) &&
        wrap_index(static_cast<long long>(std::floor(yf + 0.5)), H, wrap_y, y))
      f(x, y, 1.0, 1.0);
    return;
  }
  double x0 = std::floor(xf), y0 = std::floor(yf);
  double fx = xf - x0, fy = yf - y0;
  for (int j = 0; j < 2; ++j) {
    double wy = j ? fy : 1 - fy;
    int y;
    if (wy == 0 || !wrap_index(static_cast<long long>(y0) + j, H, wrap_y, y)) continue;
    for (int i = 0; i < 2; ++i) {
      double wx = i ? fx : 1 - fx;
      int x;
      if (wx == 0 || !wrap_index(static_cast<long long>(x0) + i, W, wrap_x, x)) continue;
      f(x, y, wx, wy);
    }
  }
}

// Adds the (bi)linear or nearest fetch at fractional pixel (xf, yf) of `layer` (and of
// `layer + 1` into slot 1 when `two`), scaled by `weight`.
void fetch_image(const LightField& lf, int layer, bool two, double xf, double yf, Sampling sampling,
                 Wrap wrap, double weight, Acc& acc) {
  visit_grid(xf, yf, lf.width(), lf.height(), sampling, wrap, wrap, [&](int x, int y, double wx, double wy) {
    acc.add(lf.texel(layer, x, y), weight * wx * wy, 0);
    if (two) acc.add(lf.texel(layer + 1, x, y), weight * wx * wy, 1);
  });
}

// Visits the 1 (nearest) or up to 4 (quadralinear) views around fractional view (cf, rf).
// `wrap_cols_circle`: sphere-plane longitude closes the circle and always repeats.
template <typename F>
void visit_views(const LightField& lf, double cf, double rf, Sampling sampling, Wrap wrap,
                 bool wrap_cols_circle, F&& f) {
  const Wrap col_wrap = wrap_cols_circle ? Wrap::repeat : wrap;
  visit_grid(cf, rf, lf.cols(), lf.rows(), sampling, col_wrap, wrap,
             [&](int c, int r, double wc, double wr) { f(c, r, wc * wr); });
}

// Visits the 1 (nearest) or up to 4 (quadralinear) views of a two-plane light field around the
// point where the ray meets the uv plane, each with its weight and the fractional texel where the
// ray meets the st plane (the same for every view). A ray parallel to the planes visits none.
template <typename F>
void visit_two_plane(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap, F&& f) {
  const TwoPlane& t = lf.geometry().two_plane;
  const Vec3& o = ray.pos;
  const Vec3& d = ray.dir;
  if (d.z == 0) return;  // parallel to the planes
  double tuv = (t.uv_z - o.z) / d.z, tst = (t.st_z - o.z) / d.z;
  double u = o.x + tuv * d.x, v = o.y + tuv * d.y;
  double s = o.x + tst * d.x, tt = o.y + tst * d.y;
  const int C = lf.cols(), R = lf.rows();
  double cf = C > 1 && t.uv_max.x > t.uv_min.x ? (u - t.uv_min.x) / (t.uv_max.x - t.uv_min.x) * (C - 1) : 0;
  double rf = R > 1 && t.uv_max.y > t.uv_min.y ? (t.uv_max.y - v) / (t.uv_max.y - t.uv_min.y) * (R - 1) : 0;
  double xf = (s - t.st_min.x) / (t.st_max.x - t.st_min.x) * lf.width() - 0.5;
  double yf = (t.st_max.y - tt) / (t.st_max.y - t.st_min.y) * lf.height() - 0.5;
  visit_views(lf, cf, rf, sampling, wrap, false, [&](int c, int r, double w) { f(c, r, w, xf, yf); });
}

void sample_two_plane(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap, bool two,
                      Acc& acc) {
  visit_two_plane(lf, ray, sampling, wrap, [&](int c, int r, double w, double xf, double yf) {
    fetch_image(lf, lf.layer_index(c, r), two, xf, yf, sampling, wrap, w, acc);
  });
}

// Visits the 1 (nearest) or 2x2 (quadralinear) cameras of a sphere-plane light field around the
// point where the ray's line enters the camera sphere, each with its weight, its frame, the
// fractional texel where the ray meets its image plane and that plane's `dot(d, forward)`.
template <typename F>
void visit_sphere(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap, F&& f) {
  const SpherePlane& s = lf.geometry().sphere;
  const Vec3& o = ray.pos;
  const Vec3& d = ray.dir;
  double a = dot(d, d);
  if (a == 0) return;
  Vec3 oc = sub(o, s.center);
  double b = dot(oc, d), c = dot(oc, oc) - s.radius * s.radius;
  double disc = b * b - a * c;
  if (disc < 0) return;                   // misses the camera sphere
  double t = (-b - std::sqrt(disc)) / a;  // where the ray's line enters the sphere
  Vec3 n = sub(madd(o, d, t), s.center);
  double len = std::sqrt(dot(n, n));
  if (len == 0) return;
  double lat = std::asin(std::fmax(-1.0, std::fmin(1.0, n.y / len))) / kDeg;
  double lon = std::atan2(n.x, n.z) / kDeg;
  const int C = lf.cols(), R = lf.rows();
  const bool circle = sphere_wraps_longitude(s);
  // Longitude measured within 180 degrees of the range's middle, so ranges that cross ±180 work.
  double mid = 0.5 * (s.longitude.x + s.longitude.y);
  lon = mid + std::remainder(lon - mid, 360.0);
  double lon_step = circle ? 360.0 / C : C > 1 ? (s.longitude.y - s.longitude.x) / (C - 1) : 0;
  double cf = lon_step > 0 ? (lon - s.longitude.x) / lon_step : 0;
  double lat_step = R > 1 ? (s.latitude.y - s.latitude.x) / (R - 1) : 0;
  double rf = lat_step > 0 ? (s.latitude.y - lat) / lat_step : 0;
  visit_views(lf, cf, rf, sampling, wrap, circle, [&](int col, int row, double w) {
    SphereCamera cam = sphere_camera(s, C, R, col, row);
    double denom = dot(d, cam.forward);
    if (denom == 0) return;
    double tp = dot(sub(s.center, o), cam.forward) / denom;
    Vec3 x = sub(madd(o, d, tp), s.center);
    double pa = dot(x, cam.right), pb = dot(x, cam.up);
    double xf = (pa / s.image_extent.x + 0.5) * lf.width() - 0.5;
    double yf = (0.5 - pb / s.image_extent.y) * lf.height() - 0.5;
    f(col, row, w, cam, denom, xf, yf);
  });
}

void sample_sphere(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap, Acc& acc) {
  visit_sphere(lf, ray, sampling, wrap,
               [&](int col, int row, double w, const SphereCamera&, double, double xf, double yf) {
                 fetch_image(lf, lf.layer_index(col, row), false, xf, yf, sampling, wrap, w, acc);
               });
}

}  // namespace

Rgba sample(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap) {
  Acc acc;
  if (lf.geometry().parameterization == Parameterization::two_plane)
    sample_two_plane(lf, ray, sampling, wrap, false, acc);
  else
    sample_sphere(lf, ray, sampling, wrap, acc);
  return acc.get(0);
}

double sample_depth(const LightField& lf, const Ray& ray, Sampling sampling, Wrap wrap) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (!lf.has_depth()) return kNone;
  // Per view, the blend of its texels' finite depths (their sum and weight, as colour is blended).
  auto view_known = [&](int layer, double xf, double yf, double& sum, double& weight) {
    std::span<const float> map = lf.view_depth(layer);
    visit_grid(xf, yf, lf.width(), lf.height(), sampling, wrap, wrap,
               [&](int x, int y, double wx, double wy) {
                 const float z =
                     map[static_cast<size_t>(y) * static_cast<size_t>(lf.width()) + static_cast<size_t>(x)];
                 if (!std::isfinite(z)) return;
                 sum += wx * wy * z;
                 weight += wx * wy;
               });
  };
  const Vec3& o = ray.pos;
  const Vec3& d = ray.dir;
  if (lf.geometry().parameterization == Parameterization::sphere_plane) {
    // Each camera's depth is along its own axis: a depth z puts the point on the plane
    // dot(X - position, forward) = z, which the ray meets at t = (z + dot(position - o,
    // forward)) / dot(d, forward). The views' t are blended with their weights.
    double t_sum = 0, weight = 0;
    visit_sphere(
        lf, ray, sampling, wrap,
        [&](int col, int row, double w, const SphereCamera& cam, double denom, double xf, double yf) {
          double sum = 0, known = 0;
          view_known(lf.layer_index(col, row), xf, yf, sum, known);
          if (known == 0) return;
          t_sum += w * (sum + known * dot(sub(cam.position, o), cam.forward)) / denom;
          weight += w * known;
        });
    return weight >= 0.5 ? t_sum / weight : kNone;
  }
  const TwoPlane& t = lf.geometry().two_plane;
  if (d.z == 0) return kNone;
  double sum = 0, weight = 0;
  visit_two_plane(lf, ray, sampling, wrap, [&](int c, int r, double w, double xf, double yf) {
    double vs = 0, vw = 0;
    view_known(r * lf.cols() + c, xf, yf, vs, vw);
    sum += w * vs;
    weight += w * vw;
  });
  if (!(weight >= 0.5)) return kNone;
  const double sign = t.st_z > t.uv_z ? 1.0 : t.st_z < t.uv_z ? -1.0 : 0.0;
  return (t.uv_z + sign * (sum / weight) - o.z) / d.z;
}

RayLookup lookup_ray(const LightField& table, const Ray& ray, Sampling sampling, Wrap wrap) {
  RayLookup out;
  if (table.content() != Content::ray_table ||
      table.geometry().parameterization != Parameterization::two_plane)
    return out;
  Acc acc;
  sample_two_plane(table, ray, sampling, wrap, true, acc);
  Rgba pos = acc.get(0), dir = acc.get(1);
  out.valid = dir.a;
  if (dir.a < 0.5f || pos.a <= 0) return out;
  double len = std::sqrt(double(dir.r) * dir.r + double(dir.g) * dir.g + double(dir.b) * dir.b);
  if (len == 0) return out;
  // Invalid texels are all zero and valid ones have pos.w = 1, so dividing by pos.w averages
  // the positions of the valid samples only.
  out.ray.pos = {pos.r / pos.a, pos.g / pos.a, pos.b / pos.a};
  out.ray.dir = {dir.r / len, dir.g / len, dir.b / len};
  return out;
}

Ray ray_through(const Vec3& eye, const Vec3& target) {
  return {eye, {target.x - eye.x, target.y - eye.y, target.z - eye.z}};
}

}  // namespace lightshop::lightfield
