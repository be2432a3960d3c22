#include "lightshop/live/session.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lightshop/compiler/analysis.h"
#include "lightshop/input/read_file.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/live/navigation.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/scene.h"

namespace lightshop::live {

namespace fs = std::filesystem;

// The codes of programs and scenes, from the one registry.
namespace registry {
#define LIGHTSHOP_PROGRAM_CODE(name, code, phase, meaning) \
  inline constexpr std::string_view program_##name = code;
#define LIGHTSHOP_SCENE_CODE(name, code, phase, meaning) \
  inline constexpr std::string_view scene_##name = code;
#include "lightshop/diagnostics/codes.def"
}  // namespace registry

namespace {

// Larger sources are refused before they are read (the editor holds them whole): the limit every
// reader of programs and scenes has, so the editor refuses only what lsc and lsrender refuse too.
constexpr uintmax_t kMaxDocumentBytes = input::kMaxTextFileBytes;

// A document over that limit gets the limit's own code: the compiler's for a program (E0005),
// the scene library's for a scene (S0011).
std::string_view too_large_code(Document d) {
  return d == Document::Shader ? registry::program_kFileTooLarge : registry::scene_kUnreadable;
}

// A preview's time (checking the program and drawing it), and the pixels of the draw that
// measures the program's cost first (docs/live.md, "Previews").
constexpr double kPreviewBudgetMs = 60;
constexpr int kPreviewProbePixels = 64 * 64;  // never smaller: 16 × 16 shows nothing recognisable
// A preview is skipped when the last one took this much longer than the last driver compile.
constexpr double kPreviewMarginMs = 50;

// A light field's files as a comparable stamp: size and time of a file, or of a folder's newest
// entry (at most kMaxEntries looked at); "" when it is missing.
std::string stamp(const fs::path& path) {
  constexpr int kMaxEntries = 4096;
  std::error_code ec;
  auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return "";
  auto ticks = [](fs::file_time_type t) { return std::to_string(t.time_since_epoch().count()); };
  if (fs::is_regular_file(status))
    return ticks(fs::last_write_time(path, ec)) + ":" + std::to_string(fs::file_size(path, ec));
  if (!fs::is_directory(status)) return "other";
  fs::file_time_type newest = fs::last_write_time(path, ec);
  int count = 0;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end && count < kMaxEntries;
       it.increment(ec), ++count) {
    std::error_code e;
    auto t = it->last_write_time(e);
    if (!e && t > newest) newest = t;
  }
  return ticks(newest) + ":" + std::to_string(count);
}

std::string document_name(Document d) {
  return d == Document::Shader ? "shader" : "scene file";
}

}  // namespace

Session::Session(runtime::Renderer& renderer, SessionOptions options)
    : renderer_(renderer), options_(std::move(options)) {
  shader_.path = options_.shader;
  scene_.path = options_.scene;
  renderer_.set_include_dirs(options_.include_dirs);
  for (Document d : kDocuments) {
    EditorDocument& doc = document(d);
    std::error_code ec;
    disk_times_[d] = fs::last_write_time(doc.path, ec);
    read(doc);
  }
  build_due_ = Clock::time_point{};
  disk_changed_ = false;
}

bool Session::read(EditorDocument& d) {
  std::error_code ec;
  if (!fs::is_regular_file(d.path, ec)) {
    d.missing = true;
    return false;
  }
  if (fs::file_size(d.path, ec) > kMaxDocumentBytes) {
    d.missing = true;
    return false;
  }
  std::ifstream in(d.path, std::ios::binary);
  if (!in) {
    d.missing = true;
    return false;
  }
  std::string text;
  text.resize(kMaxDocumentBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  d.missing = false;
  if (d.text != text || d.saved != text) ++d.version;
  d.text = d.saved = std::move(text);
  return true;
}

void Session::edited(Document d, Clock::time_point now) {
  ++document(d).version;
  build_due_ = now + options_.debounce;
}

void Session::look_at_disk() {
  disk_problems_.clear();
  for (Document d : kDocuments) {
    EditorDocument& doc = document(d);
    std::error_code ec;
    bool present = fs::is_regular_file(doc.path, ec);
    auto time = present ? fs::last_write_time(doc.path, ec) : fs::file_time_type::min();
    if (present && fs::file_size(doc.path, ec) > kMaxDocumentBytes) {
      Problem p;
      p.document = d;
      p.code = std::string(too_large_code(d));
      p.message =
          doc.path.string() + " is larger than " + std::to_string(kMaxDocumentBytes >> 20) + " MiB: not read";
      p.summary = doc.path.string() + ": error: " + p.message;
      disk_problems_.push_back(p);
      // A build shows the problem (and a file that shrinks back is read at its next change).
      if (time != disk_times_[d]) disk_changed_ = true;
      disk_times_[d] = time;
      continue;
    }
    if (!present) {
      if (!doc.missing) disk_changed_ = true;
      doc.missing = true;
      Problem p;
      p.document = d;
      p.severity = Severity::Warning;
      p.code = "missing";
      p.message =
          "the " + document_name(d) + " " + doc.path.string() +
          " is missing on disk (deleted or moved): the editor keeps its text; it is read again when it "
          "reappears, and Ctrl+S writes it back";
      p.summary = doc.path.string() + ": warning: missing on disk; waiting for it to reappear";
      disk_problems_.push_back(p);
      disk_times_[d] = time;
      continue;
    }
    if (time == disk_times_[d] && !doc.missing) continue;
    disk_times_[d] = time;
    disk_changed_ = true;
    if (doc.modified() && !doc.missing) {
      // Two sets of changes: the editor's are kept, and the file's are not silently lost either.
      Problem p;
      p.document = d;
      p.severity = Severity::Warning;
      p.code = "changed";
      p.message = doc.path.string() +
                  " changed on disk while it has unsaved edits here: the editor's text is kept; "
                  "Ctrl+S overwrites the file";
      p.summary = doc.path.string() + ": warning: changed on disk; unsaved edits kept";
      disk_problems_.push_back(p);
      continue;
    }
    doc.missing = false;
    std::string before = doc.text;
    read(doc);
  }
}

void Session::look_at_lightfields() {
  if (!renderer_.has_program()) return;
  const scene::Scene& s = renderer_.scene();
  for (int id : renderer_.interface().lightfields_used) {
    if (id < 0 || id >= static_cast<int>(s.lightfields.size())) continue;
    const fs::path& path = s.lightfields[static_cast<size_t>(id)].path;
    std::string now = stamp(path);
    auto it = lightfield_stamps_.find(id);
    if (it == lightfield_stamps_.end() || it->second.first != path.string()) {
      lightfield_stamps_[id] = {path.string(), now};
      continue;
    }
    if (it->second.second == now) continue;
    it->second.second = now;
    renderer_.invalidate_lightfield(id);
    depth_generation_ = -1;
    disk_changed_ = true;
  }
}

// The program's files after its own (the renderer lists what the last build read, also when the
// build failed, so that fixing a broken imported file rebuilds too).
void Session::look_at_imports() {
  const std::vector<fs::path>& files = renderer_.program_files();
  std::map<std::string, std::string> now;
  for (size_t i = 1; i < files.size(); ++i) now[files[i].string()] = stamp(files[i]);
  for (const auto& [path, stamped] : now) {
    auto it = import_stamps_.find(path);
    if (it != import_stamps_.end() && it->second != stamped) disk_changed_ = true;
  }
  import_stamps_ = std::move(now);
}

bool Session::poll(Clock::time_point now) {
  if (now - last_disk_look_ >= options_.disk_poll) {
    last_disk_look_ = now;
    look_at_disk();
    look_at_lightfields();
    look_at_imports();
    if (disk_changed_) {
      disk_changed_ = false;
      if (!build_due_ || *build_due_ > now) build_due_ = now;
    }
  }
  if (!build_due_ || now < *build_due_) return false;
  // A preview is worth drawing while the driver's compile is slow next to it: the last preview
  // took `preview_->ms`, the last program's compile `first_draw_compile`. Where the interpreter is
  // the slower (a loop of many lens samples compiles quickly and interprets slowly), the build
  // goes first and its first frame, drawn small, is the quicker picture.
  const double compile_ms = renderer_.startup_times().first_draw_compile;
  const bool preview_slower = preview_ && compile_ms > 0 && preview_->ms > compile_ms + kPreviewMarginMs;
  if (options_.preview_pixels > 0 && ready_ && shader_.version != built_shader_version_ &&
      shader_.version != previewed_version_ && !preview_slower) {
    previewed_version_ = shader_.version;
    // Shown first: the build (and the driver's compile at its first frame) follows at the next poll.
    if (draw_preview()) return true;
  }
  build_due_.reset();
  build();
  return true;
}

template <class R>
bool Session::bind_view(R& r, DiagnosticList& diagnostics) const {
  bool ok = true;
  if (chosen_camera_) {
    const auto& used = r.interface().cameras_used;
    int slot = used.empty() ? 0 : used.front();
    ok = r.set_view_camera(std::to_string(slot) + "=" + std::to_string(*chosen_camera_), diagnostics);
  } else if (!options_.camera.empty()) {
    ok = r.set_view_camera(options_.camera, diagnostics);
  }
  r.clear_uniform_overrides();
  ok = r.set_texts(options_.sets, diagnostics) && ok;
  // Cameras moved in the window win over the file and --set, while the scene has them.
  std::vector<scene::Camera> cameras = r.scene().cameras;
  for (auto& [id, camera] : moved_cameras_)
    if (id < static_cast<int>(cameras.size())) {
      scene::Camera moved = camera;
      moved.name = cameras[static_cast<size_t>(id)].name;
      moved.declared_at = cameras[static_cast<size_t>(id)].declared_at;
      moved.name_span = cameras[static_cast<size_t>(id)].name_span;
      cameras[static_cast<size_t>(id)] = moved;
    }
  r.update_cameras(std::move(cameras));
  return ok;
}

bool Session::prepare_preview_scene() {
  if (preview_renderer_ && preview_scene_text_ == scene_.text) return true;
  preview_renderer_.reset();
  auto r = std::make_unique<runtime::CpuRenderer>();
  r->set_include_dirs(options_.include_dirs);
  DiagnosticList diagnostics;
  const FileId file = r->sources().add(scene_.path.string(), scene_.text);
  std::optional<scene::Scene> s = scene::parse_scene(r->sources(), file, scene_.path, diagnostics);
  if (!s) return false;
  r->set_scene(std::move(*s));
  preview_renderer_ = std::move(r);
  preview_scene_text_ = scene_.text;
  return true;
}

bool Session::draw_preview() {
  const auto t0 = Clock::now();
  try {
    if (!prepare_preview_scene()) return false;
    runtime::CpuRenderer& r = *preview_renderer_;
    DiagnosticList diagnostics;
    if (!r.set_program_source(shader_.path.string(), shader_.text, diagnostics)) return false;
    r.clear_camera_bindings();
    if (!bind_view(r, diagnostics)) return false;
    for (const Parameter& p : parameters_.list())
      if (p.changed) r.set_uniform(p.info.name, p.value);
    r.frame() = renderer_.frame();
    // The output's aspect at `pixels` pixels, never larger than the output.
    const double w = std::max(1, options_.output_width), h = std::max(1, options_.output_height);
    auto draw = [&](double pixels) {
      const double scale = std::min(1.0, std::sqrt(pixels / (w * h)));
      return r.render(std::max(1, static_cast<int>(std::lround(w * scale))),
                      std::max(1, static_cast<int>(std::lround(h * scale))));
    };
    // A program's cost per pixel is known only once it runs (a 256-sample lens loop costs a
    // hundred times a pinhole's), so a tiny draw measures it, and the preview gets as many pixels
    // as the rest of the time budget buys, up to preview_pixels.
    const double first_pixels = std::min<double>(kPreviewProbePixels, options_.preview_pixels);
    Preview p;
    const auto t1 = Clock::now();
    p.image = draw(first_pixels);
    const double probe_ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
    const double left_ms =
        kPreviewBudgetMs - std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    const double affordable = left_ms > 0 ? first_pixels * left_ms / std::max(probe_ms, 0.01) : 0;
    const double pixels = std::min<double>(options_.preview_pixels, affordable);
    if (pixels >= 2 * first_pixels) p.image = draw(pixels);
    p.shader_version = shader_.version;
    p.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    preview_ = std::move(p);
    ++previews_;
    return true;
  } catch (const runtime::Error&) {
    return false;  // a loop limit or a light field that cannot be read: the build reports it
  }
}

std::optional<Document> Session::document_of(FileId file) const {
  auto it = built_files_.find(file);
  if (it == built_files_.end()) return std::nullopt;
  return it->second;
}

void Session::add_problems(const DiagnosticList& diagnostics) {
  const SourceManager& sources = renderer_.sources();
  for (const Diagnostic& d : diagnostics.all()) {
    Problem p;
    p.severity = d.severity;
    p.code = d.code;
    p.message = d.message;
    for (const DiagnosticNote& n : d.notes) p.message += "\n" + n.message;
    p.document = document_of(d.span.file);
    std::string place;
    if (d.span.file < sources.size()) {
      const SourceFile& f = sources.file(d.span.file);
      LineColumn lc = f.position(d.span.begin);
      p.begin = d.span.begin;
      p.end = std::max(d.span.end, d.span.begin);
      p.line = lc.line;
      p.column = lc.column;
      place = f.path() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": ";
    }
    const char* severity = d.severity == Severity::Error     ? "error"
                           : d.severity == Severity::Warning ? "warning"
                                                             : "note";
    p.summary = place + severity + (d.code.empty() ? "" : "[" + d.code + "]") + ": " + d.message;
    problems_.push_back(std::move(p));
  }
}

bool Session::build() {
  auto t0 = Clock::now();
  problems_ = disk_problems_;
  built_files_.clear();
  DiagnosticList diagnostics;
  SourceManager& sources = renderer_.sources();
  bool ok = false;
  try {
    FileId scene_file = sources.add(scene_.path.string(), scene_.text);
    built_files_[scene_file] = Document::Scene;
    std::optional<scene::Scene> s = scene::parse_scene(sources, scene_file, scene_.path, diagnostics);
    if (s) {
      renderer_.set_scene(std::move(*s));
      built_files_[static_cast<FileId>(sources.size())] = Document::Shader;
      ok = renderer_.set_program_source(shader_.path.string(), shader_.text, diagnostics);
      import_stamps_.clear();
      look_at_imports();  // what this build read, as it was read
    }
    if (ok) {
      ok = bind_view(renderer_, diagnostics);
      parameters_.rebind(renderer_.interface(),
                         [&](const compiler::UniformInfo& u) { return renderer_.uniform_value(u); });
      for (const Parameter& p : parameters_.list())
        if (p.changed) renderer_.set_uniform(p.info.name, p.value);
      diagnostics.append(renderer_.warnings());
    }
  } catch (const runtime::Error& e) {
    ok = false;
    Problem p;
    p.code = e.code();
    p.message = e.what();
    p.summary = std::string("error[") + e.code() + "]: " + e.what();
    problems_.push_back(std::move(p));
  }
  add_problems(diagnostics);
  // Light fields the new scene names are watched from now on.
  if (ok) look_at_lightfields();
  stale_ = !ok;
  built_shader_version_ = shader_.version;
  if (ok) {
    ready_ = true;
    ++generation_;
    good_shader_text_ = shader_.text;
    good_scene_text_ = scene_.text;
    good_scene_ = renderer_.scene();
  } else if (good_scene_) {
    // The renderer keeps the last good program; its scene and view go back with it.
    try {
      renderer_.set_scene(*good_scene_);
      DiagnosticList ignored;
      bind_view(renderer_, ignored);
      for (const Parameter& p : parameters_.list())
        if (p.changed) renderer_.set_uniform(p.info.name, p.value);
    } catch (const runtime::Error&) {
    }
  }
  last_build_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return ok;
}

void Session::report_failure(const runtime::Error& e) {
  Problem p;
  p.code = e.code();
  p.message = e.what();
  p.summary = std::string("error[") + e.code() + "]: " + e.what();
  problems_.push_back(std::move(p));
  stale_ = true;
}

size_t Session::error_count() const {
  return static_cast<size_t>(std::count_if(problems_.begin(), problems_.end(),
                                           [](const Problem& p) { return p.severity == Severity::Error; }));
}

std::string Session::save(Document d) {
  EditorDocument& doc = document(d);
  try {
    lightfield::write_atomically(doc.path, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      out.write(doc.text.data(), static_cast<std::streamsize>(doc.text.size()));
      out.close();
      if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
    });
  } catch (const std::exception& e) {
    return doc.path.string() + ": not saved: " + e.what();
  }
  doc.saved = doc.text;
  doc.missing = false;
  std::error_code ec;
  disk_times_[d] = fs::last_write_time(doc.path, ec);
  disk_problems_.erase(std::remove_if(disk_problems_.begin(), disk_problems_.end(),
                                      [&](const Problem& p) { return p.document == d; }),
                       disk_problems_.end());
  build_due_ = Clock::time_point{};
  return "";
}

std::string Session::save_parameters() {
  std::vector<UniformText> values;
  const scene::Scene& s = renderer_.scene();
  for (const Parameter& p : parameters_.list()) {
    bool in_scene = s.find_uniform(p.info.name) != nullptr;
    if (p.changed || in_scene || p.value != p.info.default_value)
      values.push_back({p.info.name, format_value(p), p.value});
  }
  if (values.empty()) return "";
  std::string why;
  std::optional<std::string> text = with_uniforms(scene_.text, scene_.path, values, why);
  if (!text) return scene_.path.string() + ": parameters not saved: " + why;
  std::string before = scene_.text;
  scene_.text = *text;
  if (std::string error = save(Document::Scene); !error.empty()) {
    scene_.text = before;
    return error;
  }
  ++scene_.version;
  parameters_.mark_saved();
  build();
  return "";
}

void Session::apply(const Parameter& p) {
  renderer_.set_uniform(p.info.name, p.value);
}

bool Session::choose_camera(int id) {
  if (id < 0 || id >= static_cast<int>(cameras().size())) return false;
  chosen_camera_ = id;
  return build();
}

void Session::move_camera(const scene::Camera& camera) {
  moved_cameras_[camera.id] = camera;
  std::vector<scene::Camera> cams = renderer_.scene().cameras;
  if (camera.id >= 0 && camera.id < static_cast<int>(cams.size())) {
    cams[static_cast<size_t>(camera.id)] = camera;
    renderer_.update_cameras(std::move(cams));
  }
}

void Session::reset_camera(int id) {
  moved_cameras_.erase(id);
  build();
}

namespace {

// A parameter's value as `--set` takes it: `1,0,0` rather than `[1, 0, 0]`, for a shell.
std::string set_value(const Parameter& p) {
  std::string v = format_value(p);
  if (!v.starts_with("[")) return v;
  std::string plain;
  for (char c : v.substr(1, v.size() - 2))
    if (c != ' ') plain += c;
  return plain;
}

}  // namespace

std::vector<std::string> Session::lsrender_arguments(int width, int height, double time,
                                                     const fs::path& scene, const fs::path& shader) const {
  std::vector<std::string> args = {"lsrender", (scene.empty() ? scene_.path : scene).string(),
                                   (shader.empty() ? shader_.path : shader).string(), "--size",
                                   std::to_string(width) + "x" + std::to_string(height)};
  if (chosen_camera_) {
    const auto& used = renderer_.interface().cameras_used;
    args.insert(args.end(), {"--camera", std::to_string(used.empty() ? 0 : used.front()) + "=" +
                                             std::to_string(*chosen_camera_)});
  } else if (!options_.camera.empty()) {
    args.insert(args.end(), {"--camera", options_.camera});
  }
  // The camera shown and every moved camera, whole: the file may say something else by now.
  std::vector<int> ids = {renderer_.view_camera()};
  for (const auto& [id, camera] : moved_cameras_)
    if (id != ids.front()) ids.push_back(id);
  for (int id : ids)
    if (id >= 0 && id < static_cast<int>(cameras().size()))
      for (const std::string& a : camera_set_arguments(cameras()[static_cast<size_t>(id)]))
        args.insert(args.end(), {"--set", a});
  // A uniform a track animates is left to the track (and `--time`) unless it was changed here.
  const std::vector<scene::Track>& tracks = renderer_.scene().tracks;
  auto animated = [&](const std::string& name) {
    return std::any_of(tracks.begin(), tracks.end(), [&](const scene::Track& t) {
      return t.target == scene::Track::Target::Uniform && t.attribute == name;
    });
  };
  for (const Parameter& p : parameters_.list())
    if (p.changed || !animated(p.info.name))
      args.insert(args.end(), {"--set", p.info.name + "=" + set_value(p)});
  const compiler::ProgramInterface& i = renderer_.interface();
  if (i.uses_time || !tracks.empty()) args.insert(args.end(), {"--time", std::to_string(time)});
  if (i.uses_frame)
    args.insert(args.end(), {"--accumulate", std::to_string(std::max(1, renderer_.frame().frame_count))});
  if (i.uses_mouse) {
    const float* m = renderer_.frame().mouse;
    int buttons = (m[2] != 0 ? 1 : 0) | (m[3] != 0 ? 2 : 0);
    args.insert(args.end(),
                {"--mouse", std::to_string(static_cast<int>(m[0])) + "," +
                                std::to_string(static_cast<int>(m[1])) + "," + std::to_string(buttons)});
  }
  if (i.uses_keys) {
    const uint32_t* keys = renderer_.frame().keys;
    for (const compiler::BuiltinInfo& b : compiler::builtin_info())
      if (b.is_constant && b.name.starts_with("LI_KEY_") && b.name.size() > 7) {
        int code = static_cast<int>(b.value);
        if (code >= 0 && code < 256 && (keys[code / 32] >> (code % 32) & 1u))
          args.insert(args.end(), {"--key", b.name.substr(7)});
      }
  }
  return args;
}

runtime::PixelTrace Session::trace_pixel(int x, int y, int width, int height, double time) const {
  runtime::PixelTraceRequest q;
  q.scene = scene_.path;
  q.scene_text = scene_.text;
  q.shader = shader_.path;
  q.text = shader_.text;
  // The order of build(): --camera (or the camera chosen), --set, the cameras moved, the
  // parameters changed.
  if (chosen_camera_) {
    const auto& used = renderer_.interface().cameras_used;
    q.camera = std::to_string(used.empty() ? 0 : used.front()) + "=" + std::to_string(*chosen_camera_);
  } else {
    q.camera = options_.camera;
  }
  q.sets = options_.sets;
  for (const auto& [id, camera] : moved_cameras_)
    if (id >= 0 && id < static_cast<int>(cameras().size()))
      for (const std::string& a : camera_set_arguments(cameras()[static_cast<size_t>(id)])) {
        const size_t eq = a.find('=');
        q.sets.emplace_back(a.substr(0, eq), eq == std::string::npos ? "" : a.substr(eq + 1));
      }
  for (const Parameter& p : parameters_.list())
    if (p.changed) q.sets.emplace_back(p.info.name, set_value(p));
  q.frame = renderer_.frame();
  q.frame.time = time;
  q.x = x;
  q.y = y;
  q.width = width;
  q.height = height;
  return runtime::trace_pixel(q);
}

Session::Focus Session::focus_at(const scene::Camera& camera, int x, int y, int width, int height) {
  Focus out;
  if (!ready_ || !renderer_.has_program()) {
    out.error = "no program yet: nothing to focus at";
    return out;
  }
  if (depth_generation_ != generation_) {
    depth_.reset();
    depth_error_.clear();
    depth_generation_ = generation_;
    DiagnosticList diagnostics;
    depth_ =
        runtime::CameraDepth::load(renderer_.scene(), renderer_.interface().lightfields_used, diagnostics);
    if (!depth_ && !diagnostics.all().empty()) {
      const Diagnostic& d = diagnostics.all().front();
      depth_error_ = "error[" + d.code + "]: " + d.message;
    }
  }
  if (!depth_) {
    out.error = depth_error_;
    return out;
  }
  scene::Camera focused = camera;
  const std::optional<runtime::CameraDepth::Focus> f = depth_->focus(focused, width, height, x, y);
  if (!f) {
    out.error = "nothing to focus at: the ray through pixel (" + std::to_string(x) + ", " +
                std::to_string(y) + ") meets no depth";
    return out;
  }
  out.camera = focused;
  out.depth = f->depth;
  out.distance = f->distance;
  return out;
}

}  // namespace lightshop::live
