#pragma once
// Depth from a two-plane light field's own views (docs/depth.md): a colour and gradient cost
// over the views of the centre cross, occlusion-aware (half-arms, then the views a first
// half-resolution pass says see the point), guided aggregation, semi-global smoothing,
// winner-take-all with sub-label refinement, and an edge-aware weighted median. CPU, std::thread;
// the result does not depend on the thread count.

#include <functional>
#include <string>
#include <vector>

#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield {

struct DepthEstimateOptions {
  // Disparity range searched, pixels per column step (depth.h): the HCI benchmark's scenes lie
  // within -4..4. The first pass narrows it to what the scene occupies.
  double disparity_min = -4, disparity_max = 4;
  double step = 0.1;  // between labels; the parabola through the best three refines it
  int threads = 0;    // 0: every core
  // (stage, done, total), serialised; stages "first pass", "cost" and "smooth".
  std::function<void(const std::string&, int, int)> progress;
};

// Limits checked before memory is spent: at most kMaxDepthLabels labels.
inline constexpr int kMaxDepthLabels = 4096;

struct DisparityMap {
  int width = 0, height = 0;
  std::vector<float> values;  // rows top first, pixels per column step (HCI convention)
};

// The centre view's disparity (view cols/2, rows/2). Throws Error (codes::depth_estimate) for
// sphere-plane light fields, ray tables, or fewer than two views in the centre cross;
// codes::usage for a bad range or step.
DisparityMap estimate_disparity(const LightField& lf, const DepthEstimateOptions& options = {});

// Per-view depth from the centre view's disparity: each view's map is the centre's, reprojected
// (nearer points win; holes filled from the farther side), then converted to depth (depth.h).
std::vector<float> depth_from_centre_disparity(const LightField& lf, const DisparityMap& centre);

}  // namespace lightshop::lightfield
