#pragma once
// The GLSL implementations of the standard library, as snippets the compiler stitches together.
// Format (docs/glsl-interface.md): a header of `//! key: value` lines, then GLSL text.
//   //! requires: a b c     snippets emitted before this one
//   //! per: lightfield     instantiated once per light-field id (`@ID@` replaced)
// Anywhere, `@NUM_CAMERAS@` is replaced by the camera count; a line `@LAYOUT@` becomes the
// light field's layout as `#define LS_LF_@ID@_*` lines (nothing without one).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::stdlib {

struct Snippet {
  std::string name;                    // file name without ".glsl"
  std::vector<std::string> requires_;  // names of snippets this one needs
  bool per_lightfield = false;         // instantiated per light-field id
  std::string_view body;               // the text after the header
};

// All snippets, sorted by name. Parsed once from the embedded files.
const std::vector<Snippet>& snippets();

// The snippet called `name`, or nullptr.
const Snippet* find_snippet(std::string_view name);

// How a runtime stores and samples one light field (docs/glsl-interface.md, "Specialisation").
// A program written for it reads these as constants, so the driver folds the mode selection (and,
// for an identity transform, the matrix products) away. A program written without one reads
// sampling, wrap and kind from the light field's uniforms and expects the 2D-array layout and
// texels that need no decoding.
struct LightFieldLayout {
  int sampling = 1;      // 0 nearest, 1 quadralinear
  int wrap = 0;          // 0 border, 1 clamp, 2 repeat
  bool identity = true;  // the scene transform is the identity
  bool volume = false;   // the volume layout (a 3D texture), else a 2D array of views
  bool sphere = false;   // a sphere-plane light field
  int decode = 0;        // 8-bit texels decoded per fetch: 0 none, 1 sRGB, 2 square root
  bool operator==(const LightFieldLayout&) const = default;
};

struct SnippetParameters {
  int lightfield_id = 0;
  int num_cameras = 1;
  const LightFieldLayout* layout = nullptr;  // per-light-field snippets: the light field's, if known
  bool display_rays = false;  // the camera snippet with display rays (CompileOptions::display_rays)
};

// The snippet's body with its placeholders replaced.
std::string instantiate(const Snippet& snippet, const SnippetParameters& parameters);

}  // namespace lightshop::stdlib
