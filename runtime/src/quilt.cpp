#include "lightshop/runtime/quilt.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <string>

#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

scene::Vec3 add(const scene::Vec3& a, const scene::Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
scene::Vec3 sub(const scene::Vec3& a, const scene::Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
scene::Vec3 mul(const scene::Vec3& a, double k) {
  return {a[0] * k, a[1] * k, a[2] * k};
}
double dot(const scene::Vec3& a, const scene::Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
scene::Vec3 cross(const scene::Vec3& a, const scene::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
scene::Vec3 unit(const scene::Vec3& a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? mul(a, 1 / l) : a;
}

// Distance from the lens centre to the image plane, along the plane's normal.
double image_distance(const scene::CameraFrame& f) {
  return std::abs(dot(sub(f.lower_left, f.position), unit(cross(f.right, f.up))));
}

}  // namespace

scene::CameraFrame quilt_view_camera(const scene::CameraFrame& center, int index, int views,
                                     double view_cone_degrees) {
  const double theta =
      views > 1 ? view_cone_degrees * kPi / 180 * (static_cast<double>(index) / (views - 1) - 0.5) : 0.0;
  const double focus = center.focal_distance;
  const double offset = focus * std::tan(theta);
  const scene::Vec3 along = mul(unit(center.right), offset);
  scene::CameraFrame f = center;
  f.position = add(center.position, along);
  // P' = p' + (F − p')·d/D with F the centre camera's focus-plane point: the image plane moves by
  // the offset times (1 − d/D), so the focus-plane rectangle stays where it was.
  f.lower_left = add(center.lower_left, mul(along, 1 - image_distance(center) / focus));
  return f;
}

namespace {

// Either backend: both take the cameras per frame and say which one the program reads.
template <typename R>
Quilt render_quilt_with(R& renderer, int tile_width, int tile_height, const QuiltLayout& layout,
                        const QuiltProgress& progress) {
  const std::vector<scene::Camera> saved = renderer.scene().cameras;
  const int slot = renderer.view_camera();
  std::vector<scene::Camera> cameras = saved;
  if (cameras.size() <= static_cast<size_t>(slot)) cameras.resize(static_cast<size_t>(slot) + 1);
  const scene::CameraFrame center =
      scene::camera_frame(cameras[static_cast<size_t>(slot)], static_cast<double>(tile_width) / tile_height);

  Quilt quilt;
  quilt.image.width = layout.cols * tile_width;
  quilt.image.height = layout.rows * tile_height;
  try {
    quilt.image.rgba.assign(static_cast<size_t>(quilt.image.width) * quilt.image.height * 4, 0.0f);
  } catch (const std::bad_alloc&) {
    throw Error(codes::memory,
                "out of memory: a quilt of " + std::to_string(quilt.image.width) + "x" +
                    std::to_string(quilt.image.height) + " pixels needs " +
                    std::to_string((static_cast<size_t>(quilt.image.width) * quilt.image.height * 16) >> 20) +
                    " MiB (float RGBA), more than the process can get");
  }
  struct Restore {
    R& r;
    const std::vector<scene::Camera>& cameras;
    ~Restore() { r.update_cameras(cameras); }
  } restore{renderer, saved};
  const int n = layout.views();
  for (int i = 0; i < n; ++i) {
    const scene::CameraFrame f = quilt_view_camera(center, i, n, layout.view_cone_degrees);
    scene::Camera& c = cameras[static_cast<size_t>(slot)];
    c.form = scene::Camera::Form::ImagePlane;
    static_cast<scene::ImagePlaneGeometry&>(c) = f;
    c.focal_distance = f.focal_distance;
    renderer.update_cameras(cameras);
    const Image tile = render_accumulated(renderer, tile_width, tile_height, layout.frames);
    // Rows top first: view i's tile row, counted from the bottom, is i / cols.
    const int x0 = (i % layout.cols) * tile_width,
              y0 = quilt.image.height - (i / layout.cols + 1) * tile_height;
    for (int y = 0; y < tile_height; ++y)
      std::memcpy(&quilt.image.rgba[(static_cast<size_t>(y0 + y) * quilt.image.width + x0) * 4],
                  &tile.rgba[static_cast<size_t>(y) * tile_width * 4],
                  static_cast<size_t>(tile_width) * 4 * sizeof(float));
    if (progress) progress(i + 1, n);
  }

  // The geometry in the centre camera's frame: the lens centres span ±D·tan(cone/2) on z = 0, the
  // image rectangle scaled onto the focus plane lies at z = −D.
  const double focus = center.focal_distance, scale = focus / image_distance(center);
  const scene::Vec3 r = unit(center.right), u = unit(center.up);
  const scene::Vec3 corner = sub(center.lower_left, center.position);
  const double half = n > 1 ? focus * std::tan(layout.view_cone_degrees * kPi / 360) : 0.0;
  quilt.geometry.uv_min = {-half, 0};
  quilt.geometry.uv_max = {half, 0};
  quilt.geometry.uv_z = 0;
  quilt.geometry.st_min = {dot(corner, r) * scale, dot(corner, u) * scale};
  quilt.geometry.st_max = {quilt.geometry.st_min.x + std::sqrt(dot(center.right, center.right)) * scale,
                           quilt.geometry.st_min.y + std::sqrt(dot(center.up, center.up)) * scale};
  quilt.geometry.st_z = -focus;
  return quilt;
}

}  // namespace

Quilt render_quilt(Renderer& renderer, int tile_width, int tile_height, const QuiltLayout& layout,
                   const QuiltProgress& progress) {
  return render_quilt_with(renderer, tile_width, tile_height, layout, progress);
}

Quilt render_quilt(CpuRenderer& renderer, int tile_width, int tile_height, const QuiltLayout& layout,
                   const QuiltProgress& progress) {
  return render_quilt_with(renderer, tile_width, tile_height, layout, progress);
}

std::vector<ViewConeFit> view_cone_fits(const scene::CameraFrame& center, const scene::Scene& scene,
                                        const std::map<int, lightfield::Geometry>& sampled) {
  std::vector<ViewConeFit> fits;
  const double focus = center.focal_distance;
  if (!(focus > 0)) return fits;
  for (const auto& [id, g] : sampled) {
    if (g.parameterization != lightfield::Parameterization::two_plane) continue;
    const lightfield::TwoPlane& tp = g.two_plane;
    scene::Mat4 to_world = scene::identity();
    std::string name;
    if (id >= 0 && id < static_cast<int>(scene.lightfields.size())) {
      to_world = scene.lightfields[static_cast<size_t>(id)].transform;
      name = scene.lightfields[static_cast<size_t>(id)].name;
    }
    const std::optional<scene::Mat4> to_local = scene::inverse(to_world);
    if (!to_local) continue;
    // The lens centre and the sweep's direction (a unit step in the world) in the light field's frame.
    const scene::Vec3 p = scene::transform_point(*to_local, center.position);
    const scene::Vec3 r = scene::transform_direction(*to_local, unit(center.right));
    const double width = std::max(tp.uv_max.x - tp.uv_min.x, tp.uv_max.y - tp.uv_min.y);
    // "On the plane": within a thousandth of the distance between the planes (or of the plane's size).
    const double tolerance = 1e-3 * std::max({std::abs(tp.st_z - tp.uv_z), width, 1e-9});
    if (std::abs(p[2] - tp.uv_z) > tolerance) continue;
    const double lo[2] = {tp.uv_min.x, tp.uv_min.y}, hi[2] = {tp.uv_max.x, tp.uv_max.y};
    if (p[0] < lo[0] - tolerance || p[0] > hi[0] + tolerance || p[1] < lo[1] - tolerance ||
        p[1] > hi[1] + tolerance)
      continue;
    // The sweep p ± x·r stays in the rectangle (and on the plane) for |x| up to `half`.
    double half = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 2; ++k)
      if (std::abs(r[static_cast<size_t>(k)]) > 1e-12)
        half = std::min(half, std::min(hi[k] - p[static_cast<size_t>(k)], p[static_cast<size_t>(k)] - lo[k]) /
                                  std::abs(r[static_cast<size_t>(k)]));
    if (std::abs(r[2]) > 1e-12) half = std::min(half, tolerance / std::abs(r[2]));
    half = std::max(half, 0.0);
    if (!std::isfinite(half)) continue;
    fits.push_back({id, name, half, 2 * std::atan(half / focus) * 180 / kPi});
  }
  return fits;
}

std::vector<std::pair<std::string, std::string>> quilt_attributes(const Quilt& quilt) {
  return {{lightfield::kQuiltGeometryAttribute, lightfield::format_quilt_geometry(quilt.geometry)}};
}

}  // namespace lightshop::runtime
