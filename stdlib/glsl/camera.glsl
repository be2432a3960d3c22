//! requires: interaction
// Cameras (docs/scene-format.md). `lensRight`, `lensUp` and `focalScale` are derived by the runtime from
// the other fields so that a lens sample costs two multiply-adds and one normalize:
//   lensRight  = lensSize.x / 2 * normalize(right)
//   lensUp     = lensSize.y / 2 * normalize(up)
//   focalScale = focalDistance / (distance from position to the image plane)
// (the focal plane is parallel to the image plane, so the pinhole ray meets it at
// position + (P - position) * focalScale for every image-plane point P).
struct LsCamera {
  vec3 position;
  vec3 lowerLeft;
  vec3 right;
  vec3 up;
  vec2 lensSize;
  float focalDistance;
  vec3 lensRight;
  vec3 lensUp;
  float focalScale;
};
uniform LsCamera ls_cameras[@NUM_CAMERAS@];
@DISPLAY@

// The ray's two halves, so that the compiler can compute the per-pixel half once before a lens
// loop (docs/glsl-interface.md, "Camera rays in loops"): the focal point relative to the camera's
// position, F - position, which depends on the pixel only ...
vec3 ls_camera_focal(int camera, vec2 pixel) {
  if (camera < 0 || camera >= @NUM_CAMERAS@) return vec3(0.0);
  vec2 xy = pixel / ls_resolution;
  vec3 toImage = ls_cameras[camera].lowerLeft + xy.x * ls_cameras[camera].right + xy.y * ls_cameras[camera].up - ls_cameras[camera].position;
  return toImage * ls_cameras[camera].focalScale@DISPLAY_FOCAL@;
}

// ... and the ray through lens sample `lensSample` towards it: (L, F - L), normalised when `unit`.
// A direction of any length serves a ray that goes straight into a light-field sample, whose
// plane intersections do not depend on it.
LtRay ls_lens_ray(int camera, vec3 focal, vec2 lensSample, bool unit) {
  if (camera < 0 || camera >= @NUM_CAMERAS@) return LtRay(vec3(0.0), vec3(0.0));
  vec3 lensOffset = lensSample.x * ls_cameras[camera].lensRight + lensSample.y * ls_cameras[camera].lensUp;
  vec3 dir = focal - lensOffset;
  return LtRay(ls_cameras[camera].position + lensOffset@DISPLAY_POSITION@, unit ? normalize(dir) : dir);
}

LtRay ls_get_ray(int camera, vec2 pixel, vec2 lensSample) {
  return ls_lens_ray(camera, ls_camera_focal(camera, pixel), lensSample, true);
}
