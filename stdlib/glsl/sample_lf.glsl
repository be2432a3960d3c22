//! requires: lf_common
//! per: lightfield
@LAYOUT@
uniform LsLightField ls_lightfield_@ID@;
// The runtime picks the texture layout per light field (docs/glsl-interface.md, "Texture
// layouts") and says which by defining LS_LF_@ID@_VOLUME; the 2D array is the default.
#ifdef LS_LF_@ID@_VOLUME
uniform sampler3D ls_lf_vol_@ID@;
#else
uniform sampler2DArray ls_lf_tex_@ID@;
#endif

// LS_LF_@ID@_SAMPLING, LS_LF_@ID@_WRAP and LS_LF_@ID@_IDENTITY, written above from the layout in
// the compile options (docs/glsl-interface.md, "Specialisation"), let the driver fold the mode
// selection away. Without them the uniforms decide, with the same result. LS_LF_@ID@_MODES
// declares `sampling`, `wrap` and `identity` so in each function of this light field (this one's
// and sample_depth's). LS_LF_@ID@_BY_KIND: no layout says whether the light field is sphere-plane
// (the volume layout is two-plane only), so the uniform's kind does.
#ifdef LS_LF_@ID@_SAMPLING
#define LS_LF_@ID@_MODES const int sampling = LS_LF_@ID@_SAMPLING; const int wrap = LS_LF_@ID@_WRAP; const bool identity = LS_LF_@ID@_IDENTITY
#else
#define LS_LF_@ID@_MODES int sampling = ls_lightfield_@ID@.sampling; int wrap = ls_lightfield_@ID@.wrap; bool identity = false
#endif
#if !defined(LS_LF_@ID@_SAMPLING) && !defined(LS_LF_@ID@_VOLUME)
#define LS_LF_@ID@_BY_KIND
#endif

vec4 ls_sample_lf_@ID@(LtRay ray) {
// LS_LF_@ID@_DECODE: the texels are encoded 8-bit values stored as plain GL_RGBA8, decoded per
// fetch (1: sRGB, 2: square root; ls_lf_texel).
#ifdef LS_LF_@ID@_DECODE
  const int decode = LS_LF_@ID@_DECODE;
#else
  const int decode = @DECODE_NONE@;
#endif
  LS_LF_@ID@_MODES;
#if defined(LS_LF_@ID@_SPHERE)
  return ls_lf_sphere(ls_lf_tex_@ID@, ls_lightfield_@ID@, ray, sampling, wrap, decode);
#else
#ifdef LS_LF_@ID@_BY_KIND
  if (ls_lightfield_@ID@.kind == @KIND_SPHERE_PLANE@) return ls_lf_sphere(ls_lf_tex_@ID@, ls_lightfield_@ID@, ray, sampling, wrap, decode);
#endif
  bool ok;
  vec4 c = ls_lf_coords(ls_lightfield_@ID@, ray, identity, ok);
#ifdef LS_LF_@ID@_VOLUME
  vec4 color = ls_lf_blend_volume(ls_lf_vol_@ID@, c.xy, c.zw, ls_lightfield_@ID@.viewsF, sampling, wrap, decode);
#else
  vec4 color = ls_lf_blend(ls_lf_tex_@ID@, c.xy, c.zw, ls_lightfield_@ID@.viewsF, sampling, wrap, decode);
#endif
  return ok ? color : vec4(0.0);
#endif
}
