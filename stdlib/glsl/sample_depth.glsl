//! requires: sample_lf depth_common
//! per: lightfield
// Depth (docs/glsl-interface.md, "Depth"): layer k of ls_lf_depth_K holds view k's depth map as
// (depth · e, e), e = 1 where the depth is finite and 0 where it is unknown (NaN) or nothing
// (+inf), so that the blend LiSampleLF makes of the colours, made of these texels, is the
// weighted sum of the known depths (x) and their weight (y). The light field's uniforms and
// layout defines are sample_lf's; this texture is always a 2D array of views.
uniform sampler2DArray ls_lf_depth_@ID@;

float ls_sample_depth_@ID@(LtRay ray) {
  LS_LF_@ID@_MODES;  // sample_lf's (and LS_LF_@ID@_BY_KIND)
#if defined(LS_LF_@ID@_SPHERE)
  return ls_lf_sphere_depth(ls_lf_depth_@ID@, ls_lightfield_@ID@, ray, sampling, wrap);
#else
#ifdef LS_LF_@ID@_BY_KIND
  if (ls_lightfield_@ID@.kind == @KIND_SPHERE_PLANE@) return ls_lf_sphere_depth(ls_lf_depth_@ID@, ls_lightfield_@ID@, ray, sampling, wrap);
#endif
  bool ok;
  vec4 c = ls_lf_coords(ls_lightfield_@ID@, ray, identity, ok);
  vec2 known = ls_lf_blend(ls_lf_depth_@ID@, c.xy, c.zw, ls_lightfield_@ID@.viewsF, sampling, wrap, 0).xy;
  // A depth exists where at least half of the blend had one; it is the mean of those that did.
  if (!ok || !(known.y >= 0.5)) return ls_no_depth;
  vec3 p = identity ? ray.pos : (ls_lightfield_@ID@.worldToLocal * vec4(ray.pos, 1.0)).xyz;
  vec3 d = identity ? ray.dir : mat3(ls_lightfield_@ID@.worldToLocal) * ray.dir;
  vec2 planes = ls_lightfield_@ID@.planeZ;
  // Depth is measured from the uv plane toward the st plane, perpendicular to both.
  float z = planes.x + sign(planes.y - planes.x) * (known.x / known.y);
  return (z - p.z) / d.z;
#endif
}
