#include "bindings.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "lightshop/compiler/tokens.h"
#include "lightshop/input/read_file.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/animation.h"
#include "lightshop/scene/camera_attributes.h"
#include "lightshop/scene/contents.h"

namespace lightshop::runtime::bindings {

namespace {

std::string trim(std::string s) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && space(s.back())) s.pop_back();
  size_t i = 0;
  while (i < s.size() && space(s[i])) ++i;
  return s.substr(i);
}

scene::Vec3 unit(const scene::Vec3& v) {
  double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? scene::Vec3{v[0] / l, v[1] / l, v[2] / l} : v;
}

void set3(float* out, const scene::Vec3& v) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

}  // namespace

ParsedValues parse_values(std::string text) {
  ParsedValues result;
  text = trim(text);
  if (text == "true" || text == "false") {
    result.is_bool = true;
    result.values = {text == "true" ? 1.0 : 0.0};
    return result;
  }
  auto fail = [&](std::string why) {
    result.values.clear();
    result.problem = std::move(why);
    return result;
  };
  if (!text.empty() && (text.front() == '[' || text.front() == '(')) {
    char close = text.front() == '[' ? ']' : ')';
    if (text.back() != close)
      return fail(std::string("a `") + text.front() + "` without its `" + close + "`");
    text = trim(text.substr(1, text.size() - 2));
  }
  if (text.empty()) return fail("no value");
  // Elements are separated by a comma or by spaces; a comma with nothing before or after it
  // is an element left out (`1,,3`), not a separator to skip.
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ',') return fail("an empty element (two commas, or a comma at an end)");
    size_t end = i;
    while (end < text.size() && text[end] != ',' && !space(text[end])) ++end;
    const std::string word = text.substr(i, end - i);
    double v = 0;
    auto [stop, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (word == "true" || word == "false")
      return fail("`" + word + "` among numbers (a boolean is a value of its own)");
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && stop == word.data() + word.size() && std::isfinite(v) &&
         std::abs(v) > double(std::numeric_limits<float>::max())))
      return fail("`" + word + "` is beyond a 32-bit float's range (it would be infinite)");
    if (ec != std::errc() || stop != word.data() + word.size()) return fail("`" + word + "` is not a number");
    if (!std::isfinite(v)) return fail("`" + word + "` is not a finite number");
    result.values.push_back(v);
    if (result.values.size() > 16) return fail("more than 16 numbers");
    i = end;
    while (i < text.size() && space(text[i])) ++i;
    if (i < text.size() && text[i] == ',') {
      ++i;
      while (i < text.size() && space(text[i])) ++i;
      if (i == text.size() || text[i] == ',')
        return fail("an empty element (two commas, or a comma at an end)");
    }
  }
  return result;
}

void set_override(Overrides& overrides, const std::string& name, std::vector<double> values) {
  for (auto& [n, v] : overrides)
    if (n == name) {
      v = std::move(values);
      return;
    }
  overrides.emplace_back(name, std::move(values));
}

namespace {

// A value set for a uniform the program declares but never reads changes nothing: a warning, as
// for a camera the program never reads (the value is still taken).
void warn_if_unread(const compiler::UniformInfo& uniform, Span span, DiagnosticList& diagnostics) {
  if (uniform.read) return;
  Diagnostic d;
  d.severity = Severity::Warning;
  d.code = codes::unknown_uniform;
  d.span = span;
  d.message =
      "the program declares uniform `" + uniform.name + "` but never reads it, so this value changes nothing";
  diagnostics.add(std::move(d));
}

}  // namespace

std::optional<std::vector<double>> uniform_text(SourceManager& sources,
                                                const compiler::ProgramInterface* interface,
                                                const std::string& name, const std::string& value,
                                                DiagnosticList& diagnostics) {
  std::string text = "--set " + name + "=" + value;
  FileId file = sources.add("<command line>", text);
  Span value_span{file, static_cast<uint32_t>(6 + name.size() + 1), static_cast<uint32_t>(text.size())};
  ParsedValues parsed = parse_values(value);
  if (!parsed.problem.empty()) {
    diagnostics.error(codes::set_syntax, value_span,
                      "cannot read `" + value + "` as a value: " + parsed.problem +
                          " (a number, `true`/`false`, or numbers separated by commas)");
    return std::nullopt;
  }
  std::optional<std::vector<double>> values = std::move(parsed.values);
  if (interface) {
    auto it = std::find_if(interface->uniforms.begin(), interface->uniforms.end(),
                           [&](const compiler::UniformInfo& u) { return u.name == name; });
    if (it == interface->uniforms.end()) {
      diagnostics.error(codes::unknown_uniform, Span{file, 6, static_cast<uint32_t>(6 + name.size())},
                        scene::unknown_uniform_message(*interface, name));
      return std::nullopt;
    }
    if (!scene::check_uniform_value(*it, *values, value_span, diagnostics, parsed.is_bool))
      return std::nullopt;
    warn_if_unread(*it, Span{file, 6, static_cast<uint32_t>(6 + name.size())}, diagnostics);
  }
  return values;
}

std::unique_ptr<compiler::FileImportLoader> import_loader(
    const std::vector<std::filesystem::path>& include_dirs, const scene::Scene* scene) {
  std::vector<std::filesystem::path> dirs = include_dirs;
  if (scene) dirs.insert(dirs.end(), scene->include_dirs.begin(), scene->include_dirs.end());
  return std::make_unique<compiler::FileImportLoader>(compiler::import_search_path(dirs));
}

std::vector<std::filesystem::path> file_paths(const SourceManager& sources,
                                              const std::vector<FileId>& files) {
  std::vector<std::filesystem::path> out;
  for (FileId f : files) out.emplace_back(sources.file(f).path());
  return out;
}

std::optional<std::string> read_program(SourceManager& sources, const std::filesystem::path& path,
                                        DiagnosticList& diagnostics) {
  // Bounded, regular files only, as lsc reads programs (a FIFO would hang the read).
  input::ReadResult read = input::read_regular_file(path, input::kMaxTextFileBytes);
  if (read.status == input::ReadStatus::too_large) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    compiler::report_program_too_large(diagnostics, sources.add(path.string(), ""),
                                       ec ? input::kMaxTextFileBytes + 1 : bytes);
    return std::nullopt;
  }
  if (!read) throw Error(codes::io, path.string() + ": cannot read the program: " + read.message, 2);
  return std::move(read.text);
}

bool check_uniform_values(const compiler::ProgramInterface* interface, const std::string& name,
                          const std::vector<double>& values, DiagnosticList& diagnostics) {
  if (!interface) return true;
  auto it = std::find_if(interface->uniforms.begin(), interface->uniforms.end(),
                         [&](const compiler::UniformInfo& u) { return u.name == name; });
  if (it == interface->uniforms.end()) {
    diagnostics.error(codes::unknown_uniform, Span{}, scene::unknown_uniform_message(*interface, name));
    return false;
  }
  if (!scene::check_uniform_value(*it, values, Span{}, diagnostics)) return false;
  warn_if_unread(*it, Span{}, diagnostics);
  return true;
}

std::optional<int> camera_id(const scene::Scene& scene, const std::string& name_or_id) {
  int id = -1;
  auto [end, ec] = std::from_chars(name_or_id.data(), name_or_id.data() + name_or_id.size(), id);
  bool numeric = ec == std::errc() && end == name_or_id.data() + name_or_id.size();
  if (!numeric) {
    const scene::Camera* c = scene.find_camera(name_or_id);
    id = c ? c->id : -1;
  }
  if (id < 0 || id >= static_cast<int>(scene.cameras.size())) return std::nullopt;
  return id;
}

namespace {

std::string camera_list(const scene::Scene& scene) {
  std::string known;
  for (const auto& c : scene.cameras)
    known += (known.empty() ? "" : ", ") + (c.name.empty() ? std::to_string(c.id) : c.name);
  return known.empty() ? std::string(" (it has none)") : " (it has: " + known + ")";
}

std::string camera_label(const scene::Scene& scene, int id) {
  const scene::Camera* c =
      id >= 0 && id < static_cast<int>(scene.cameras.size()) ? &scene.cameras[size_t(id)] : nullptr;
  return c && !c->name.empty() ? "`" + c->name + "` (id " + std::to_string(id) + ")"
                               : "id " + std::to_string(id);
}

}  // namespace

namespace {

// `--set CAMERA.KEY=VALUE` into `scene`'s camera, each value checked alone; the camera as a whole
// is checked by the caller. The camera's id, or nullopt with the error in `diagnostics`.
// `value_span`: where the value is, for a later error about the camera.
std::optional<int> set_camera_attribute(SourceManager& sources, scene::Scene& scene, const std::string& name,
                                        const std::string& value, DiagnosticList& diagnostics,
                                        Span& value_span) {
  const size_t dot = name.find('.');
  std::string text = "--set " + name + "=" + value;
  FileId file = sources.add("<command line>", text);
  const uint32_t name_begin = 6, attribute_begin = static_cast<uint32_t>(6 + dot + 1);
  const uint32_t value_begin = static_cast<uint32_t>(6 + name.size() + 1);
  value_span = Span{file, value_begin, static_cast<uint32_t>(text.size())};
  std::string camera_name = name.substr(0, dot), key = name.substr(dot + 1);
  std::optional<int> id = camera_id(scene, camera_name);
  if (!id) {
    diagnostics.error(codes::camera, Span{file, name_begin, static_cast<uint32_t>(name_begin + dot)},
                      "the scene has no camera `" + camera_name + "`" + camera_list(scene));
    return std::nullopt;
  }
  scene::Camera& camera = scene.cameras[static_cast<size_t>(*id)];
  if (std::optional<std::string> problem = scene::camera_key_problem(camera, key)) {
    diagnostics.error(codes::camera_attribute, Span{file, attribute_begin, value_begin - 1}, *problem);
    return std::nullopt;
  }
  const scene::CameraAttribute* attribute = scene::find_camera_attribute(key);
  ParsedValues parsed = parse_values(value);
  const std::string takes =
      "`" + key + "` takes " +
      (attribute->components == 1 ? std::string("a number")
                                  : std::to_string(attribute->components) + " numbers, e.g. 0,0,1");
  std::string problem = !parsed.problem.empty() ? takes + ", found `" + value + "`: " + parsed.problem
                        : parsed.is_bool        ? takes + ", found `" + value + "`"
                                                : scene::check_camera_value(*attribute, parsed.values);
  if (!problem.empty()) {
    diagnostics.error(codes::camera_attribute, value_span, problem);
    return std::nullopt;
  }
  scene::set_camera_value(camera, *attribute, parsed.values);
  // A value set by hand holds at every time: the tracks that drive it are dropped.
  scene::pin_camera_attribute(scene, *id, key);
  return id;
}

}  // namespace

bool set_camera_text(SourceManager& sources, scene::Scene& scene, const std::string& name,
                     const std::string& value, DiagnosticList& diagnostics) {
  Overrides none;
  return apply_sets(sources, scene, nullptr, {}, {{name, value}}, none, diagnostics);
}

bool apply_sets(SourceManager& sources, scene::Scene& scene, const compiler::ProgramInterface* interface,
                const CameraBindings& camera_bindings, const Sets& sets, Overrides& overrides,
                DiagnosticList& diagnostics) {
  bool ok = true;
  const std::vector<scene::Camera> before = scene.cameras;
  const std::vector<scene::Track> tracks_before = scene.tracks;
  std::map<int, Span> changed;  // camera id -> the last value set on it
  for (const auto& [name, value] : sets) {
    if (name.find('.') == std::string::npos) {
      std::optional<std::vector<double>> values = uniform_text(sources, interface, name, value, diagnostics);
      if (values)
        set_override(overrides, name, std::move(*values));
      else
        ok = false;
      continue;
    }
    Span value_span;
    if (std::optional<int> id = set_camera_attribute(sources, scene, name, value, diagnostics, value_span))
      changed[*id] = value_span;
    else
      ok = false;
  }
  // Each camera is checked as a whole once all its values are in: two values that only together
  // make a camera that makes sense (a new image plane's corner and its edges) are taken together.
  for (const auto& [id, span] : changed)
    if (auto geometry = scene::check_camera_geometry(scene.cameras[static_cast<size_t>(id)])) {
      diagnostics.error(codes::camera_attribute, span,
                        "camera " + camera_label(scene, id) + " no longer makes sense: " + geometry->message);
      ok = false;
    }
  if (!ok) {
    scene.cameras = before;
    scene.tracks = tracks_before;
    return false;
  }
  if (interface) {
    std::set<int> shown;
    for (int slot : interface->cameras_used) {
      auto bound = camera_bindings.find(slot);
      shown.insert(bound != camera_bindings.end() ? bound->second : slot);
    }
    for (const auto& [id, span] : changed)
      if (!shown.count(id)) {
        std::string read;
        for (int s : shown) read += (read.empty() ? "" : ", ") + camera_label(scene, s);
        Diagnostic d;
        d.severity = Severity::Warning;
        d.code = codes::camera_attribute;
        d.span = span;
        d.message = "the program never reads camera " + camera_label(scene, id) +
                    ", so this value changes nothing" +
                    (read.empty() ? std::string(" (it reads no camera)") : " (it reads " + read + ")");
        diagnostics.add(std::move(d));
      }
  }
  return true;
}

bool bind_camera(SourceManager& sources, const scene::Scene& scene,
                 const compiler::ProgramInterface* interface, const std::string& spec,
                 CameraBindings& camera_bindings, DiagnosticList& diagnostics) {
  std::string text = "--camera " + spec;
  size_t eq = spec.find('=');
  std::string slot_text = eq == std::string::npos ? "" : spec.substr(0, eq);
  std::string name = eq == std::string::npos ? spec : spec.substr(eq + 1);
  const uint32_t name_begin = static_cast<uint32_t>(9 + (eq == std::string::npos ? 0 : eq + 1));
  std::optional<int> source = camera_id(scene, name);
  if (!source) {
    FileId file = sources.add("<command line>", text);
    diagnostics.error(codes::camera, Span{file, name_begin, static_cast<uint32_t>(text.size())},
                      "the scene has no camera `" + name + "`" + camera_list(scene));
    return false;
  }
  // The camera to replace: the one named before `=`, else the one the program reads.
  int slot = 0;
  if (!slot_text.empty()) {
    std::optional<int> s = camera_id(scene, slot_text);
    if (!s) {
      FileId file = sources.add("<command line>", text);
      diagnostics.error(codes::camera, Span{file, 9, static_cast<uint32_t>(9 + eq)},
                        "the scene has no camera `" + slot_text + "`" + camera_list(scene));
      return false;
    }
    slot = *s;
  } else if (interface && interface->cameras_used.size() > 1) {
    std::string used;
    for (size_t i = 0; i < interface->cameras_used.size(); ++i)
      used += (i == 0                                    ? ""
               : i + 1 == interface->cameras_used.size() ? " and "
                                                         : ", ") +
              camera_label(scene, interface->cameras_used[i]);
    FileId file = sources.add("<command line>", text);
    diagnostics.error(codes::camera, Span{file, 9, static_cast<uint32_t>(text.size())},
                      "the program reads several cameras (" + used + "): say which one `" + name +
                          "` replaces, as --camera OLD=" + name);
    return false;
  } else if (interface && interface->cameras_used.size() == 1) {
    slot = interface->cameras_used.front();
  }
  camera_bindings[slot] = *source;
  return true;
}

int view_camera(const compiler::ProgramInterface& interface, const CameraBindings& camera_bindings) {
  int slot = interface.cameras_used.size() == 1 ? interface.cameras_used.front() : 0;
  auto bound = camera_bindings.find(slot);
  return bound != camera_bindings.end() ? bound->second : slot;
}

int32_t integer_uniform(double value) {
  return static_cast<int32_t>(std::clamp(std::trunc(value), -2147483648.0, 2147483647.0));
}

std::vector<double> uniform_values(const compiler::UniformInfo& u, const scene::Scene* scene,
                                   const Overrides& overrides) {
  std::vector<double> values = u.default_value;
  if (scene)
    if (const scene::UniformValue* v = scene->find_uniform(u.name);
        v && static_cast<int>(v->values.size()) == u.components)
      values = v->values;
  for (const auto& [name, v] : overrides)
    if (name == u.name && static_cast<int>(v.size()) == u.components) values = v;
  if (static_cast<int>(values.size()) != u.components) values.assign(static_cast<size_t>(u.components), 0.0);
  return values;
}

CameraUniform camera_uniform(const scene::Scene* scene, int slot, const CameraBindings& camera_bindings,
                             double aspect) {
  auto bound = camera_bindings.find(slot);
  int source = bound != camera_bindings.end() ? bound->second : slot;
  scene::Camera fallback;
  const scene::Camera& camera =
      scene && source < static_cast<int>(scene->cameras.size()) ? scene->cameras[size_t(source)] : fallback;
  scene::CameraFrame f = scene::camera_frame(camera, aspect);
  CameraUniform c{};
  set3(c.position, f.position);
  set3(c.lower_left, f.lower_left);
  set3(c.right, f.right);
  set3(c.up, f.up);
  scene::Vec3 r = unit(f.right), u = unit(f.up);
  set3(c.lens_right, {r[0] * f.lens_width / 2, r[1] * f.lens_width / 2, r[2] * f.lens_width / 2});
  set3(c.lens_up, {u[0] * f.lens_height / 2, u[1] * f.lens_height / 2, u[2] * f.lens_height / 2});
  c.lens_size[0] = static_cast<float>(f.lens_width);
  c.lens_size[1] = static_cast<float>(f.lens_height);
  c.focal_distance = static_cast<float>(f.focal_distance);
  scene::Vec3 n =
      unit({f.right[1] * f.up[2] - f.right[2] * f.up[1], f.right[2] * f.up[0] - f.right[0] * f.up[2],
            f.right[0] * f.up[1] - f.right[1] * f.up[0]});
  scene::Vec3 d{f.lower_left[0] - f.position[0], f.lower_left[1] - f.position[1],
                f.lower_left[2] - f.position[2]};
  double image_distance = std::abs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]);
  c.focal_scale = static_cast<float>(f.focal_distance / image_distance);
  return c;
}

std::string depth_problem(const lightfield::LightField& lf) {
  if (lf.content() != lightfield::Content::color) return "is a ray table: it has no depth";
  if (!lf.has_depth()) return "has no depth, but the program reads its depth";
  return "";
}

compiler::SceneSymbols program_symbols(const scene::Scene& scene,
                                       const std::map<int, lightfield::LightField>& supplied) {
  // Supplied light fields are known exactly; the others as lsc and the language server see them
  // (scene/contents.h).
  return scene::symbols(scene, [&supplied,
                                on_disk = scene::light_field_contents()](const scene::LightFieldRef& ref) {
    auto found = supplied.find(ref.id);
    if (found == supplied.end()) return on_disk(ref);
    return found->second.content() == lightfield::Content::ray_table ? compiler::LightFieldContent::RayTable
                                                                     : compiler::LightFieldContent::Color;
  });
}

bool check_scene_uniforms(const scene::Scene& scene, const compiler::ProgramInterface& interface,
                          DiagnosticList& diagnostics, DiagnosticList& warnings) {
  bool ok = true;
  for (const scene::UniformValue& value : scene.uniforms) {
    auto it = std::find_if(interface.uniforms.begin(), interface.uniforms.end(),
                           [&](const compiler::UniformInfo& u) { return u.name == value.name; });
    if (it == interface.uniforms.end()) {
      Diagnostic d;
      d.severity = Severity::Warning;
      d.code = codes::unknown_uniform;
      d.span = value.key_span;
      d.message = "the program has no uniform `" + value.name + "`";
      warnings.add(d);
      continue;
    }
    if (!scene::check_uniform_value(*it, value.values, value.span, diagnostics, value.is_bool)) ok = false;
  }
  return ok;
}

std::string lightfield_name(const scene::Scene* scene, int id) {
  const scene::LightFieldRef* ref = scene && id >= 0 && id < static_cast<int>(scene->lightfields.size())
                                        ? &scene->lightfields[size_t(id)]
                                        : nullptr;
  return ref && !ref->name.empty() ? std::string("`").append(ref->name).append("`")
                                   : std::string("#").append(std::to_string(id));
}

std::optional<lightfield::LightField> load_lightfield(const scene::Scene* scene, int id,
                                                      DiagnosticList& diagnostics) {
  const scene::LightFieldRef* ref = scene && id >= 0 && id < static_cast<int>(scene->lightfields.size())
                                        ? &scene->lightfields[size_t(id)]
                                        : nullptr;
  try {
    if (!ref) {
      // Without a scene (or beyond it), the id samples transparent black, as an unknown run-time
      // id does; `lsc --scene` reports constant ids the scene lacks.
      return lightfield::LightField(lightfield::Geometry{}, lightfield::Content::color,
                                    lightfield::Encoding::rgba8, 1, 1);
    }
    lightfield::LoadOptions options;
    options.format = std::string(scene::to_string(ref->format));
    return lightfield::load(ref->path, options);
  } catch (const lightfield::Error& e) {
    Diagnostic& d = diagnostics.error(codes::lightfield, ref ? ref->path_span : Span{},
                                      "cannot load light field " + lightfield_name(scene, id));
    d.notes.push_back({Span{}, false, e.what()});
    return std::nullopt;
  }
}

}  // namespace lightshop::runtime::bindings
