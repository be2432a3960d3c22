#pragma once
// Procedural light fields from a small deterministic CPU ray tracer, and ray tables.

#include <string>
#include <vector>

#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield {

struct SynthScene {
  std::string name;
  std::string description;
};
const std::vector<SynthScene>& synth_scenes();

struct SynthOptions {
  int cols = 9, rows = 9;
  int width = 128, height = 128;
  Parameterization parameterization = Parameterization::two_plane;
  int samples = 4;  // per pixel side: samples^2 stratified samples give antialiased alpha
  // Exact depth per view (LightField::depth): each pixel centre's ray to the first surface it
  // meets, along the camera's axis; +infinity where it meets none.
  bool depth = true;
  Progress progress;
  int threads = 0;
};

// Renders scene `name` (linear premultiplied rgba32f). Throws Error (codes::usage) for an
// unknown name. Byte-identical output for the same arguments.
LightField synthesize(const std::string& name, const SynthOptions& options = {});

struct SphereWarpOptions {
  double ior = 1.5;
  double radius = 1;
  Vec3 center{0, 0, 0};
  int cols = 8, rows = 8;
  int width = 128, height = 128;
  // The table's reach, in radii: the st plane spans centre ± coverage·R, the uv plane ± 1.6
  // coverage·R. A ray outside them is not in the table, so a camera closer than about 4 radii
  // sees the ball cut by straight edges at the default; from 1 (the ball alone) to 16.
  double coverage = 1.25;
  Progress progress;
  int threads = 0;
};

// The paper's glass ball as a ray table: each table ray, refracted through a sphere; dir.w = 0
// where it misses. Geometry: st plane through the centre spanning centre ± coverage·R (1.25 R by
// default), uv plane at centre.z + 4 R spanning centre ± 1.6 coverage·R (2 R)
// (docs/lightfield-format.md, "Ray tables").
LightField warp_sphere(const SphereWarpOptions& options = {});

}  // namespace lightshop::lightfield
