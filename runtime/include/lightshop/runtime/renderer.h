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
#include <array>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/display.h"
#include "lightshop/runtime/frame_state.h"
#include "lightshop/runtime/image.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime {

class LoopStatusBuffer;

// How colour light fields are stored (docs/glsl-interface.md, "Texture layouts"). Auto: the
// volume wherever it fits (uncompressed two-plane colour within GL_MAX_3D_TEXTURE_SIZE) and the
// data is not 8-bit in a plain GL_RGBA8 texel format, else the 2D array. The others force one, for
// measurements and tests.
enum class TextureLayout { Auto, Array, Volume };

// How 8-bit (rgba8: premultiplied, sRGB-encoded) colour light fields are stored
// (docs/glsl-interface.md, "Texel formats"; docs/performance.md has the measurements):
//   Linear (the default, Auto): the bytes decoded and re-quantised to linear 8-bit at upload, in a
//     GL_RGBA8 2D array: the texture unit filters linear light on llvmpipe's fast 8-bit path. The
//     re-quantisation costs precision below linear 1/255 (sRGB bytes 0–12 become 0 or 1/255).
//   Srgb: GL_SRGB8_ALPHA8; the texture unit decodes every texel before filtering: exact, but on
//     llvmpipe's float path (1.5–3× slower).
//   Encoded: GL_RGBA8 holding the sRGB bytes as they are; filtered encoded, decoded per fetch.
//   Square: the square root of linear light in 8 bits; filtered encoded, squared per fetch.
//   Raw: GL_RGBA8, never decoded: what a hand-written shader sees (benchmarks only; wrong colour).
enum class TexelFormat { Auto, Encoded, Srgb, Linear, Square, Raw };

// Where a program's preparation and its first frame went, in milliseconds (bench/startup_bench
// prints them; docs/performance.md, "Start-up"). Reset by each new program.
struct StartupTimes {
  double program_compile = 0;  // LightShop to GLSL, glslang's validation included
  double lightfield_read = 0;  // reading, decoding or mapping the light fields it samples
  double texel_convert = 0;    // 8-bit sRGB to linear bytes, where the texture format asks
  double texture_upload = 0;   // handing the texels to the driver
  double driver_compile = 0;   // glCompileShader and glLinkProgram
  // llvmpipe's compile to machine code, at one pixel drawn before the first frame (timed by the
  // driver watchdog, R0007), and the first frame itself, which finds the program compiled.
  double first_draw_compile = 0;
  double first_draw = 0;
};

class Renderer {
 public:
  explicit Renderer(Context& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The files diagnostics refer to (scene and shader).
  SourceManager& sources() { return *sources_; }
  const SourceManager& sources() const { return *sources_; }

  // Reads and parses a scene file. Light fields are not loaded yet. False on errors.
  bool load_scene(const std::filesystem::path& path, DiagnosticList& diagnostics);
  // A scene already parsed from this renderer's sources().
  void set_scene(scene::Scene scene);
  const scene::Scene& scene() const { return scene_; }
  // Replaces the cameras only (per frame, in a host engine): no recompilation, no reloading.
  void update_cameras(std::vector<scene::Camera> cameras) { scene_.cameras = std::move(cameras); }
  // Replaces the whole scene between frames (a host engine's attributes, at any time): cameras,
  // light-field transforms, sampling and wrap, uniform values. The program stays; it is linked
  // again only when what specialises it changed (a light field's sampling or wrap, or a transform
  // that becomes or stops being the identity), and light fields whose texture modes changed are
  // uploaded again. False, with diagnostics, when one cannot be loaded.
  bool update_scene(scene::Scene scene, DiagnosticList& diagnostics);
  // Supplies light field `id` directly (tests, embedding); it replaces what the scene's path
  // would load.
  void set_lightfield(int id, lightfield::LightField lightfield);
  // Light field `id`'s data changed on disk: its texture is dropped, and the next update_scene()
  // or program load reads and uploads it again (the others stay).
  void invalidate_lightfield(int id);

  // Compiles LightShop source with the scene's symbols; a program that fails to compile leaves
  // the previous one in place. Light fields the program uses are loaded here (errors point at the
  // scene's `path`).
  bool load_program(const std::filesystem::path& path, DiagnosticList& diagnostics);
  bool set_program_source(const std::string& name, std::string text, DiagnosticList& diagnostics);
  // Folders a program's imports are looked for in after the importing file's own (a tool's
  // --include-dir), before the scene's include_dirs (set it before load_program).
  void set_include_dirs(std::vector<std::filesystem::path> dirs) { include_dirs_ = std::move(dirs); }
  // Every file the last program compiled read (itself first, then its imports), also when it
  // failed as far as it got: what `--watch` watches.
  const std::vector<std::filesystem::path>& program_files() const { return program_paths_; }
  // Hand-written GLSL with the interface it implements (benchmarks, tests, host engines). The
  // text must follow docs/glsl-interface.md and is compiled as it is: it must be written for the
  // light fields as they are stored (interface.lightfield_layouts, from prepare_lightfields();
  // a light field without an entry must be stored as a 2D array of texels that need no decoding),
  // else Error R0003 names the light field.
  bool set_program_glsl(std::string glsl, compiler::ProgramInterface interface, DiagnosticList& diagnostics);
  // Loads light fields `ids` as a program load would and says how each is stored: the layouts a
  // program for them must be written for (docs/glsl-interface.md, "Specialisation"). nullopt,
  // with diagnostics, when one cannot be loaded.
  // `depth`: those of them whose depth the program reads (ProgramInterface::lightfields_depth).
  std::optional<std::map<int, compiler::LightFieldLayout>> prepare_lightfields(
      const std::vector<int>& ids, DiagnosticList& diagnostics, const std::vector<int>& depth = {});
  const std::string& glsl() const { return glsl_; }
  const compiler::ProgramInterface& interface() const { return interface_; }
  // The geometry of each colour light field (not a ray table) the current program samples, by id.
  std::map<int, lightfield::Geometry> sampled_colour_geometries() const;
  bool has_program() const { return program_ != 0; }

  // Uniform values, applied in order over the program's defaults: the scene's [uniforms], then
  // these. `set_uniform_text` parses `--set` syntax: `0.5`, `true`, `1,2,3` or `[1, 2, 3]`.
  bool set_uniform_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics);
  void set_uniform(const std::string& name, std::vector<double> values);
  // A host's values (the C API, the Python package), checked as `--set` values are: false with
  // R0101 or R0102 in `diagnostics`, and nothing set.
  bool set_uniform_values(const std::string& name, std::vector<double> values, DiagnosticList& diagnostics);
  void clear_uniform_overrides() { overrides_.clear(); }
  // The value `u` (of the current program) is drawn with: its default, the scene's, an override.
  std::vector<double> uniform_value(const compiler::UniformInfo& u) const;

  // `--set` syntax for either a uniform (`stepSizeX=0.1`, as set_uniform_text) or a camera
  // attribute named by its scene-file key (`camera0.focal_distance=1.2`; the camera by name or
  // id). A camera value changes the loaded scene's camera: load_scene() starts afresh. R0104 for
  // an unknown camera, R0105 for an attribute the camera lacks or a value it cannot take.
  bool set_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics);
  // Every `--set` of a command line at once, in order: each value checked as set_text checks it,
  // but a camera as a whole only after all of them, so two values that only together make a
  // camera that makes sense are taken; a camera the program never reads gets a warning.
  bool set_texts(const std::vector<std::pair<std::string, std::string>>& sets, DiagnosticList& diagnostics);

  // `--camera NAME` (after load_program): the camera the program reads becomes the named one
  // (name or id). A program that reads several cameras needs `OLD=NAME`, saying which to replace.
  // False (with R0104 in the list) when the scene has no such camera or the choice is ambiguous.
  bool set_view_camera(const std::string& spec, DiagnosticList& diagnostics);
  void clear_camera_bindings() { camera_bindings_.clear(); }
  // The scene's camera with this name or integer id.
  std::optional<int> camera_id(const std::string& name_or_id) const;
  // The scene camera shown through the camera the program reads (its only one, else slot 0),
  // after --camera: the camera a quilt or the live window moves.
  int view_camera() const;

  FrameState& frame() { return frame_; }
  const FrameState& frame() const { return frame_; }
  // The time of the next frame (LiTime()) and the scene's tracks evaluated at it
  // (scene/animation.h): cameras, light-field transforms and uniform values as they are at `t`.
  // `--camera` bindings stay. False, with diagnostics, when the tracks make a camera impossible
  // at `t` or a light field cannot be loaded for a new transform.
  bool set_time(double t, DiagnosticList& diagnostics);

  // Display rays (runtime/display.h, docs/quilts.md "The panel render"): programs compiled after
  // the call (set it before load_program) are written with CompileOptions::display_rays, and each
  // frame moves the view camera's lens per pixel to the view of `rays.subpixel`. nullopt: none.
  void set_display(std::optional<DisplayRays> rays) { display_ = std::move(rays); }
  void set_display_subpixel(int subpixel) {
    if (display_) display_->subpixel = subpixel;
  }
  const std::optional<DisplayRays>& display() const { return display_; }

  // Applies to light fields uploaded after the call (set it before load_program).
  void set_texture_layout(TextureLayout layout) { layout_ = layout; }
  // The layout light field `id` was uploaded in (Array or Volume), if it was.
  std::optional<TextureLayout> texture_layout(int id) const;
  // Applies to 8-bit light fields uploaded after the call, as set_texture_layout.
  void set_texel_format(TexelFormat format) { texel_format_ = format; }

  // Where programs compiled after the call report their loops (docs/glsl-interface.md, "Loop
  // status"). By default a storage buffer where the context has them (OpenGL 4.3), which costs
  // only the pixels whose loops stopped a store, else the R32I attachment of the renderer's own
  // framebuffer (LIGHTSHOP_LOOP_STATUS=attachment forces it). A host engine that draws with
  // draw_into_current_framebuffer() needs StorageBuffer for its loops to be reported, since its
  // draw buffer 1 is GL_NONE or its own.
  void set_loop_status_output(compiler::LoopStatusOutput output) { loop_status_output_ = output; }
  compiler::LoopStatusOutput loop_status_output() const { return loop_status_output_; }

  // Draws one frame into the FBO of the given size (creating it as needed) and waits for it.
  // Throws Error (R0006, at the loop) when a loop of the program did not finish in some pixel
  // (docs/language.md, "Loops and their limit"); read_back() then holds no valid frame.
  void draw(int width, int height) { draw_region(width, height, 0, 0, width, height); }
  // Draws only the rectangle (x, y, region_width, region_height) of a width × height frame,
  // counted from its lower-left corner, into the same FBO: the other pixels keep what the last
  // draws of that size left there. Drawn band by band, a frame that takes seconds shows as it
  // goes and can be abandoned between bands (the live window); the bands together give the
  // pixels draw() gives. Loops are reported for the pixels of the rectangle.
  void draw_region(int width, int height, int x, int y, int region_width, int region_height);
  // Reads the last frame back.
  Image read_back() const;
  Image render(int width, int height) {
    draw(width, height);
    return read_back();
  }
  // Embedding: draws the program straight into the framebuffer the host has bound, over the
  // rectangle (x, y, width, height) of its viewport (a "3D billboard": the object's screen
  // bounds), at normalised device depth `depth` so the host's depth test applies. `x` and `y`
  // count from the viewport's lower-left corner, wherever the host placed the viewport. Throws
  // Error (R0006) after the draw when a loop did not finish in a pixel of the rectangle, for
  // programs compiled with set_loop_status_output(StorageBuffer) (else loops are bounded but not
  // reported). The
  // program sees the whole viewport (LiResolution() is its size, pixel (0, 0) its lower-left
  // corner), and cameras map to the host's view. Blending and depth state are the host's: for
  // premultiplied output over the host's scene use glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
  void draw_into_current_framebuffer(int x, int y, int width, int height, float depth = 0.0f);
  // Per-pixel depth for draw_into_current_framebuffer() (docs/glsl-interface.md, "Depth out"):
  // with a matrix, every pixel drawn writes gl_FragDepth: the depth the view camera's centre ray
  // through the pixel meets in the light fields the program samples that have depth (nearest in
  // front, as runtime CameraDepth reads it), projected by `view_projection` (world to clip space,
  // column-major as GL keeps it: the host's) into the depth range; where the ray meets none, the
  // plane at `depth`. nullopt (the default): the plane everywhere. Turning it on or off writes
  // the program again; false with diagnostics when that fails. GLSL given as it is cannot be
  // written again: Error R0008.
  bool set_depth_output(const std::optional<std::array<float, 16>>& view_projection,
                        DiagnosticList& diagnostics);
  bool depth_output() const { return depth_view_projection_.has_value(); }

  // Copies the last frame onto the current window's back buffer (sRGB-encoded, over black,
  // scaled to fit). Window contexts only.
  void present_to_window(int window_width, int window_height);
  // Copies the last frame into the rectangle (x, y, width, height) of the window's back buffer, or
  // of the sRGB framebuffer `target` (pixels from its lower-left corner), fitted with the aspect
  // of a frame_width × frame_height output: a frame drawn at a lower scale fills the same place.
  // The scissor test, when enabled, limits what is written.
  void present_into(int x, int y, int width, int height, int frame_width, int frame_height,
                    unsigned target = 0);
  int frame_width() const { return fbo_width_; }
  int frame_height() const { return fbo_height_; }
  // The FBO's colour texture (GL_RGBA32F) of the last frame, for windows and host engines.
  unsigned color_texture() const { return color_texture_; }

  // Warnings gathered while binding (unknown uniforms in the scene, etc.).
  const DiagnosticList& warnings() const { return warnings_; }
  const StartupTimes& startup_times() const { return times_; }

 private:
  struct Texture;
  // How light fields `used` are stored now (their scene entries and textures).
  std::map<int, compiler::LightFieldLayout> layouts_for(const std::vector<int>& used) const;
  // The compile options of the current LightShop program, written for light fields `used` as stored.
  compiler::CompileOptions program_options(const std::vector<int>& used) const;
  // Compiles the current LightShop program for its light fields as they are stored, then links it.
  bool compile_for_lightfields(const std::vector<int>& used, DiagnosticList& diagnostics);
  bool finish_program(std::string glsl, compiler::ProgramInterface interface, DiagnosticList& diagnostics);
  bool map_driver_log(const std::string& log, DiagnosticList& diagnostics);
  // Loads and uploads light fields `used` (and the depth textures of those in `depth`, which must
  // have depth: R0008) and gives each its texture units.
  bool ensure_lightfields(const std::vector<int>& used, const std::vector<int>& depth,
                          DiagnosticList& diagnostics);
  void upload(int id, const lightfield::LightField& lf, bool with_depth);
  void upload_depth(const lightfield::LightField& lf, Texture& texture);
  void delete_texture(Texture& texture);
  bool use_volume(const lightfield::LightField& lf) const;
  void upload_volume(const lightfield::LightField& lf, Texture& texture, scene::Wrap wrap);
  // The GL internal format for 8-bit colour data, and the bytes to upload (a converted copy for
  // TexelFormat::Linear, else the payload itself).
  unsigned rgba8_internal_format(Texture& texture) const;
  std::span<const std::byte> rgba8_texels(const lightfield::LightField& lf,
                                          std::vector<std::byte>& scratch) const;
  void bind_uniforms(int width, int height, int origin_x = 0, int origin_y = 0);
  void bind_display(double aspect);
  int location(const std::string& name);
  void check_gl(const char* what) const;
  std::string program_label() const;  // the program's file, for messages
  // Makes `program` (linked from the texts `key`) current, the one it replaces retired.
  void use_program(unsigned program, std::string key);
  static constexpr size_t kRetiredPrograms = 4;
  LoopStatusBuffer& loop_status_buffer();                      // made at its first use
  void compile_at_one_pixel(bool loops_to_buffer, int width);  // before a program's first frame

  Context& context_;
  const Gl& gl_;
  std::unique_ptr<SourceManager> sources_;
  compiler::LoopStatusOutput loop_status_output_;  // own_frame_loop_status() unless set
  // The LightShop program behind the current shader (absent for raw GLSL): driver messages map to it.
  std::optional<FileId> program_file_;
  std::vector<FileId> program_files_;  // CompileResult::files of the current program
  std::vector<std::filesystem::path> program_paths_;
  std::vector<std::filesystem::path> include_dirs_;
  std::unique_ptr<compiler::ImportLoader> import_loader_;  // the current program's
  // The scene symbols it was checked against: it is written again for new layouts with these, so
  // a scene update changes how it samples, never whether it compiles.
  std::optional<compiler::SceneSymbols> program_symbols_;
  scene::Scene scene_;
  bool has_scene_ = false;
  std::map<int, lightfield::LightField> supplied_;
  std::map<int, std::unique_ptr<Texture>> textures_;
  std::map<int, int> camera_bindings_;  // ls_cameras slot -> the scene camera shown there
  std::optional<DisplayRays> display_;  // set_display()

  std::string glsl_;
  compiler::ProgramInterface interface_;
  unsigned program_ = 0;
  std::string program_key_;  // the shader texts program_ was linked from
  // Programs replaced since, newest first, by the texts they were linked from: a program that
  // comes back (an edit undone in the live window, a parameter toggled back) is used again,
  // compiled, instead of compiled again (docs/performance.md, "The driver's compile").
  std::deque<std::pair<std::string, unsigned>> retired_programs_;
  bool first_frame_pending_ = false;  // the driver compiles to machine code at the first draw
  unsigned vao_ = 0;
  std::map<std::string, int> locations_;
  std::vector<std::pair<std::string, std::vector<double>>> overrides_;
  DiagnosticList warnings_;

  unsigned fbo_ = 0;
  unsigned color_texture_ = 0;
  unsigned status_texture_ = 0;  // GL_R32I: the loop status per pixel (docs/language.md)
  std::unique_ptr<LoopStatusBuffer> loop_status_buffer_;
  int fbo_width_ = 0, fbo_height_ = 0;
  FrameState frame_;
  TextureLayout layout_ = TextureLayout::Auto;
  TexelFormat texel_format_ = TexelFormat::Auto;
  StartupTimes times_;
  // set_depth_output(): the host's view-projection, and the camera slot the program reads (its
  // interface's, kept from the check before the program is written).
  std::optional<std::array<float, 16>> depth_view_projection_;
  std::vector<int> checked_cameras_;
};

}  // namespace lightshop::runtime
