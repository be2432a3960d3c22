#pragma once
// The CPU reference sampler, written straight from docs/lightfield-format.md (two-plane) and
// docs/lightfield-format.md (sphere-plane, ray tables). The GL renderer is tested against it.

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/types.h"
#include "lightshop/modes/modes.h"

namespace lightshop::lightfield {

// The scene's own modes (modes/modes.def): one type from the scene file to the sampler.
using Sampling = modes::Sampling;
using Wrap = modes::Wrap;

// The colour a ray sees, linear premultiplied. The ray is in the light field's local frame
// (apply the inverse scene transform first); its direction need not be unit length.
Rgba sample(const LightField& lf, const Ray& ray, Sampling sampling = Sampling::quadralinear,
            Wrap wrap = Wrap::border);

// A ray-table lookup (LiWarpRayLookup): the interpolated position and direction. `valid` is the
// interpolated direction weight (the tables' dir.w); a ray exists where it is >= 0.5, and then
// `ray.dir` is the interpolated direction, normalised. Otherwise ray.pos = ray.dir = 0.
struct RayLookup {
  Ray ray;
  float valid = 0;
};
RayLookup lookup_ray(const LightField& table, const Ray& ray, Sampling sampling = Sampling::quadralinear,
                     Wrap wrap = Wrap::border);

// The depth a ray meets (LiSampleDepth; docs/language.md, "Depth"): the ray parameter t of the
// point the depth maps put on the ray, `ray.pos + t * ray.dir`, with the depths of the views and
// texels `sample` blends blended with the same weights, over the finite ones only (sphere-plane:
// each camera's depth, along its own axis, becomes the t where the ray meets the plane at that
// depth, and those t are blended). +infinity where less than half of the blend's weight has a
// finite depth, for rays parallel to the planes (two-plane), rays that miss the camera sphere
// (sphere-plane), and for light fields without depth. The ray is in the light field's local frame.
double sample_depth(const LightField& lf, const Ray& ray, Sampling sampling = Sampling::quadralinear,
                    Wrap wrap = Wrap::border);

// A pinhole ray from `eye` toward point `target` (helpers for tests and tools).
Ray ray_through(const Vec3& eye, const Vec3& target);

}  // namespace lightshop::lightfield
