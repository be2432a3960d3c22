//! requires:
// Frame state (docs/glsl-interface.md, "Frame state"). Each uniform is declared only when the
// program (or another library function) uses it; the runtime skips locations of -1.
//! function: ls_resolution
uniform vec2 ls_resolution;
//! function: ls_time
uniform float ls_time;
//! function: ls_mouse
uniform vec4 ls_mouse;
//! function: ls_keys
uniform uint ls_keys[8];
//! function: ls_key_down
bool ls_key_down(int key) {
  if (key < 0 || key >= 256) return false;
  return ((ls_keys[key / 32] >> uint(key - (key / 32) * 32)) & 1u) != 0u;
}
//! function: ls_frame_index
uniform int ls_frame_index;
//! function: ls_frame_count
uniform int ls_frame_count;
