// CameraDepth::focal_distance, in a file of its own with no light-field code: the page's
// WebAssembly module (web/wasm) builds this file too, so that its click to focus and the live
// window's compute the focal distance by one definition.
#include "camera_ray.h"
#include "lightshop/runtime/camera_depth.h"

namespace lightshop::runtime {

double CameraDepth::focal_distance(const scene::Camera& camera, int width, int height, int x, int y,
                                   double depth) {
  return focal_distance(scene::camera_frame(camera, static_cast<double>(width) / height), width, height, x, y,
                        depth);
}

double CameraDepth::focal_distance(const scene::CameraFrame& f, int width, int height, int x, int y,
                                   double depth) {
  using detail::dot;
  const detail::CameraRay r = detail::camera_ray(f, width, height, x, y);
  // The image plane's normal, toward the plane.
  scene::Vec3 n{f.right[1] * f.up[2] - f.right[2] * f.up[1], f.right[2] * f.up[0] - f.right[0] * f.up[2],
                f.right[0] * f.up[1] - f.right[1] * f.up[0]};
  const scene::Vec3 to_plane{f.lower_left[0] - f.position[0], f.lower_left[1] - f.position[1],
                             f.lower_left[2] - f.position[2]};
  const double len = std::sqrt(dot(n, n)) * (dot(n, to_plane) < 0 ? -1.0 : 1.0);
  return depth * dot(r.dir, n) / len;
}

}  // namespace lightshop::runtime
