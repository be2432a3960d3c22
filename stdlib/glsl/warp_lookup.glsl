//! requires: lf_common
//! per: lightfield
// Ray tables (docs/glsl-interface.md): layer 2k holds the warped ray's position and layer 2k+1
// its direction, both multiplied by the existence flag w (stored in both .w) at upload, so that
// filtering across the edge of the table's "no ray" region averages only rays that exist.
// LS_RT_@ID@_SAMPLING, LS_RT_@ID@_WRAP and LS_RT_@ID@_IDENTITY, written from the layout in the
// compile options (docs/glsl-interface.md, "Specialisation"), let the driver fold the modes and,
// for an identity transform, both matrix products away. Without them the uniforms decide.
@RT_LAYOUT@
uniform LsLightField ls_raytable_@ID@;
uniform sampler2DArray ls_rt_tex_@ID@;

LtRay ls_warp_lookup_@ID@(LtRay ray) {
#ifdef LS_RT_@ID@_SAMPLING
  const int sampling = LS_RT_@ID@_SAMPLING;
  const int wrap = LS_RT_@ID@_WRAP;
  const bool identity = LS_RT_@ID@_IDENTITY;
#else
  int sampling = ls_raytable_@ID@.sampling;
  int wrap = ls_raytable_@ID@.wrap;
  bool identity = false;
#endif
  bool ok;
  vec4 c = ls_lf_coords(ls_raytable_@ID@, ray, identity, ok);
  vec2 n = ls_raytable_@ID@.viewsF;
  float q = sampling == @SAMPLING_QUADRALINEAR@ ? 1.0 : 0.0;
  vec2 base = c.xy + vec2(0.5 - 0.5 * q);
  vec2 i0 = floor(base);
  vec2 f = (base - i0) * q;
  vec4 idx = vec4(i0, i0 + vec2(1.0));
  vec4 nn = vec4(n, n);
  vec4 last = nn - vec4(1.0);
  vec4 valid = wrap == 0 ? step(vec4(0.0), idx) * step(idx, last) : vec4(1.0);
  idx = wrap == 2 ? idx - nn * floor((idx + vec4(0.5)) / nn) : clamp(idx, vec4(0.0), last);
  vec4 w = vec4((1.0 - f.x) * valid.x, f.x * valid.z, (1.0 - f.y) * valid.y, f.y * valid.w);
  vec4 l = 2.0 * vec4(idx.y * n.x + idx.x, idx.y * n.x + idx.z, idx.w * n.x + idx.x, idx.w * n.x + idx.z);
  vec4 pos = (texture(ls_rt_tex_@ID@, vec3(c.zw, l.x)) * w.x + texture(ls_rt_tex_@ID@, vec3(c.zw, l.y)) * w.y) * w.z +
             (texture(ls_rt_tex_@ID@, vec3(c.zw, l.z)) * w.x + texture(ls_rt_tex_@ID@, vec3(c.zw, l.w)) * w.y) * w.w;
  vec4 dir = (texture(ls_rt_tex_@ID@, vec3(c.zw, l.x + 1.0)) * w.x + texture(ls_rt_tex_@ID@, vec3(c.zw, l.y + 1.0)) * w.y) * w.z +
             (texture(ls_rt_tex_@ID@, vec3(c.zw, l.z + 1.0)) * w.x + texture(ls_rt_tex_@ID@, vec3(c.zw, l.w + 1.0)) * w.y) * w.w;
  // Rays exist where most of the blended samples had one; the average is over those that did.
  if (!ok || dir.w < 0.5) return LtRay(vec3(0.0), vec3(0.0));
  vec3 p = pos.xyz / dir.w;
  vec3 d = normalize(dir.xyz);
  if (identity) return LtRay(p, d);
  return LtRay((ls_raytable_@ID@.localToWorld * vec4(p, 1.0)).xyz, mat3(ls_raytable_@ID@.localToWorld) * d);
}
