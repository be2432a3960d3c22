#include "lightshop/runtime/cpu_renderer.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "bindings.h"
#include "lightshop/input/read_file.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/animation.h"
#include "loop_status.h"

namespace lightshop::runtime {

CpuRenderer::CpuRenderer() : sources_(std::make_unique<SourceManager>()) {}
CpuRenderer::~CpuRenderer() = default;

bool CpuRenderer::load_scene(const std::filesystem::path& path, DiagnosticList& diagnostics) {
  std::optional<scene::Scene> s = scene::load_scene(path, *sources_, diagnostics);
  if (!s) return false;
  set_scene(std::move(*s));
  return true;
}

void CpuRenderer::set_scene(scene::Scene s) {
  camera_bindings_.clear();  // ids may mean other cameras now
  scene_ = std::move(s);
  has_scene_ = true;
  loaded_.clear();
}

bool CpuRenderer::set_time(double t, DiagnosticList& diagnostics) {
  frame_.time = t;
  if (!has_scene_ || scene_.tracks.empty()) return true;
  // The interpreter reads cameras, transforms and values at each render: evaluating in place is
  // all it needs (the result depends on `t` alone).
  if (std::optional<scene::TrackProblem> problem = scene::animate(scene_, t)) {
    diagnostics.error(problem->code, problem->at, problem->message);
    return false;
  }
  return true;
}

void CpuRenderer::set_lightfield(int id, lightfield::LightField lightfield) {
  supplied_[id] = std::move(lightfield);
  loaded_.erase(id);
}

bool CpuRenderer::load_program(const std::filesystem::path& path, DiagnosticList& diagnostics) {
  // Bounded, regular files only, as lsc reads programs (a FIFO would hang the read).
  std::optional<std::string> text = bindings::read_program(*sources_, path, diagnostics);
  if (!text) return false;
  return set_program_source(path.string(), std::move(*text), diagnostics);
}

bool CpuRenderer::set_program_source(const std::string& name, std::string text, DiagnosticList& diagnostics) {
  FileId file = sources_->add(name, std::move(text));
  compiler::SceneSymbols symbols;
  compiler::CompileOptions options;
  if (has_scene_) {
    symbols = bindings::program_symbols(scene_, supplied_);
    options.scene = &symbols;
  }
  std::unique_ptr<compiler::FileImportLoader> loader =
      bindings::import_loader(include_dirs_, has_scene_ ? &scene_ : nullptr);
  options.imports = loader.get();
  size_t files_before = sources_->size();
  std::unique_ptr<interp::Program> program = interp::Program::compile(*sources_, file, options, diagnostics);
  // The program's own file and every file its imports added (in the order they were read).
  program_paths_ = {std::filesystem::path(sources_->file(file).path())};
  for (size_t f = files_before; f < sources_->size(); ++f)
    program_paths_.emplace_back(sources_->file(FileId(f)).path());
  if (!program) return false;
  // The light fields the program samples, loaded now as the GL renderer does (errors point at
  // the scene's `path`).
  bool ok = true;
  for (int id : program->interface().lightfields_used) {
    if (supplied_.count(id) || loaded_.count(id)) continue;
    std::optional<lightfield::LightField> lf =
        bindings::load_lightfield(has_scene_ ? &scene_ : nullptr, id, diagnostics);
    if (lf)
      loaded_.emplace(id, std::move(*lf));
    else
      ok = false;
  }
  if (!ok) return false;
  // The light fields whose depth it reads must have depth (R0008), as on GL.
  for (int id : program->interface().lightfields_depth) {
    auto s = supplied_.find(id);
    const lightfield::LightField& lf = s != supplied_.end() ? s->second : loaded_.at(id);
    if (std::string problem = bindings::depth_problem(lf); !problem.empty()) {
      const scene::LightFieldRef* ref = has_scene_ && id < static_cast<int>(scene_.lightfields.size())
                                            ? &scene_.lightfields[size_t(id)]
                                            : nullptr;
      Diagnostic& d = diagnostics.error(
          codes::lightfield_depth, ref ? ref->path_span : Span{},
          "light field " + bindings::lightfield_name(has_scene_ ? &scene_ : nullptr, id) + " " + problem);
      d.notes.push_back({Span{}, false, bindings::kDepthHelp});
      ok = false;
    }
  }
  if (!ok) return false;
  warnings_.clear();
  if (has_scene_ && !bindings::check_scene_uniforms(scene_, program->interface(), diagnostics, warnings_))
    return false;
  program_ = std::move(program);
  return true;
}

const compiler::ProgramInterface& CpuRenderer::interface() const {
  static const compiler::ProgramInterface kNone;
  return program_ ? program_->interface() : kNone;
}

bool CpuRenderer::set_uniform_text(const std::string& name, const std::string& value,
                                   DiagnosticList& diagnostics) {
  std::optional<std::vector<double>> values = bindings::uniform_text(
      *sources_, program_ ? &program_->interface() : nullptr, name, value, diagnostics);
  if (!values) return false;
  set_uniform(name, std::move(*values));
  return true;
}

bool CpuRenderer::set_uniform_values(const std::string& name, std::vector<double> values,
                                     DiagnosticList& diagnostics) {
  if (!bindings::check_uniform_values(program_ ? &program_->interface() : nullptr, name, values, diagnostics))
    return false;
  set_uniform(name, std::move(values));
  return true;
}

void CpuRenderer::set_uniform(const std::string& name, std::vector<double> values) {
  bindings::set_override(overrides_, name, std::move(values));
}

bool CpuRenderer::set_text(const std::string& name, const std::string& value, DiagnosticList& diagnostics) {
  return set_texts({{name, value}}, diagnostics);
}

bool CpuRenderer::set_texts(const std::vector<std::pair<std::string, std::string>>& sets,
                            DiagnosticList& diagnostics) {
  return bindings::apply_sets(*sources_, scene_, program_ ? &program_->interface() : nullptr,
                              camera_bindings_, sets, overrides_, diagnostics);
}

bool CpuRenderer::set_view_camera(const std::string& spec, DiagnosticList& diagnostics) {
  return bindings::bind_camera(*sources_, scene_, program_ ? &program_->interface() : nullptr, spec,
                               camera_bindings_, diagnostics);
}

std::optional<int> CpuRenderer::camera_id(const std::string& name_or_id) const {
  return bindings::camera_id(scene_, name_or_id);
}

int CpuRenderer::view_camera() const {
  return bindings::view_camera(interface(), camera_bindings_);
}

interp::Inputs CpuRenderer::inputs(int width, int height) const {
  interp::Inputs in;
  in.width = width;
  in.height = height;
  in.time = static_cast<float>(frame_.time);
  in.frame_index = frame_.frame_index;
  in.frame_count = frame_.frame_count;
  std::copy(std::begin(frame_.mouse), std::end(frame_.mouse), in.mouse);
  std::copy(std::begin(frame_.keys), std::end(frame_.keys), in.keys);
  const compiler::ProgramInterface& iface = interface();
  const scene::Scene* scene = has_scene_ ? &scene_ : nullptr;
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  for (int i = 0; i < std::max(1, iface.num_cameras); ++i) {
    const bindings::CameraUniform c = bindings::camera_uniform(scene, i, camera_bindings_, aspect);
    interp::CameraInput cam;
    std::copy(c.position, c.position + 3, cam.position);
    std::copy(c.lower_left, c.lower_left + 3, cam.lower_left);
    std::copy(c.right, c.right + 3, cam.right);
    std::copy(c.up, c.up + 3, cam.up);
    std::copy(c.lens_right, c.lens_right + 3, cam.lens_right);
    std::copy(c.lens_up, c.lens_up + 3, cam.lens_up);
    cam.focal_scale = c.focal_scale;
    in.cameras.push_back(cam);
  }
  for (int id : iface.lightfields_used) {
    auto s = supplied_.find(id);
    auto l = loaded_.find(id);
    const lightfield::LightField* data = s != supplied_.end() ? &s->second
                                         : l != loaded_.end() ? &l->second
                                                              : nullptr;
    if (!data) continue;
    interp::LightFieldInput lf;
    lf.data = data;
    if (scene && id >= 0 && id < static_cast<int>(scene->lightfields.size())) {
      const scene::LightFieldRef& ref = scene->lightfields[size_t(id)];
      const scene::Mat4 to_local = scene::inverse(ref.transform).value_or(scene::identity());
      std::copy(ref.transform.begin(), ref.transform.end(), lf.local_to_world.begin());
      std::copy(to_local.begin(), to_local.end(), lf.world_to_local.begin());
      lf.sampling = ref.sampling;
      lf.wrap = ref.wrap;
    }
    in.lightfields.emplace(id, lf);
  }
  for (const compiler::UniformInfo& u : iface.uniforms)
    in.uniforms[u.name] = bindings::uniform_values(u, scene, overrides_);
  return in;
}

Image CpuRenderer::render(int width, int height, int threads) {
  if (!program_) throw Error(codes::io, "no program to render");
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0.0f);
  const interp::Inputs in = inputs(width, height);
  int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n = std::min(n, height);
  // The loop status of every pixel, bottom row first, as GL's second output is read back.
  std::vector<int32_t> status(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  // Rows are interleaved across the threads so that a costly region is shared between them.
  auto work = [&](int first) {
    interp::Machine machine(*program_, in);
    for (int y = first; y < height; y += n) {
      float* row = &image.rgba[static_cast<size_t>(height - 1 - y) * static_cast<size_t>(width) * 4];
      for (int x = 0; x < width; ++x) {
        const interp::Color c = machine.run_pixel(x, y);
        row[x * 4 + 0] = c.r;
        row[x * 4 + 1] = c.g;
        row[x * 4 + 2] = c.b;
        row[x * 4 + 3] = c.a;
        status[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
            machine.loop_status();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  check_loop_status(scan_loop_status(status, width, height), static_cast<long long>(width) * height,
                    program_->interface(), *sources_);
  return image;
}

interp::Tracer CpuRenderer::trace(int x, int y, int width, int height) {
  if (!program_) throw Error(codes::io, "no program to trace");
  const interp::Inputs in = inputs(width, height);
  interp::Machine machine(*program_, in);
  interp::Tracer tracer;
  machine.run_pixel(x, y, &tracer);
  return tracer;
}

}  // namespace lightshop::runtime

namespace lightshop::runtime {

std::map<int, lightfield::Geometry> CpuRenderer::sampled_colour_geometries() const {
  std::map<int, lightfield::Geometry> out;
  for (int id : interface().lightfields_used) {
    const lightfield::LightField* lf = nullptr;
    if (auto s = supplied_.find(id); s != supplied_.end())
      lf = &s->second;
    else if (auto l = loaded_.find(id); l != loaded_.end())
      lf = &l->second;
    if (lf && lf->content() == lightfield::Content::color) out.emplace(id, lf->geometry());
  }
  return out;
}

}  // namespace lightshop::runtime
