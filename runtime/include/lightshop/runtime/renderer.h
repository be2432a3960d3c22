#pragma once
// The renderer: a scene and a compiled ray-shading program bound to a GL context as
// docs/glsl-interface.md says, drawn as one full-screen pass into a float FBO and read back.
//
//   Renderer r(*context);
//   r.load_scene("scene.toml", diagnostics);        // cameras, light-field references, values
//   r.load_program("shader.lsl", diagnostics);      // compiled with the scene's symbols
//   r.set_uniform_text("stepSizeX", "0.1", diagnostics);
//   Image image = r.render(512, 512);
//
// Light fields are loaded and uploaded when a program first needs them, and only those the
// program uses. Errors with a place in a file (a scene key, a shader line) become diagnostics in
// the list the caller passes; failures without one throw runtime::Error.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/frame_state.h"
#include "lightshop/runtime/image.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime {

// How colour light fields are stored (docs/glsl-interface.md, "Texture layouts"). Auto: the
// volume wherever it fits (uncompressed two-plane colour within GL_MAX_3D_TEXTURE_SIZE), else
// the 2D array. The others force one, for measurements and tests.
enum class TextureLayout { Auto, Array, Volume };

class Renderer {
 public:
  explicit Renderer(Context& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The files diagnostics refer to (scene and shader).
  compiler::SourceManager& sources() { return *sources_; }
  const compiler::SourceManager& sources() const { return *sources_; }

  // Reads and parses a scene file. Light fields are not loaded yet. False on errors.
  bool load_scene(const std::filesystem::path& path, compiler::DiagnosticList& diagnostics);
  // A scene already parsed from this renderer's sources().
  void set_scene(scene::Scene scene);
  const scene::Scene& scene() const { return scene_; }
  // Replaces the cameras only (per frame, in a host engine): no recompilation, no reloading.
  void update_cameras(std::vector<scene::Camera> cameras) { scene_.cameras = std::move(cameras); }
  // Supplies light field `id` directly (tests, embedding); it replaces what the scene's path
  // would load.
  void set_lightfield(int id, lightfield::LightField lightfield);

  // Compiles LightShop source with the scene's symbols; a program that fails to compile leaves
  // the previous one in place. Light fields the program uses are loaded here (errors point at the
  // scene's `path`).
  bool load_program(const std::filesystem::path& path, compiler::DiagnosticList& diagnostics);
  bool set_program_source(const std::string& name, std::string text, compiler::DiagnosticList& diagnostics);
  // Hand-written GLSL with the interface it implements (benchmarks, tests, host engines). The
  // text must follow docs/glsl-interface.md.
  bool set_program_glsl(std::string glsl, compiler::ProgramInterface interface, compiler::DiagnosticList& diagnostics);
  const std::string& glsl() const { return glsl_; }
  const compiler::ProgramInterface& interface() const { return interface_; }
  bool has_program() const { return program_ != 0; }

  // Uniform values, applied in order over the program's defaults: the scene's [uniforms], then
  // these. `set_uniform_text` parses `--set` syntax: `0.5`, `true`, `1,2,3` or `[1, 2, 3]`.
  bool set_uniform_text(const std::string& name, const std::string& value, compiler::DiagnosticList& diagnostics);
  void set_uniform(const std::string& name, std::vector<double> values);
  void clear_uniform_overrides() { overrides_.clear(); }

  // `--camera`: camera id 0 (the view programs usually render) becomes the named camera.
  // Accepts a name or an integer id. False (with R0104 in the list) when the scene has none.
  bool set_view_camera(const std::string& name_or_id, compiler::DiagnosticList& diagnostics);
  // The scene camera that slot 0 renders through (0 unless set_view_camera chose another).
  int view_camera() const { return view_camera_.value_or(0); }

  FrameState& frame() { return frame_; }

  // Applies to light fields uploaded after the call (set it before load_program).
  void set_texture_layout(TextureLayout layout) { layout_ = layout; }
  // The layout light field `id` was uploaded in (Array or Volume), if it was.
  std::optional<TextureLayout> texture_layout(int id) const;

  // Draws one frame into the FBO of the given size (creating it as needed) and waits for it.
  void draw(int width, int height);
  // Reads the last frame back.
  Image read_back() const;
  Image render(int width, int height) {
    draw(width, height);
    return read_back();
  }
  // Embedding: draws the program straight into the framebuffer the host has bound, over the
  // rectangle (x, y, width, height) of its viewport (a "3D billboard": the object's screen
  // bounds), at normalised device depth `depth` so the host's depth test applies. The program
  // sees the whole viewport (LiResolution() is its size; pixels are gl_FragCoord, window
  // coordinates, so keep the viewport at the window's origin), and cameras map to the host's view. Blending and depth state are the host's: for premultiplied
  // output over the host's scene use glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
  void draw_into_current_framebuffer(int x, int y, int width, int height, float depth = 0.0f);

  // Copies the last frame onto the current window's back buffer (sRGB-encoded, over black,
  // scaled to fit). Window contexts only.
  void present_to_window(int window_width, int window_height);
  // The FBO's colour texture (GL_RGBA32F) of the last frame, for windows and host engines.
  unsigned color_texture() const { return color_texture_; }

  // Warnings gathered while binding (unknown uniforms in the scene, etc.).
  const compiler::DiagnosticList& warnings() const { return warnings_; }

 private:
  struct Texture;
  bool finish_program(std::string glsl, compiler::ProgramInterface interface, compiler::DiagnosticList& diagnostics);
  bool map_driver_log(const std::string& log, compiler::DiagnosticList& diagnostics);
  bool ensure_lightfields(const std::vector<int>& used, compiler::DiagnosticList& diagnostics);
  void upload(int id, const lightfield::LightField& lf);
  bool use_volume(const lightfield::LightField& lf) const;
  void upload_volume(const lightfield::LightField& lf, Texture& texture, scene::Wrap wrap);
  void bind_uniforms(int width, int height);
  int location(const std::string& name);
  void check_gl(const char* what) const;

  Context& context_;
  const Gl& gl_;
  std::unique_ptr<compiler::SourceManager> sources_;
  // The LightShop program behind the current shader (absent for raw GLSL): driver messages map to it.
  std::optional<compiler::FileId> program_file_;
  scene::Scene scene_;
  bool has_scene_ = false;
  std::map<int, lightfield::LightField> supplied_;
  std::map<int, std::unique_ptr<Texture>> textures_;
  std::optional<int> view_camera_;

  std::string glsl_;
  compiler::ProgramInterface interface_;
  unsigned program_ = 0;
  unsigned vao_ = 0;
  std::map<std::string, int> locations_;
  std::vector<std::pair<std::string, std::vector<double>>> overrides_;
  compiler::DiagnosticList warnings_;

  unsigned fbo_ = 0;
  unsigned color_texture_ = 0;
  int fbo_width_ = 0, fbo_height_ = 0;
  FrameState frame_;
  TextureLayout layout_ = TextureLayout::Auto;
};

}  // namespace lightshop::runtime
