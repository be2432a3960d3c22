#pragma once
// Quilts rendered from a program (docs/quilts.md): a horizontal sweep of cameras derived from the
// view camera as the Looking Glass convention defines it, one tile per camera.
//
//   runtime::QuiltLayout layout{8, 6};                 // 48 views, 35° view cone
//   runtime::Quilt q = runtime::render_quilt(renderer, 420, 560, layout);
//   runtime::write_image(q.image, lightfield::quilt_path("out.png", 8, 6, 0.75), ImageDepth::Default,
//                        runtime::quilt_attributes(q));
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/renderer.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime {

struct QuiltLayout {
  int cols = 1;
  int rows = 1;
  double view_cone_degrees = lightfield::kQuiltViewConeDegrees;  // in (0, 180)
  // Frames averaged per view for a program that reads LiFrameIndex() (runtime/accumulate.h).
  int frames = kDefaultFrameCount;
  int views() const { return cols * rows; }
};

// The camera of view `index` of `views` (0 the leftmost, views - 1 the rightmost): `center` moved
// along its image plane's right axis by D·tan(θ), θ = cone·(index/(views − 1) − ½) (0 for a single
// view), D its focal distance, with the image plane sheared so that the rectangle it shows on the
// focus plane stays the centre camera's. The lens, the focus distance and the image plane's axes
// are unchanged.
scene::CameraFrame quilt_view_camera(const scene::CameraFrame& center, int index, int views,
                                     double view_cone_degrees);

struct Quilt {
  Image image;  // cols·tile_width × rows·tile_height; view 0 the bottom-left tile, then rightward, then up
  // The views as a one-row two-plane light field in the centre camera's frame (x along `right`,
  // y along `up`, looking down −z): cameras on z = 0, the focus-plane rectangle at z = −D.
  lightfield::TwoPlane geometry;
};

// Renders the program once per view through quilt_view_camera(view camera of `renderer`, …),
// each view tile_width × tile_height (the look-at form takes its aspect from the tile). The
// renderer's cameras are restored afterwards. `progress(done, views)` is called after each view.
using QuiltProgress = std::function<void(int done, int views)>;
Quilt render_quilt(Renderer& renderer, int tile_width, int tile_height, const QuiltLayout& layout,
                   const QuiltProgress& progress = {});
// The same with the reference interpreter (`--backend cpu`).
Quilt render_quilt(CpuRenderer& renderer, int tile_width, int tile_height, const QuiltLayout& layout,
                   const QuiltProgress& progress = {});

// How far a quilt's sweep may move the view camera and keep its lens centre on a light field's
// camera plane (the uv rectangle a capture's cameras spanned). A real capture is small: HCI's
// 9×9 views span ±0.12 m, where the default 35° cone at a focus distance of 7.45 moves the lens
// ±2.35 m, and the outer views sample nothing but the plane's edge.
struct ViewConeFit {
  int lightfield = 0;            // its id in the scene
  std::string name;              // its scene name ("" when the scene has none)
  double half_width = 0;         // the largest offset each way along the camera's right axis
  double view_cone_degrees = 0;  // 2·atan(half_width / D): the widest cone that stays on the plane
};

// The fits of the two-plane colour light fields in `sampled` (by id, as the renderers'
// sampled_colour_geometries() give them; their transforms from `scene`) whose camera plane holds
// the lens centre of `center`. Light fields the camera is not on (one looked at from afar) have
// no fit. Ordered by id.
std::vector<ViewConeFit> view_cone_fits(const scene::CameraFrame& center, const scene::Scene& scene,
                                        const std::map<int, lightfield::Geometry>& sampled);

// The image attributes that let `lsfield import quilt` recover `quilt.geometry` exactly.
std::vector<std::pair<std::string, std::string>> quilt_attributes(const Quilt& quilt);

}  // namespace lightshop::runtime
