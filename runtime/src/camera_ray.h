#pragma once
// The view camera's centre ray through a pixel (CameraDepth, camera_depth.h): shared by the depth
// lookup (camera_depth.cpp) and the focal distance (focal_distance.cpp), which the page's
// WebAssembly module builds too (docs/web.md, "Click to focus").
#include <cmath>

#include "lightshop/scene/scene.h"

namespace lightshop::runtime::detail {

inline double dot(const scene::Vec3& a, const scene::Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

struct CameraRay {
  scene::Vec3 pos, dir;  // dir unit length
};

// The ray LiGetRay gives for pixel centre (x + 0.5, y + 0.5) and lens sample (0, 0).
inline CameraRay camera_ray(const scene::CameraFrame& f, int width, int height, int x, int y) {
  const double px = (x + 0.5) / width, py = (y + 0.5) / height;
  CameraRay r;
  r.pos = f.position;
  for (int i = 0; i < 3; ++i) r.dir[i] = f.lower_left[i] + px * f.right[i] + py * f.up[i] - f.position[i];
  const double len = std::sqrt(dot(r.dir, r.dir));
  for (double& d : r.dir) d = len > 0 ? d / len : 0;
  return r;
}

}  // namespace lightshop::runtime::detail
