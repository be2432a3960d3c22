//! requires: lf_common
// What LiSampleDepth returns where a ray meets nothing: LI_NO_DEPTH of library.def (GLSL has no
// infinity every driver keeps, so the library's is a large finite value; docs/language.md, "Depth").
const float ls_no_depth = 1.0e30;

// LiSampleDepth on a sphere-plane light field: the cameras ls_lf_sphere blends, each with its
// texels' (depth · e, e) fetched where the ray meets its image plane. A camera's depth is along
// its own axis, so each gives the t where the ray meets the plane at that depth,
// (depth + dot(position - o, forward)) / dot(d, forward), and those are blended with the colour
// weights over the known depths (lightfield::sample_depth does the same on the CPU).
float ls_lf_sphere_depth(sampler2DArray tex, LsLightField lf, LtRay ray, int sampling, int wrap) {
  LsSphereCameras c = ls_sphere_cameras(lf, ray, sampling, wrap);
  if (!c.hit) return ls_no_depth;
  float tSum = 0.0;
  float known = 0.0;
  for (int k = 0; k < 4; ++k) {
    LsSphereCamera cam = ls_sphere_camera(lf, c, k);
    if (cam.weight == 0.0) continue;
    vec2 t = textureLod(tex, vec3(cam.st, cam.layer), 0.0).xy;
    vec3 position = lf.sphere.xyz + lf.sphere.w * cam.normal;
    tSum += cam.weight * (t.x + t.y * dot(position - c.o, -cam.normal)) / cam.denom;
    known += cam.weight * t.y;
  }
  return known >= 0.5 ? tSum / known : ls_no_depth;
}
