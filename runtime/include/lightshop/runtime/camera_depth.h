#pragma once
// The depth a program's camera sees (docs/depth.md, "Depth out"): for a pixel of the output, the
// view camera's ray through the pixel's centre from the centre of its lens (the ray LiGetRay gives
// for lens sample (0, 0)), and the nearest depth in front of the camera that the light fields the
// program samples put on it (each as LiSampleDepth reads it, with the scene's sampling, wrap and
// transform). Light fields without depth are skipped; when none has depth it is R0008. Used by
// `lsrender --focus-at`, `--aov depth` and `--rgbd`, on either backend, and by the live window's
// click to focus.
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/runtime/image.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime {

// Depth per pixel along the unit ray (+infinity where the ray meets nothing), rows top first.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> depth;
};

class CameraDepth {
 public:
  // Loads light fields `ids` of `scene` as a render does and keeps those with depth. nullopt with
  // R0008 (or the load's R0004) in `diagnostics` when none of them has depth.
  static std::optional<CameraDepth> load(const scene::Scene& scene, const std::vector<int>& ids,
                                         DiagnosticList& diagnostics);
  // The depth at pixel (x, y), from the lower left, of a width × height output through scene
  // camera `camera`: the distance along the ray (+infinity: nothing).
  double at(const scene::Scene& scene, int camera, int width, int height, int x, int y) const;
  // The same through `camera` itself (a camera as moved in a window, not yet in the scene).
  double at(const scene::Camera& camera, int width, int height, int x, int y) const;
  DepthImage image(const scene::Scene& scene, int camera, int width, int height) const;
  // The focal distance (along the camera's axis, as scenes give it) that puts the point at depth
  // `depth` seen through pixel (x, y) on the focal plane.
  static double focal_distance(const scene::Scene& scene, int camera, int width, int height, int x, int y,
                               double depth);
  static double focal_distance(const scene::Camera& camera, int width, int height, int x, int y,
                               double depth);
  // The same through a camera's frame for this output (scene::camera_frame), as the page has it
  // (its WebAssembly module calls this one; runtime/src/focal_distance.cpp).
  static double focal_distance(const scene::CameraFrame& frame, int width, int height, int x, int y,
                               double depth);

  // Focus where one looks (`lsrender --focus-at X,Y`, the live window's Shift+click): `camera`'s
  // focal distance set to the depth its centre ray through pixel (x, y), from the lower left,
  // meets. nullopt, and `camera` unchanged, where the ray meets no depth.
  struct Focus {
    double depth = 0;     // along the ray
    double distance = 0;  // the focal distance set, along the camera's axis
  };
  std::optional<Focus> focus(scene::Camera& camera, int width, int height, int x, int y) const;

 private:
  struct Source {
    lightfield::LightField data;
    scene::Mat4 to_local;
    lightfield::Sampling sampling = lightfield::Sampling::quadralinear;
    lightfield::Wrap wrap = lightfield::Wrap::border;
  };
  std::vector<Source> sources_;
};

// `camera`'s focal distance set to `distance` (the image-plane form's focal_distance, the look-at
// form's focus_distance).
void set_focal_distance(scene::Camera& camera, double distance);

// Writes a depth map: PFM (one channel, rows bottom-up as the format has them) or float EXR (one
// channel `Z`), chosen by the extension; +infinity stays +infinity. Atomic. Error R0201.
void write_depth_image(const DepthImage& depth, const std::filesystem::path& path);

// Colour and depth side by side, the Looking Glass RGB-D convention: `colour` over black on the
// left, the depth map on the right in grey, nearest white: the code value is 255 · (1/d − 1/far) /
// (1/near − 1/far) over the finite depths of the image (near and far their least and greatest;
// all white when they are equal), black where nothing was met. Twice `colour`'s width.
Image rgbd_image(const Image& colour, const DepthImage& depth);

}  // namespace lightshop::runtime
