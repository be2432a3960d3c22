//! requires:
// Random numbers and lens samples for progressive refinement (docs/language.md, "Progressive
// refinement"). Integer arithmetic only, which GLSL defines modulo 2^32, so that every driver and
// the interpreter give the same bits.
//! function: ls_pcg3d
// Jarzynski and Olano's pcg3d hash ("Hash Functions for GPU Rendering", JCGT 2020).
uvec3 ls_pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}
//! function: ls_random_words
// The pixel is floored, and clamped to the range of int so that the conversion is defined; a NaN
// coordinate counts as 0.
uvec3 ls_random_words(vec2 pixel, int index) {
  vec2 f = clamp(floor(pixel), vec2(-2147483520.0), vec2(2147483520.0));
  if (isnan(f.x)) f.x = 0.0;
  if (isnan(f.y)) f.y = 0.0;
  return ls_pcg3d(uvec3(uvec2(ivec2(f)), uint(index)));
}
//! function: ls_random
float ls_random(vec2 pixel, int index) {
  return float(ls_random_words(pixel, index).x >> 8u) * (1.0 / 16777216.0);
}
//! function: ls_random2
vec2 ls_random2(vec2 pixel, int index) {
  return vec2(ls_random_words(pixel, index).xy >> 8u) * (1.0 / 16777216.0);
}
//! function: ls_lens_sample
// Cell `index` of a 2^b × 2^b grid, b from `count` (a power of four, rounded down, at most 4096):
// the index's 2b bits reversed, then split into x (even bits) and y (odd bits), so that each
// prefix of 4^k indices covers every 2^k × 2^k block once.
vec2 ls_lens_sample(int index, int count) {
  int bits = count >= 4096 ? 6 : count >= 1024 ? 5 : count >= 256 ? 4 : count >= 64 ? 3 : count >= 16 ? 2 : count >= 4 ? 1 : 0;
  uint cells = 1u << uint(2 * bits);
  uint r = uint(index) & (cells - 1u);  // the index modulo the cell count, also for negative ones
  r = ((r & 0x555u) << 1u) | ((r >> 1u) & 0x555u);    // reverse the 12 low bits: bits in pairs,
  r = ((r & 0x333u) << 2u) | ((r >> 2u) & 0x333u);    // pairs in nibbles,
  r = (r & 0x0F0u) | ((r & 0x00Fu) << 8u) | ((r >> 8u) & 0x00Fu);  // then the three nibbles
  r >>= uint(12 - 2 * bits);
  uvec2 xy = uvec2(r, r >> 1u) & 0x555u;  // even and odd bits, compacted
  xy = (xy | (xy >> 1u)) & 0x333u;
  xy = (xy | (xy >> 2u)) & 0x30Fu;
  xy = (xy | (xy >> 4u)) & 0x03Fu;
  // Centres at -1 + (2k + 1) / 2^b, with 1 / 2^b as a literal: a product is exact where a
  // quotient may not be.
  float half_width = bits == 6 ? 0.015625 : bits == 5 ? 0.03125 : bits == 4 ? 0.0625 : bits == 3 ? 0.125 : bits == 2 ? 0.25 : bits == 1 ? 0.5 : 1.0;
  return (vec2(xy) * 2.0 + 1.0) * half_width - 1.0;
}
