#pragma once
// The CPU backend (`lsrender --backend cpu`): the same scene, program, uniforms and outputs as
// the GL renderer, drawn by the reference interpreter on every core. No GL context is created.
//
//   CpuRenderer r;
//   r.load_scene("scene.toml", diagnostics);
//   r.load_program("shader.lsl", diagnostics);
//   Image image = r.render(512, 512);
//   interp::Tracer t = r.trace(256, 256, 512, 512);   // the pixel debugger
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/interp/interpreter.h"
#include "lightshop/interp/trace.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/runtime/frame_state.h"
#include "lightshop/runtime/image.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime {

class CpuRenderer {
 public:
  CpuRenderer();
  ~CpuRenderer();
  CpuRenderer(const CpuRenderer&) = delete;
  CpuRenderer& operator=(const CpuRenderer&) = delete;

  SourceManager& sources() { return *sources_; }
  bool load_scene(const std::filesystem::path& path, DiagnosticList& diagnostics);
  void set_scene(scene::Scene scene);
  // Replaces the cameras only (per frame: quilts, host engines); bindings and data stay.
  void update_cameras(std::vector<scene::Camera> cameras) { scene_.cameras = std::move(cameras); }
  void set_lightfield(int id, lightfield::LightField lightfield);
  bool load_program(const std::filesystem::path& path, DiagnosticList& diagnostics);
  bool set_program_source(const std::string& name, std::string text, DiagnosticList& diagnostics);
  // As Renderer's.
  void set_include_dirs(std::vector<std::filesystem::path> dirs) { include_dirs_ = std::move(dirs); }
  const std::vector<std::filesystem::path>& program_files() const { return program_paths_; }
  bool has_program() const { return program_ != nullptr; }
  const compiler::ProgramInterface& interface() const;
  // The geometry of each colour light field (not a ray table) the current program samples, by id.
  std::map<int, lightfield::Geometry> sampled_colour_geometries() const;

  bool set_uniform_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics);
  void set_uniform(const std::string& name, std::vector<double> values);
  // A host's values (the C API, the Python package), checked as `--set` values are: false with
  // R0101 or R0102 in `diagnostics`, and nothing set.
  bool set_uniform_values(const std::string& name, std::vector<double> values, DiagnosticList& diagnostics);
  void clear_uniform_overrides() { overrides_.clear(); }
  // As Renderer's: `--set` for a uniform or a camera attribute (`camera0.focal_distance=1.2`),
  // `--camera NAME` / `--camera OLD=NAME` after load_program, and the camera shown.
  bool set_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics);
  // Every `--set` of a command line at once, in order: each value checked as set_text checks it,
  // but a camera as a whole only after all of them, so two values that only together make a
  // camera that makes sense are taken; a camera the program never reads gets a warning.
  bool set_texts(const std::vector<std::pair<std::string, std::string>>& sets, DiagnosticList& diagnostics);
  bool set_view_camera(const std::string& spec, DiagnosticList& diagnostics);
  void clear_camera_bindings() { camera_bindings_.clear(); }
  std::optional<int> camera_id(const std::string& name_or_id) const;
  int view_camera() const;
  const scene::Scene& scene() const { return scene_; }
  FrameState& frame() { return frame_; }
  // As Renderer's: LiTime() and the scene's tracks evaluated at `t`.
  bool set_time(double t, DiagnosticList& diagnostics);
  const DiagnosticList& warnings() const { return warnings_; }

  // Renders on `threads` threads (0: one per core). Throws Error (R0006, at the loop) when a loop
  // of the program did not finish in some pixel, exactly as Renderer::draw does.
  Image render(int width, int height, int threads = 0);
  void draw(int width, int height) { last_ = render(width, height); }
  Image read_back() const { return last_; }
  // Runs one pixel (from the lower-left) of a width × height output with the pixel debugger on.
  interp::Tracer trace(int x, int y, int width, int height);

 private:
  interp::Inputs inputs(int width, int height) const;

  std::unique_ptr<SourceManager> sources_;
  scene::Scene scene_;
  bool has_scene_ = false;
  std::map<int, int> camera_bindings_;  // camera slot the program reads -> the scene camera shown there
  std::map<int, lightfield::LightField> supplied_;
  std::map<int, lightfield::LightField> loaded_;
  std::unique_ptr<interp::Program> program_;
  std::vector<std::filesystem::path> include_dirs_;
  std::vector<std::filesystem::path> program_paths_;  // the last program's files (Renderer's)
  std::vector<std::pair<std::string, std::vector<double>>> overrides_;
  DiagnosticList warnings_;
  FrameState frame_;
  Image last_;
};

}  // namespace lightshop::runtime
