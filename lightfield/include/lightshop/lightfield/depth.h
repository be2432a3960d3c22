#pragma once
// Depth maps (docs/lightfield-format.md, "Depth"): reading and writing one-channel maps, the one
// check every entry point applies to depth values, and the two-plane relation between disparity
// (the HCI benchmark's convention) and depth.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield {

// Refuses (codes::depth_value) a negative value or minus infinity, naming the first one's
// pixel; NaN (unknown) and +infinity (nothing there) are allowed. `width` names pixels.
void check_depth_values(const std::string& source, std::span<const float> values, int width = 0);

struct DepthMap {
  int width = 0, height = 0;
  std::vector<float> values;  // rows top first
};

// A one-channel map: PFM (`Pf`, or `PF` whose first channel is read; rows bottom-up in the
// file, values times |scale| as the benchmark's reader does), float or half EXR, or 16-bit PNG
// (the integer sample). Every value is multiplied by `scale`. The size is checked against
// expected_w x expected_h (when nonzero) before the samples are read. Values are not checked
// (a disparity map may be negative): callers apply check_depth_values to depths.
// Errors: codes::depth_decode (undecodable, 8-bit, truncated), codes::depth_size, codes::limit.
DepthMap read_depth_map(const std::filesystem::path& path, double scale = 1, int expected_w = 0,
                        int expected_h = 0);

// Writes a one-channel little-endian PFM (`Pf`, scale -1, rows bottom-up as the format wants),
// atomically.
void write_pfm(const std::filesystem::path& path, int width, int height, std::span<const float> values);

// Two-plane light fields. Disparity is the HCI benchmark's: pixels a point moves per step of
// one camera column, positive for points nearer than the st plane (a point moves left in the
// image as the camera moves right). With D the distance from the uv plane to the st plane, du
// the camera spacing and p the pixel width on the st plane:
//   depth = D / (1 + disparity * p / du),   disparity = (D / depth - 1) * du / p.
// The benchmark's own disp2depth (toolkit/scenes/base_scene.py) is this relation with D the
// focus distance, du the baseline and p = sensor / resolution * focus / focal length.
// Lightfields with one column use the row spacing. Throws Error (codes::depth_estimate) for
// sphere-plane geometry or a single view.
struct DisparityGeometry {
  double plane_distance = 1;   // D
  double step_over_pixel = 1;  // du / p
  // Pixels a point moves per camera row step, per pixel it moves per column step (both
  // positive disparity conventions: down the rows a near point moves up the image).
  double row_ratio = 1;
};
DisparityGeometry disparity_geometry(const Geometry& g, int width, int height);
// +infinity where the disparity is that of a point at infinity; negative (behind the cameras)
// where it is beyond: callers refuse those.
double depth_from_disparity(const DisparityGeometry& dg, double disparity);
double disparity_from_depth(const DisparityGeometry& dg, double depth);

}  // namespace lightshop::lightfield
