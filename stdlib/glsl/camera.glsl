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

LtRay ls_get_ray(int camera, vec2 pixel, vec2 lensSample) {
  if (camera < 0 || camera >= @NUM_CAMERAS@) return LtRay(vec3(0.0), vec3(0.0));
  vec2 xy = pixel / ls_resolution;
  vec3 position = ls_cameras[camera].position;
  vec3 toImage = ls_cameras[camera].lowerLeft + xy.x * ls_cameras[camera].right + xy.y * ls_cameras[camera].up - position;
  vec3 lensOffset = lensSample.x * ls_cameras[camera].lensRight + lensSample.y * ls_cameras[camera].lensUp;
  // F - L with F = position + toImage * focalScale and L = position + lensOffset.
  return LtRay(position + lensOffset, normalize(toImage * ls_cameras[camera].focalScale - lensOffset));
}
