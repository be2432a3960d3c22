#pragma once
// Explicit locations and bindings for the GLSL that becomes SPIR-V. OpenGL's SPIR-V path
// (GL 4.6 / ARB_gl_spirv) has no uniform names to look up, so every default-block uniform needs
// `layout(location = L)` and every sampler `layout(binding = B)` (docs/glsl-interface.md, "SPIR-V").
#include <map>
#include <string>

namespace lightshop::compiler {

struct ExplicitLayout {
  std::string text;                      // the GLSL with layout qualifiers added
  std::map<std::string, int> locations;  // uniform name → its first location
  std::map<std::string, int> bindings;   // sampler name → its texture unit
};

// Adds the qualifiers to each top-level `uniform` declaration, in declaration order: locations
// from 0, each uniform taking as many as its type occupies (a mat4 four, a struct the sum of its
// members, an array its element's times its size); samplers take bindings from 0, and the
// alternatives of one light field's texture (`ls_lf_tex_K` / `ls_lf_vol_K`) share one binding.
ExplicitLayout assign_explicit_layout(const std::string& glsl);

}  // namespace lightshop::compiler
