#pragma once
// Which scene a shader is checked and rendered with, when none is named (docs/scene-format.md,
// "Finding a shader's scene"). One rule for lsc, lsrender and the language server:
//   1. a first-line directive `// lightshop: scene=PATH` (PATH relative to the shader's folder);
//   2. else `scene.toml` beside the shader.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace lightshop::scene {

struct SceneLocation {
  std::filesystem::path path;
  bool from_directive = false;   // found through the directive (else: scene.toml beside it)
  uint32_t directive_begin = 0;  // the directive's byte range in the shader, when there is one
  uint32_t directive_end = 0;
  uint32_t path_begin = 0;  // the PATH within the directive
  uint32_t path_end = 0;
};

// The scene for a shader with this text at `shader_path` (nullopt for an unsaved buffer: then
// only a directive with an absolute path, or one relative to the current folder, finds one).
// A directive is returned whether or not its file exists, so that a missing file is reported;
// `scene.toml` is returned only when it is a regular file.
std::optional<SceneLocation> find_scene(const std::string& shader_text,
                                        const std::optional<std::string>& shader_path);

// How a tool says which scene it found: "using scene PATH (named on the shader's first line)".
std::string describe(const SceneLocation& location);

}  // namespace lightshop::scene
