#pragma once
// A light field's GL texture as the renderer keeps it: shared by renderer.cpp (binding and
// specialisation) and upload.cpp (creating it from the data).
#include <chrono>

#include "lightshop/runtime/renderer.h"

namespace lightshop::runtime {

struct Renderer::Texture {
  unsigned id = 0;
  unsigned target = GL_TEXTURE_2D_ARRAY;      // or GL_TEXTURE_3D: the volume layout
  modes::Kind kind = modes::Kind::two_plane;  // the `kind` uniform (docs/glsl-interface.md)
  // Encoded bytes in plain GL_RGBA8 the program decodes per fetch (ls_lf_texel).
  modes::Decode decode = modes::Decode::none;
  lightfield::Geometry geometry;
  int unit = 0;
  // The depth texture (docs/glsl-interface.md, "Depth"), made when a program reads the light
  // field's depth: a GL_RG32F 2D array of (depth · e, e) per view; 0 when there is none.
  unsigned depth_id = 0;
  int depth_unit = 0;
  bool has_depth = false;  // the light field has depth and is two-plane (whether uploaded or not)
};

// Milliseconds since `start`, for StartupTimes.
inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace lightshop::runtime
