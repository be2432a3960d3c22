#pragma once
// The GLSL implementations of the standard library, as snippets the compiler stitches together.
// Format (docs/glsl-interface.md): a header of `//! key: value` lines, then GLSL text.
//   //! requires: a b c     snippets emitted before this one
//   //! per: lightfield     instantiated once per light-field id (`@ID@` replaced)
// Anywhere, `@NUM_CAMERAS@` is replaced by the camera count, and `@SAMPLING_NEAREST@`-style
// names by the integers of the mode table (modes/modes.def: `@<TYPE>_<NAME>@`, upper case); a line `@LAYOUT@`
// becomes the light field's layout as `#define LS_LF_@ID@_*` lines (nothing without one).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/modes/modes.h"

namespace lightshop::stdlib {

struct Snippet {
  std::string name;                    // file name without ".glsl"
  std::vector<std::string> requires_;  // names of snippets this one needs
  bool per_lightfield = false;         // instantiated per light-field id
  std::string body;                    // the text after the header, the mode constants replaced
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
  modes::Sampling sampling = modes::Traits<modes::Sampling>::default_value;
  modes::Wrap wrap = modes::Traits<modes::Wrap>::default_value;
  bool identity = true;  // the scene transform is the identity
  bool volume = false;   // the volume layout (a 3D texture, modes::Layout::volume), else a 2D array of views
  bool sphere = false;   // a sphere-plane light field
  modes::Decode decode = modes::Decode::none;  // how 8-bit texels are decoded per fetch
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
