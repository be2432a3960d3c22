#include "lightshop/runtime/renderer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bindings.h"
#include "driver_watchdog.h"
#include "lightshop/input/read_file.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/animation.h"
#include "loop_status.h"
#include "renderer_texture.h"

namespace lightshop::runtime {

namespace {

// Column-major float copy of a row-major scene matrix, as glUniformMatrix4fv wants it.
std::array<float, 16> column_major(const scene::Mat4& m) {
  std::array<float, 16> r{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) r[col * 4 + row] = static_cast<float>(m[row * 4 + col]);
  return r;
}

// A shader's or program's info log: the characters the driver wrote (not the terminating NUL),
// without the line breaks drivers leave at the end.
template <class GetLog>
std::string info_log(GLint length, GetLog&& get_log) {
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  GLsizei written = 0;
  get_log(static_cast<GLsizei>(log.size()), &written, log.data());
  log.resize(static_cast<size_t>(std::clamp<GLsizei>(written, 0, static_cast<GLsizei>(log.size()))));
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r' || log.back() == ' ')) log.pop_back();
  return log;
}

// A full-screen triangle; `ls_depth` places it in depth for embedding (0 otherwise).
const char* kVertexShaderBody =
    "uniform float ls_depth;\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
    "  gl_Position = vec4(p * 2.0 - 1.0, ls_depth, 1.0);\n"
    "}\n";

}  // namespace

Renderer::Renderer(Context& context)
    : context_(context),
      gl_(context.gl()),
      sources_(std::make_unique<SourceManager>()),
      loop_status_output_(own_frame_loop_status(gl_)) {
  gl_.GenVertexArrays(1, &vao_);
}

Renderer::~Renderer() {
  // A context that can no longer be made current has taken its objects with it.
  try {
    context_.make_current();
  } catch (const Error&) {
    if (loop_status_buffer_) loop_status_buffer_->forget();
    return;
  }
  loop_status_buffer_.reset();
  // Unbound first: a deleted program or VAO that is still current lives on, and a host that
  // restores its own bindings would otherwise meet names that are gone.
  GLint current = 0;
  gl_.GetIntegerv(GL_CURRENT_PROGRAM, &current);
  if (program_ && static_cast<unsigned>(current) == program_) gl_.UseProgram(0);
  gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &current);
  if (vao_ && static_cast<unsigned>(current) == vao_) gl_.BindVertexArray(0);
  for (auto& [id, texture] : textures_) delete_texture(*texture);
  if (program_) gl_.DeleteProgram(program_);
  for (const auto& [key, program] : retired_programs_) gl_.DeleteProgram(program);
  if (vao_) gl_.DeleteVertexArrays(1, &vao_);
  if (color_texture_) gl_.DeleteTextures(1, &color_texture_);
  if (status_texture_) gl_.DeleteTextures(1, &status_texture_);
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
}

std::string Renderer::program_label() const {
  if (program_file_) return sources_->file(*program_file_).path();
  return "the program";
}

void Renderer::check_gl(const char* what) const {
  GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) throw Error(codes::gl, std::string(what) + " failed: " + gl_error_name(error));
}

bool Renderer::load_scene(const std::filesystem::path& path, DiagnosticList& diagnostics) {
  std::optional<scene::Scene> s = scene::load_scene(path, *sources_, diagnostics);
  if (!s) return false;
  set_scene(std::move(*s));
  return true;
}

void Renderer::set_scene(scene::Scene s) {
  camera_bindings_.clear();  // ids may mean other cameras now
  // Textures whose light field is unchanged survive (a `--watch` reload after editing a camera or
  // a transform does not upload the data again); the texture's own filter and wrap depend on
  // sampling and wrap, so those must match too.
  for (auto it = textures_.begin(); it != textures_.end();) {
    const int id = it->first;
    bool keep = has_scene_ && id < static_cast<int>(scene_.lightfields.size()) &&
                id < static_cast<int>(s.lightfields.size());
    if (keep) {
      const scene::LightFieldRef &a = scene_.lightfields[id], &b = s.lightfields[id];
      // Supplied data does not come from the scene's path.
      keep = a.sampling == b.sampling && a.wrap == b.wrap &&
             (supplied_.count(id) || (a.path == b.path && a.format == b.format));
    }
    if (keep) {
      ++it;
    } else {
      delete_texture(*it->second);
      it = textures_.erase(it);
    }
  }
  scene_ = std::move(s);
  has_scene_ = true;
}

void Renderer::set_lightfield(int id, lightfield::LightField lightfield) {
  supplied_[id] = std::move(lightfield);
  auto it = textures_.find(id);
  if (it != textures_.end()) {
    delete_texture(*it->second);
    textures_.erase(it);
  }
}

void Renderer::delete_texture(Texture& texture) {
  gl_.DeleteTextures(1, &texture.id);
  if (texture.depth_id) gl_.DeleteTextures(1, &texture.depth_id);
  texture.id = texture.depth_id = 0;
}

bool Renderer::load_program(const std::filesystem::path& path, DiagnosticList& diagnostics) {
  // Bounded, regular files only, as lsc reads programs (a FIFO would hang the read).
  std::optional<std::string> text = bindings::read_program(*sources_, path, diagnostics);
  if (!text) return false;
  return set_program_source(path.string(), std::move(*text), diagnostics);
}

bool Renderer::set_program_source(const std::string& name, std::string text, DiagnosticList& diagnostics) {
  FileId file = sources_->add(name, std::move(text));
  program_file_ = file;
  program_symbols_.reset();
  if (has_scene_) program_symbols_ = bindings::program_symbols(scene_, supplied_);
  times_ = {};
  // Checked first (no GLSL validated) for the light fields it uses; those are loaded, and the
  // program is written and validated for them as they are stored: the text glslang checks is the
  // text the driver compiles.
  const auto start = std::chrono::steady_clock::now();
  import_loader_ = bindings::import_loader(include_dirs_, has_scene_ ? &scene_ : nullptr);
  compiler::CompileOptions options = program_options({});
  options.check_only = true;
  options.validate = false;
  compiler::CompileResult checked = compiler::compile(*sources_, file, options);
  times_.program_compile = ms_since(start);
  diagnostics.append(checked.diagnostics);
  program_paths_ = bindings::file_paths(*sources_, checked.files);
  if (!checked.ok) return false;
  context_.make_current();
  if (!ensure_lightfields(checked.interface.lightfields_used, checked.interface.lightfields_depth,
                          diagnostics))
    return false;
  checked_cameras_ = checked.interface.cameras_used;
  return compile_for_lightfields(checked.interface.lightfields_used, diagnostics);
}

compiler::CompileOptions Renderer::program_options(const std::vector<int>& used) const {
  compiler::CompileOptions options;
  options.target = compiler::Target::Glsl450;
  options.loop_status = loop_status_output_;
  if (program_symbols_) options.scene = &*program_symbols_;
  options.lightfield_layouts = layouts_for(used);
  options.display_rays = display_.has_value();
  options.imports = import_loader_.get();
  return options;
}

bool Renderer::compile_for_lightfields(const std::vector<int>& used, DiagnosticList& diagnostics) {
  const auto start = std::chrono::steady_clock::now();
  compiler::CompileOptions options = program_options(used);
  if (depth_view_projection_) {
    // The view camera's slot (bindings::view_camera's rule) and the light fields with depth.
    compiler::CompileOptions::DepthOutput out;
    out.camera = checked_cameras_.size() == 1 ? checked_cameras_.front() : 0;
    for (int id : used)
      if (auto t = textures_.find(id); t != textures_.end() && t->second->has_depth)
        out.lightfields.push_back(id);
    options.depth_output = std::move(out);
  }
  compiler::CompileResult result = compiler::compile(*sources_, *program_file_, options);
  times_.program_compile += ms_since(start);
  // The check before reported the program's warnings; only a failure here is news.
  if (!result.ok) {
    diagnostics.append(result.diagnostics);
    return false;
  }
  program_files_ = result.files;
  return finish_program(std::move(result.glsl), std::move(result.interface), diagnostics);
}

bool Renderer::set_program_glsl(std::string glsl, compiler::ProgramInterface interface,
                                DiagnosticList& diagnostics) {
  program_file_.reset();
  program_files_.clear();
  program_paths_.clear();
  program_symbols_.reset();
  return finish_program(std::move(glsl), std::move(interface), diagnostics);
}

std::optional<std::map<int, compiler::LightFieldLayout>> Renderer::prepare_lightfields(
    const std::vector<int>& ids, DiagnosticList& diagnostics, const std::vector<int>& depth) {
  context_.make_current();
  if (!ensure_lightfields(ids, depth, diagnostics)) return std::nullopt;
  return layouts_for(ids);
}

bool Renderer::map_driver_log(const std::string& log, DiagnosticList& diagnostics) {
  // GLSL given as it is (set_program_glsl) has no LightShop lines to point at: the driver's log
  // travels whole in the exception instead.
  if (!program_file_) return false;
  // The compiler's mapping: `#line L S` makes source string S the lines of the program's S-th file.
  DiagnosticList mapped = compiler::map_driver_log(
      log, *sources_, program_files_.empty() ? std::vector<FileId>{*program_file_} : program_files_);
  diagnostics.append(mapped);
  return mapped.has_errors();
}

std::map<int, compiler::LightFieldLayout> Renderer::layouts_for(const std::vector<int>& used) const {
  std::map<int, compiler::LightFieldLayout> layouts;
  for (int id : used) {
    const scene::LightFieldRef* ref =
        has_scene_ && id >= 0 && id < static_cast<int>(scene_.lightfields.size()) ? &scene_.lightfields[id]
                                                                                  : nullptr;
    compiler::LightFieldLayout& l = layouts[id];
    if (ref) l.sampling = ref->sampling, l.wrap = ref->wrap;
    l.identity = !ref || ref->transform == scene::identity();
    if (auto t = textures_.find(id); t != textures_.end()) {
      l.volume = t->second->target == GL_TEXTURE_3D;
      l.sphere = t->second->kind == modes::Kind::sphere_plane;
      l.decode = t->second->decode;
    }
  }
  return layouts;
}

bool Renderer::update_scene(scene::Scene s, DiagnosticList& diagnostics) {
  const std::vector<int> used = interface_.lightfields_used;
  const auto before = layouts_for(used);
  set_scene(std::move(s));
  if (!program_) return true;
  // set_scene dropped the textures whose sampling, wrap or data changed; those, and a changed
  // layout (an identity transform that no longer is one), need the program written and linked
  // again.
  bool reload = layouts_for(used) != before;
  for (int id : used) reload = reload || !textures_.count(id);
  if (!reload) return true;
  if (!program_file_) {
    std::string glsl = glsl_;
    compiler::ProgramInterface interface = interface_;
    return finish_program(std::move(glsl), std::move(interface), diagnostics);
  }
  context_.make_current();
  if (!ensure_lightfields(used, interface_.lightfields_depth, diagnostics)) return false;
  return compile_for_lightfields(used, diagnostics);
}

bool Renderer::set_time(double t, DiagnosticList& diagnostics) {
  frame_.time = t;
  if (!has_scene_ || scene_.tracks.empty()) return true;
  scene::Scene s = scene_;
  if (std::optional<scene::TrackProblem> problem = scene::animate(s, t)) {
    diagnostics.error(problem->code, problem->at, problem->message);
    return false;
  }
  // Only a transform that becomes or stops being the identity links the program again.
  const std::map<int, int> bindings = camera_bindings_;
  const bool ok = update_scene(std::move(s), diagnostics);
  camera_bindings_ = bindings;
  return ok;
}

bool Renderer::finish_program(std::string glsl, compiler::ProgramInterface interface,
                              DiagnosticList& diagnostics) {
  context_.make_current();
  if (!ensure_lightfields(interface.lightfields_used, interface.lightfields_depth, diagnostics)) return false;
  // The driver compiles the text as it is, so it must have been written for the light fields as
  // they are stored (a program compiled here always is; GLSL given as it is must be).
  const auto stored = layouts_for(interface.lightfields_used);
  for (const auto& [id, layout] : stored) {
    auto written = interface.lightfield_layouts.find(id);
    const bool fits = written != interface.lightfield_layouts.end()
                          ? written->second == layout
                          : !layout.volume && layout.decode == modes::Decode::none;
    if (!fits)
      throw Error(codes::driver,
                  "the GLSL was not written for light field " + std::to_string(id) +
                      " as it is stored (its layout, texel decoding or modes differ); write it "
                      "for the layouts Renderer::prepare_lightfields() returns");
  }
  // The vertex stage uses the fragment shader's own #version line, so one pair serves every target.
  std::string version = "#version 450\n";
  if (glsl.starts_with("#version")) version = glsl.substr(0, glsl.find('\n') + 1);
  const std::string& fragment = glsl;
  if (version.find(" es") != std::string::npos) version += "precision highp float;\nprecision highp int;\n";
  std::string vertex = version + kVertexShaderBody;
  std::string key = vertex + '\0' + fragment;
  // A program linked from these very texts before is used again: the driver's compile (and
  // llvmpipe's machine code, kept with the program) is not repeated.
  if (program_ && key == program_key_) {
    times_.driver_compile = 0;
    glsl_ = std::move(glsl);
    interface_ = std::move(interface);
    locations_.clear();
    warnings_.clear();
    return !has_scene_ || bindings::check_scene_uniforms(scene_, interface_, diagnostics, warnings_);
  }
  for (auto it = retired_programs_.begin(); it != retired_programs_.end(); ++it) {
    if (it->first != key) continue;
    const unsigned program = it->second;
    retired_programs_.erase(it);
    times_.driver_compile = 0;
    use_program(program, std::move(key));
    glsl_ = std::move(glsl);
    interface_ = std::move(interface);
    warnings_.clear();
    return !has_scene_ || bindings::check_scene_uniforms(scene_, interface_, diagnostics, warnings_);
  }

  // The shader, or 0 with the driver's log in `log`.
  auto compile_stage = [&](GLenum stage, const std::string& text, std::string& log) -> unsigned {
    unsigned shader = gl_.CreateShader(stage);
    const char* source = text.c_str();
    gl_.ShaderSource(shader, 1, &source, nullptr);
    gl_.CompileShader(shader);
    GLint ok = 0;
    gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    GLint length = 0;
    gl_.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    log = info_log(length, [&](GLsizei size, GLsizei* written, char* into) {
      gl_.GetShaderInfoLog(shader, size, written, into);
    });
    gl_.DeleteShader(shader);
    return 0;
  };
  // Bounded in memory and time: the driver cannot be interrupted (docs/language.md, "Complexity budget").
  DriverWatchdog watchdog("compiling " + program_label(), driver_limits(true));
  const auto driver_start = std::chrono::steady_clock::now();
  std::string log;
  unsigned vs = compile_stage(GL_VERTEX_SHADER, vertex, log);
  if (!vs) throw Error(codes::driver, "the GL driver rejected the vertex shader:\n" + log);
  unsigned fs = compile_stage(GL_FRAGMENT_SHADER, fragment, log);
  if (!fs) {
    gl_.DeleteShader(vs);
    // The generated GLSL carries `#line L 1` (source string 1 is the program), so a driver
    // message `1:LINE(COL): error: …` points back at the LightShop line.
    if (map_driver_log(log, diagnostics)) return false;
    throw Error(codes::driver, "the GL driver rejected the generated fragment shader:\n" + log);
  }
  unsigned program = gl_.CreateProgram();
  gl_.AttachShader(program, vs);
  gl_.AttachShader(program, fs);
  gl_.LinkProgram(program);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint linked = 0;
  gl_.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    GLint length = 0;
    gl_.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    log = info_log(length, [&](GLsizei size, GLsizei* written, char* into) {
      gl_.GetProgramInfoLog(program, size, written, into);
    });
    gl_.DeleteProgram(program);
    throw Error(codes::driver, "the GL driver could not link the generated program:\n" + log);
  }
  times_.driver_compile = ms_since(driver_start);
  use_program(program, std::move(key));
  glsl_ = std::move(glsl);
  interface_ = std::move(interface);

  // Scene values must fit the uniforms they name; names the program lacks are only warnings, since
  // one scene may serve several programs.
  warnings_.clear();
  return !has_scene_ || bindings::check_scene_uniforms(scene_, interface_, diagnostics, warnings_);
}

void Renderer::use_program(unsigned program, std::string key) {
  if (program_) {
    retired_programs_.emplace_front(std::move(program_key_), program_);
    if (retired_programs_.size() > kRetiredPrograms) {
      gl_.DeleteProgram(retired_programs_.back().second);
      retired_programs_.pop_back();
    }
  }
  program_ = program;
  program_key_ = std::move(key);
  // Drawn at one pixel first, also when used again (llvmpipe then finds its machine code).
  first_frame_pending_ = true;
  locations_.clear();
}

bool Renderer::ensure_lightfields(const std::vector<int>& used, const std::vector<int>& depth,
                                  DiagnosticList& diagnostics) {
  bool ok = true;
  GLint max_units = 16;
  gl_.GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &max_units);
  int unit = 0;
  for (int id : used) {
    const scene::LightFieldRef* ref =
        has_scene_ && id >= 0 && id < static_cast<int>(scene_.lightfields.size()) ? &scene_.lightfields[id]
                                                                                  : nullptr;
    std::string name = ref && !ref->name.empty() ? std::string("`").append(ref->name).append("`")
                                                 : std::string("#").append(std::to_string(id));
    if (unit >= max_units) {
      throw Error(codes::gl_limit, "the program samples " + std::to_string(used.size()) +
                                       " light fields; this GL allows " + std::to_string(max_units) +
                                       " textures (GL_MAX_TEXTURE_IMAGE_UNITS)");
    }
    const bool with_depth = std::find(depth.begin(), depth.end(), id) != depth.end();
    auto existing = textures_.find(id);
    // A texture made before the program read the light field's depth is made again with it.
    if (existing != textures_.end() && with_depth && !existing->second->depth_id) {
      delete_texture(*existing->second);
      textures_.erase(existing);
      existing = textures_.end();
    }
    if (existing == textures_.end()) {
      auto supplied = supplied_.find(id);
      std::optional<lightfield::LightField> loaded;
      if (supplied == supplied_.end()) {
        const auto start = std::chrono::steady_clock::now();
        loaded = bindings::load_lightfield(has_scene_ ? &scene_ : nullptr, id, diagnostics);
        times_.lightfield_read += ms_since(start);
        if (!loaded) {
          ok = false;
          continue;
        }
      }
      const lightfield::LightField& lf = supplied != supplied_.end() ? supplied->second : *loaded;
      if (with_depth) {
        if (std::string problem = bindings::depth_problem(lf); !problem.empty()) {
          Diagnostic& d = diagnostics.error(codes::lightfield_depth, ref ? ref->path_span : Span{},
                                            "light field " + name + " " + problem);
          d.notes.push_back({Span{}, false, bindings::kDepthHelp});
          ok = false;
          continue;
        }
      }
      try {
        // The CPU copy goes out of scope after the upload: peak memory is one copy.
        upload(id, lf, with_depth);
        textures_.at(id)->has_depth = bindings::depth_problem(lf).empty();
      } catch (const lightfield::Error& e) {
        Diagnostic& d = diagnostics.error(codes::lightfield, ref ? ref->path_span : Span{},
                                          "cannot load light field " + name);
        d.notes.push_back({Span{}, false, e.what()});
        ok = false;
        continue;
      } catch (const Error& e) {
        if (!ref) throw;
        diagnostics.error(e.code(), ref->path_span, "light field " + name + ": " + e.what());
        ok = false;
        continue;
      }
      existing = textures_.find(id);
    }
    existing->second->unit = unit++;
    if (existing->second->depth_id) {
      if (unit >= max_units)
        throw Error(codes::gl_limit, "the program samples light fields and their depth in " +
                                         std::to_string(unit + 1) + " textures; this GL allows " +
                                         std::to_string(max_units) + " (GL_MAX_TEXTURE_IMAGE_UNITS)");
      existing->second->depth_unit = unit++;
    }
  }
  return ok;
}

bool Renderer::set_uniform_text(const std::string& name, const std::string& value,
                                DiagnosticList& diagnostics) {
  std::optional<std::vector<double>> values =
      bindings::uniform_text(*sources_, has_program() ? &interface_ : nullptr, name, value, diagnostics);
  if (!values) return false;
  set_uniform(name, std::move(*values));
  return true;
}

bool Renderer::set_uniform_values(const std::string& name, std::vector<double> values,
                                  DiagnosticList& diagnostics) {
  if (!bindings::check_uniform_values(has_program() ? &interface_ : nullptr, name, values, diagnostics))
    return false;
  set_uniform(name, std::move(values));
  return true;
}

std::vector<double> Renderer::uniform_value(const compiler::UniformInfo& u) const {
  return bindings::uniform_values(u, has_scene_ ? &scene_ : nullptr, overrides_);
}

void Renderer::invalidate_lightfield(int id) {
  auto it = textures_.find(id);
  if (it == textures_.end()) return;
  context_.make_current();
  delete_texture(*it->second);
  textures_.erase(it);
}

void Renderer::set_uniform(const std::string& name, std::vector<double> values) {
  bindings::set_override(overrides_, name, std::move(values));
}

bool Renderer::set_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics) {
  return set_texts({{name, value}}, diagnostics);
}

bool Renderer::set_texts(const std::vector<std::pair<std::string, std::string>>& sets,
                         DiagnosticList& diagnostics) {
  return bindings::apply_sets(*sources_, scene_, has_program() ? &interface_ : nullptr, camera_bindings_,
                              sets, overrides_, diagnostics);
}

std::optional<int> Renderer::camera_id(const std::string& name_or_id) const {
  return bindings::camera_id(scene_, name_or_id);
}

int Renderer::view_camera() const {
  return bindings::view_camera(interface_, camera_bindings_);
}

bool Renderer::set_view_camera(const std::string& spec, DiagnosticList& diagnostics) {
  if (!bindings::bind_camera(*sources_, scene_, has_program() ? &interface_ : nullptr, spec, camera_bindings_,
                             diagnostics))
    return false;
  return true;
}

int Renderer::location(const std::string& name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  int loc = gl_.GetUniformLocation(program_, name.c_str());
  locations_.emplace(name, loc);
  return loc;
}

// The display rays' uniforms (stdlib/glsl/display_rays.part): the calibration as the vendor's
// shader derives it, and the axis the view camera's lens moves along, D · normalize(right).
void Renderer::bind_display(double aspect) {
  const DisplayCalibration& c = display_->calibration;
  const int slot = interface_.cameras_used.size() == 1 ? interface_.cameras_used.front() : 0;
  const bindings::CameraUniform cam = bindings::camera_uniform(&scene_, slot, camera_bindings_, aspect);
  const double rl = std::sqrt(double(cam.right[0]) * cam.right[0] + double(cam.right[1]) * cam.right[1] +
                              double(cam.right[2]) * cam.right[2]);
  float axis[3] = {0, 0, 0};
  if (rl > 0)
    for (int k = 0; k < 3; ++k) axis[k] = static_cast<float>(cam.focal_distance * cam.right[k] / rl);
  if (int loc = location("ls_display_slot"); loc >= 0) gl_.Uniform1i(loc, slot);
  if (int loc = location("ls_display_axis"); loc >= 0) gl_.Uniform3fv(loc, 1, axis);
  const DisplayUniforms u = display_uniforms(c);
  if (int loc = location("ls_display_lens"); loc >= 0) gl_.Uniform4fv(loc, 1, u.lens.data());
  if (int loc = location("ls_display_screen"); loc >= 0) gl_.Uniform2fv(loc, 1, u.screen.data());
  const int mode[4] = {display_->subpixel, u.inv_view ? 1 : 0, u.cell_pattern, u.cell_count};
  if (int loc = location("ls_display_mode"); loc >= 0) gl_.Uniform4iv(loc, 1, mode);
  if (int loc = location("ls_display_cells[0]"); loc >= 0)
    gl_.Uniform1fv(loc, static_cast<int>(u.cells.size()), u.cells.data());
  const float cone = static_cast<float>(display_->view_cone_degrees * 3.14159265358979323846 / 180.0);
  if (int loc = location("ls_display_cone"); loc >= 0) gl_.Uniform1fv(loc, 1, &cone);
}

void Renderer::bind_uniforms(int width, int height, int origin_x, int origin_y) {
  // Frame state. Pixels count from the output's lower-left corner: the host's viewport origin,
  // or 0 in the renderer's own framebuffer.
  if (int loc = location("ls_viewport_origin"); loc >= 0) {
    float v[2] = {static_cast<float>(origin_x), static_cast<float>(origin_y)};
    gl_.Uniform2fv(loc, 1, v);
  }
  if (int loc = location("ls_resolution"); loc >= 0) {
    float v[2] = {static_cast<float>(width), static_cast<float>(height)};
    gl_.Uniform2fv(loc, 1, v);
  }
  if (int loc = location("ls_loop_status_extent"); loc >= 0) {
    const int v[2] = {width, height};
    gl_.Uniform2iv(loc, 1, v);
  }
  if (int loc = location("ls_time"); loc >= 0) {
    float t = static_cast<float>(frame_.time);
    gl_.Uniform1fv(loc, 1, &t);
  }
  if (int loc = location("ls_mouse"); loc >= 0) gl_.Uniform4fv(loc, 1, frame_.mouse);
  if (int loc = location("ls_frame_index"); loc >= 0) gl_.Uniform1i(loc, frame_.frame_index);
  if (int loc = location("ls_frame_count"); loc >= 0) gl_.Uniform1i(loc, frame_.frame_count);
  if (int loc = location("ls_keys"); loc >= 0) gl_.Uniform1uiv(loc, 8, frame_.keys);

  // Cameras: every slot the shader declares, converted to the canonical frame for this aspect.
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  for (int i = 0; i < std::max(1, interface_.num_cameras); ++i) {
    const std::string prefix = "ls_cameras[" + std::to_string(i) + "].";
    if (location(prefix + "position") < 0 && location(prefix + "lowerLeft") < 0 &&
        location(prefix + "lensRight") < 0 && location(prefix + "focalScale") < 0)
      continue;
    const bindings::CameraUniform c = bindings::camera_uniform(&scene_, i, camera_bindings_, aspect);
    auto set = [&](const char* field, int n, const float* v) {
      if (int loc = location(prefix + field); loc >= 0) {
        if (n == 3)
          gl_.Uniform3fv(loc, 1, v);
        else if (n == 2)
          gl_.Uniform2fv(loc, 1, v);
        else
          gl_.Uniform1fv(loc, 1, v);
      }
    };
    set("position", 3, c.position);
    set("lowerLeft", 3, c.lower_left);
    set("right", 3, c.right);
    set("up", 3, c.up);
    set("lensRight", 3, c.lens_right);
    set("lensUp", 3, c.lens_up);
    set("lensSize", 2, c.lens_size);
    set("focalDistance", 1, &c.focal_distance);
    set("focalScale", 1, &c.focal_scale);
  }

  if (display_) bind_display(aspect);

  // Light fields: geometry, derived coefficients and the texture unit.
  for (int id : interface_.lightfields_used) {
    auto found = textures_.find(id);
    if (found == textures_.end()) continue;
    const Texture* texture = found->second.get();
    const lightfield::Geometry& g = texture->geometry;
    const lightfield::TwoPlane& tp = g.two_plane;
    scene::Mat4 to_world = scene::identity();
    if (has_scene_ && id < static_cast<int>(scene_.lightfields.size()))
      to_world = scene_.lightfields[id].transform;
    scene::Mat4 to_local = scene::inverse(to_world).value_or(scene::identity());
    scene::Sampling sampling = modes::Traits<scene::Sampling>::default_value;
    scene::Wrap wrap = modes::Traits<scene::Wrap>::default_value;
    if (has_scene_ && id < static_cast<int>(scene_.lightfields.size())) {
      sampling = scene_.lightfields[id].sampling;
      wrap = scene_.lightfields[id].wrap;
    }
    const double du = tp.uv_max.x - tp.uv_min.x, dv = tp.uv_max.y - tp.uv_min.y;
    const double ds = tp.st_max.x - tp.st_min.x, dt = tp.st_max.y - tp.st_min.y;
    // A single row or column of views (or a degenerate rectangle) maps every ray to index 0.
    const double ku = g.cols > 1 && du != 0 ? (g.cols - 1) / du : 0.0;
    const double kv = g.rows > 1 && dv != 0 ? (g.rows - 1) / dv : 0.0;
    const float uv_to_view[4] = {static_cast<float>(ku), static_cast<float>(-kv),
                                 static_cast<float>(-tp.uv_min.x * ku), static_cast<float>(tp.uv_max.y * kv)};
    const float st_to_tex[4] = {static_cast<float>(ds != 0 ? 1 / ds : 0),
                                static_cast<float>(dt != 0 ? -1 / dt : 0),
                                static_cast<float>(ds != 0 ? -tp.st_min.x / ds : 0),
                                static_cast<float>(dt != 0 ? tp.st_max.y / dt : 0)};
    const float uv_rect[4] = {static_cast<float>(tp.uv_min.x), static_cast<float>(tp.uv_min.y),
                              static_cast<float>(tp.uv_max.x), static_cast<float>(tp.uv_max.y)};
    const float st_rect[4] = {static_cast<float>(tp.st_min.x), static_cast<float>(tp.st_min.y),
                              static_cast<float>(tp.st_max.x), static_cast<float>(tp.st_max.y)};
    const float plane_z[2] = {static_cast<float>(tp.uv_z), static_cast<float>(tp.st_z)};
    const int views[2] = {g.cols, g.rows};
    const float views_f[2] = {static_cast<float>(g.cols), static_cast<float>(g.rows)};
    const auto w2l = column_major(to_local), l2w = column_major(to_world);
    for (const char* base : {"ls_lightfield_", "ls_raytable_"}) {
      const std::string prefix = base + std::to_string(id) + ".";
      if (int loc = location(prefix + "worldToLocal"); loc >= 0)
        gl_.UniformMatrix4fv(loc, 1, GL_FALSE, w2l.data());
      if (int loc = location(prefix + "localToWorld"); loc >= 0)
        gl_.UniformMatrix4fv(loc, 1, GL_FALSE, l2w.data());
      if (int loc = location(prefix + "uvRect"); loc >= 0) gl_.Uniform4fv(loc, 1, uv_rect);
      if (int loc = location(prefix + "stRect"); loc >= 0) gl_.Uniform4fv(loc, 1, st_rect);
      if (int loc = location(prefix + "planeZ"); loc >= 0) gl_.Uniform2fv(loc, 1, plane_z);
      if (int loc = location(prefix + "views"); loc >= 0) gl_.Uniform2iv(loc, 1, views);
      if (int loc = location(prefix + "sampling"); loc >= 0) gl_.Uniform1i(loc, modes::value(sampling));
      if (int loc = location(prefix + "wrap"); loc >= 0) gl_.Uniform1i(loc, modes::value(wrap));
      if (int loc = location(prefix + "kind"); loc >= 0) gl_.Uniform1i(loc, modes::value(texture->kind));
      if (int loc = location(prefix + "uvToView"); loc >= 0) gl_.Uniform4fv(loc, 1, uv_to_view);
      if (int loc = location(prefix + "stToTex"); loc >= 0) gl_.Uniform4fv(loc, 1, st_to_tex);
      if (int loc = location(prefix + "viewsF"); loc >= 0) gl_.Uniform2fv(loc, 1, views_f);
      if (texture->kind == modes::Kind::sphere_plane) {
        // docs/lightfield-format.md, "Sphere-plane geometry", in radians.
        const lightfield::SpherePlane& sp = g.sphere;
        constexpr double kDeg = 3.14159265358979323846 / 180.0;
        const bool circle = lightfield::sphere_wraps_longitude(sp);
        const double lon_step = circle       ? (sp.longitude.y - sp.longitude.x) / g.cols
                                : g.cols > 1 ? (sp.longitude.y - sp.longitude.x) / (g.cols - 1)
                                             : 0.0;
        const double lat_step = g.rows > 1 ? (sp.latitude.y - sp.latitude.x) / (g.rows - 1) : 0.0;
        const double lat0 = g.rows > 1 ? sp.latitude.y : 0.5 * (sp.latitude.x + sp.latitude.y);
        const float sphere[4] = {static_cast<float>(sp.center.x), static_cast<float>(sp.center.y),
                                 static_cast<float>(sp.center.z), static_cast<float>(sp.radius)};
        const float angles[4] = {static_cast<float>(sp.longitude.x * kDeg),
                                 static_cast<float>(lon_step * kDeg), static_cast<float>(lat0 * kDeg),
                                 static_cast<float>(lat_step * kDeg)};
        const float extent[2] = {static_cast<float>(sp.image_extent.x),
                                 static_cast<float>(sp.image_extent.y)};
        if (int loc = location(prefix + "sphere"); loc >= 0) gl_.Uniform4fv(loc, 1, sphere);
        if (int loc = location(prefix + "angles"); loc >= 0) gl_.Uniform4fv(loc, 1, angles);
        if (int loc = location(prefix + "extent"); loc >= 0) gl_.Uniform2fv(loc, 1, extent);
        if (int loc = location(prefix + "wrapsLongitude"); loc >= 0) gl_.Uniform1i(loc, circle ? 1 : 0);
      }
    }
    for (const char* sampler : {"ls_lf_tex_", "ls_rt_tex_", "ls_lf_vol_"})
      if (int loc = location(sampler + std::to_string(id)); loc >= 0) gl_.Uniform1i(loc, texture->unit);
    gl_.ActiveTexture(GL_TEXTURE0 + texture->unit);
    gl_.BindTexture(texture->target, texture->id);
    if (texture->depth_id) {
      if (int loc = location("ls_lf_depth_" + std::to_string(id)); loc >= 0)
        gl_.Uniform1i(loc, texture->depth_unit);
      gl_.ActiveTexture(GL_TEXTURE0 + texture->depth_unit);
      gl_.BindTexture(GL_TEXTURE_2D_ARRAY, texture->depth_id);
    }
  }

  // User uniforms: the program's default, then the scene's value, then overrides.
  for (const compiler::UniformInfo& u : interface_.uniforms) {
    int loc = location(u.glsl_name);
    if (loc < 0) continue;
    std::vector<double> values = uniform_value(u);
    if (u.is_integer || u.is_bool) {
      std::vector<GLint> iv;
      // API callers may pass any double: truncated toward zero, as LtInt(x) is.
      for (double d : values) iv.push_back(u.is_bool ? (d != 0.0 ? 1 : 0) : bindings::integer_uniform(d));
      switch (u.components) {
        case 1:
          gl_.Uniform1iv(loc, 1, iv.data());
          break;
        case 2:
          gl_.Uniform2iv(loc, 1, iv.data());
          break;
        case 3:
          gl_.Uniform3iv(loc, 1, iv.data());
          break;
        case 4:
          gl_.Uniform4iv(loc, 1, iv.data());
          break;
        default:
          break;
      }
    } else {
      std::vector<float> fv(values.begin(), values.end());
      switch (u.components) {
        case 1:
          gl_.Uniform1fv(loc, 1, fv.data());
          break;
        case 2:
          gl_.Uniform2fv(loc, 1, fv.data());
          break;
        case 3:
          gl_.Uniform3fv(loc, 1, fv.data());
          break;
        case 4:
          gl_.Uniform4fv(loc, 1, fv.data());
          break;
        case 9:
          gl_.UniformMatrix3fv(loc, 1, GL_FALSE, fv.data());
          break;
        case 16:
          gl_.UniformMatrix4fv(loc, 1, GL_FALSE, fv.data());
          break;
        default:
          break;
      }
    }
  }
}

void Renderer::draw_region(int width, int height, int x, int y, int region_width, int region_height) {
  if (!program_) throw Error(codes::gl, "no program to draw");
  if (width < 1 || height < 1 || width > kMaxOutputSide || height > kMaxOutputSide)
    throw Error(codes::gl_limit,
                "output size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                    std::to_string(kMaxOutputSide),
                2);
  x = std::clamp(x, 0, width);
  y = std::clamp(y, 0, height);
  region_width = std::clamp(region_width, 0, width - x);
  region_height = std::clamp(region_height, 0, height - y);
  if (region_width < 1 || region_height < 1) return;
  const bool whole = x == 0 && y == 0 && region_width == width && region_height == height;
  context_.make_current();
  // An attachment: one level, read back texel for texel.
  auto attachment = [&](GLenum internal_format) {
    unsigned texture = 0;
    gl_.GenTextures(1, &texture);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, texture);
    gl_.TexStorage2D(GL_TEXTURE_2D, 1, internal_format, width, height);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
  };
  if (fbo_ == 0 || width != fbo_width_ || height != fbo_height_) {
    if (color_texture_) gl_.DeleteTextures(1, &color_texture_);
    if (status_texture_) gl_.DeleteTextures(1, &status_texture_);
    status_texture_ = 0;
    if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
    color_texture_ = attachment(GL_RGBA32F);
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_texture_, 0);
    GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw Error(codes::gl, "the RGBA32F framebuffer is incomplete");
    check_gl("creating the framebuffer");
    fbo_width_ = width;
    fbo_height_ = height;
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const bool has_loops = !interface_.loops.empty();
  const bool loops_to_buffer =
      has_loops && interface_.loop_status == compiler::LoopStatusOutput::StorageBuffer;
  // Attachment 1 receives the loop status of programs that write it there (docs/language.md),
  // made only when one does: the storage buffer needs none, and at 8192² it would hold 256 MiB.
  // Before bind_uniforms, which binds the light fields' texture units after this one.
  if (has_loops && !loops_to_buffer && !status_texture_) {
    status_texture_ = attachment(GL_R32I);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, status_texture_, 0);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error(codes::gl, "the framebuffer with the loop-status attachment is incomplete");
    check_gl("creating the loop-status attachment");
  }
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0,
                             has_loops && !loops_to_buffer ? GLenum(GL_COLOR_ATTACHMENT1) : GLenum(GL_NONE)};
  gl_.DrawBuffers(2, buffers);
  gl_.Viewport(0, 0, width, height);
  gl_.Disable(GL_BLEND);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.UseProgram(program_);
  bind_uniforms(width, height);
  gl_.BindVertexArray(vao_);
  gl_.Disable(GL_SCISSOR_TEST);
  if (first_frame_pending_) compile_at_one_pixel(loops_to_buffer, width);
  if (loops_to_buffer) loop_status_buffer().bind(static_cast<int>(interface_.loops.size()));
  if (!whole) {
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(x, y, region_width, region_height);
  }
  {
    // The frame itself is bounded in memory (a big render may rightly take long).
    std::optional<DriverWatchdog> watchdog;
    if (first_frame_pending_)
      watchdog.emplace("drawing the first frame of " + program_label(), driver_limits(false));
    const auto start = std::chrono::steady_clock::now();
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.Finish();
    if (first_frame_pending_) times_.first_draw = ms_since(start);
    first_frame_pending_ = false;
  }
  if (!whole) gl_.Disable(GL_SCISSOR_TEST);
  check_gl("drawing the frame");
  const long long pixels = static_cast<long long>(region_width) * region_height;
  if (loops_to_buffer) {
    const LoopStatusReport report = loop_status_buffer().read(width, height);
    check_gl("reading the loop status back");
    check_loop_status(report, pixels, interface_, *sources_);
  } else if (has_loops) {
    std::vector<int32_t> status(static_cast<size_t>(width) * height);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl_.ReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_INT, status.data());
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    check_gl("reading the loop status back");
    check_loop_status(scan_loop_status(status, width, height), pixels, interface_, *sources_);
  }
}

// llvmpipe compiles a program to machine code at its first draw, for the state it is drawn with.
// One pixel drawn first in the same state, under the timed watchdog, bounds that compile in time
// as well as memory without timing the frame's rendering (docs/language.md, "Complexity budget");
// the frame then finds the program compiled. The pixel is drawn again by the frame, and its loop
// status, written to the buffer here, is read and dropped, so the frame reports only its own.
void Renderer::compile_at_one_pixel(bool loops_to_buffer, int width) {
  DriverWatchdog watchdog("compiling " + program_label() + " at its first frame", driver_limits(true));
  const auto start = std::chrono::steady_clock::now();
  if (loops_to_buffer) loop_status_buffer().bind(static_cast<int>(interface_.loops.size()));
  const bool scissor_was_on = gl_.IsEnabled(GL_SCISSOR_TEST);
  GLint scissor[4] = {0, 0, 0, 0};
  gl_.GetIntegerv(GL_SCISSOR_BOX, scissor);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(0, 0, 1, 1);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.Finish();
  gl_.Scissor(scissor[0], scissor[1], scissor[2], scissor[3]);
  if (!scissor_was_on) gl_.Disable(GL_SCISSOR_TEST);
  if (loops_to_buffer) loop_status_buffer().read(width, 1);  // the one pixel's report is not asked for
  times_.first_draw_compile = ms_since(start);
  check_gl("compiling the program at its first frame");
}

LoopStatusBuffer& Renderer::loop_status_buffer() {
  if (!loop_status_buffer_) loop_status_buffer_ = std::make_unique<LoopStatusBuffer>(gl_);
  return *loop_status_buffer_;
}

bool Renderer::set_depth_output(const std::optional<std::array<float, 16>>& view_projection,
                                DiagnosticList& diagnostics) {
  const bool was = depth_view_projection_.has_value();
  depth_view_projection_ = view_projection;
  if (was == view_projection.has_value() || !program_) return true;
  if (!program_file_)
    throw Error(codes::lightfield_depth,
                "per-pixel depth needs a LightShop program: GLSL given as it is cannot be written again");
  context_.make_current();
  return compile_for_lightfields(interface_.lightfields_used, diagnostics);
}

void Renderer::draw_into_current_framebuffer(int x, int y, int width, int height, float depth) {
  if (!program_) throw Error(codes::gl, "no program to draw");
  GLint viewport[4] = {0, 0, 0, 0};
  gl_.GetIntegerv(GL_VIEWPORT, viewport);
  if (viewport[2] < 1 || viewport[3] < 1) return;
  // Errors the host left pending are not ours to report.
  for (int i = 0; i < 32 && gl_.GetError() != GL_NO_ERROR; ++i) {
  }
  const bool scissor_was_on = gl_.IsEnabled(GL_SCISSOR_TEST);
  GLint scissor[4] = {0, 0, 0, 0};
  gl_.GetIntegerv(GL_SCISSOR_BOX, scissor);
  GLint previous_program = 0, previous_vao = 0;
  gl_.GetIntegerv(GL_CURRENT_PROGRAM, &previous_program);
  gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &previous_vao);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(viewport[0] + x, viewport[1] + y, width, height);
  gl_.UseProgram(program_);
  bind_uniforms(viewport[2], viewport[3], viewport[0], viewport[1]);
  if (int loc = location("ls_depth"); loc >= 0) gl_.Uniform1fv(loc, 1, &depth);
  if (depth_view_projection_)
    if (int loc = location("ls_depth_view_projection"); loc >= 0)
      gl_.UniformMatrix4fv(loc, 1, GL_FALSE, depth_view_projection_->data());
  gl_.BindVertexArray(vao_);
  // A host's draw buffer 1 is GL_NONE or its own: loops report through a storage buffer.
  const bool loops_to_buffer =
      !interface_.loops.empty() && interface_.loop_status == compiler::LoopStatusOutput::StorageBuffer;
  if (loops_to_buffer) loop_status_buffer().bind(static_cast<int>(interface_.loops.size()));
  {
    std::optional<DriverWatchdog> watchdog;
    if (first_frame_pending_)
      watchdog.emplace("compiling " + program_label() + " at its first frame", driver_limits(false));
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    first_frame_pending_ = false;
  }
  LoopStatusReport report;
  if (loops_to_buffer) report = loop_status_buffer().read(viewport[2], viewport[3]);
  // The host's state back as it was (textures bound to LightShop's units excepted).
  gl_.Scissor(scissor[0], scissor[1], scissor[2], scissor[3]);
  if (!scissor_was_on) gl_.Disable(GL_SCISSOR_TEST);
  gl_.BindVertexArray(static_cast<GLuint>(previous_vao));
  gl_.UseProgram(static_cast<GLuint>(previous_program));
  check_gl("drawing into the host's framebuffer");
  // The pixels drawn: the rectangle, within the viewport.
  const long long drawn_width = std::max(0, std::min(x + width, viewport[2]) - std::max(x, 0));
  const long long drawn_height = std::max(0, std::min(y + height, viewport[3]) - std::max(y, 0));
  check_loop_status(report, drawn_width * drawn_height, interface_, *sources_);
}

void Renderer::present_to_window(int window_width, int window_height) {
  context_.make_current();
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, window_width, window_height);
  gl_.ClearColor(0, 0, 0, 1);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  present_into(0, 0, window_width, window_height, fbo_width_, fbo_height_);
}

void Renderer::present_into(int x, int y, int width, int height, int frame_width, int frame_height,
                            unsigned target) {
  if (!fbo_ || width < 1 || height < 1) return;
  context_.make_current();
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  // Linear frame values are encoded to sRGB by the window's sRGB-capable framebuffer.
  gl_.Enable(GL_FRAMEBUFFER_SRGB);
  double scale =
      std::min(static_cast<double>(width) / frame_width, static_cast<double>(height) / frame_height);
  int w = static_cast<int>(frame_width * scale), h = static_cast<int>(frame_height * scale);
  int x0 = x + (width - w) / 2, y0 = y + (height - h) / 2;
  gl_.BlitFramebuffer(0, 0, fbo_width_, fbo_height_, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gl_.Disable(GL_FRAMEBUFFER_SRGB);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image Renderer::read_back() const {
  Image image;
  image.width = fbo_width_;
  image.height = fbo_height_;
  image.rgba.resize(static_cast<size_t>(fbo_width_) * fbo_height_ * 4);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<float> bottom_up(image.rgba.size());
  gl_.ReadPixels(0, 0, fbo_width_, fbo_height_, GL_RGBA, GL_FLOAT, bottom_up.data());
  check_gl("reading the frame back");
  const size_t row = static_cast<size_t>(fbo_width_) * 4;
  for (int y = 0; y < fbo_height_; ++y)
    std::copy_n(&bottom_up[static_cast<size_t>(fbo_height_ - 1 - y) * row], row,
                &image.rgba[static_cast<size_t>(y) * row]);
  return image;
}

}  // namespace lightshop::runtime

namespace lightshop::runtime {

std::map<int, lightfield::Geometry> Renderer::sampled_colour_geometries() const {
  std::map<int, lightfield::Geometry> out;
  for (int id : interface_.lightfields_used)
    if (auto found = textures_.find(id);
        found != textures_.end() && found->second->kind != modes::Kind::ray_table)
      out.emplace(id, found->second->geometry);
  return out;
}

}  // namespace lightshop::runtime
