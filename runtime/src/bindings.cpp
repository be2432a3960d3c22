#include "bindings.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/runtime/error.h"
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

std::optional<std::vector<double>> parse_values(std::string text, bool& is_bool) {
  text = trim(text);
  is_bool = false;
  if (text == "true" || text == "false") {
    is_bool = true;
    return std::vector<double>{text == "true" ? 1.0 : 0.0};
  }
  if (!text.empty() && (text.front() == '[' || text.front() == '(')) {
    char close = text.front() == '[' ? ']' : ')';
    if (text.back() != close) return std::nullopt;
    text = text.substr(1, text.size() - 2);
  }
  for (char& c : text)
    if (c == ',') c = ' ';
  std::vector<double> values;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    double v = 0;
    auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(v)) return std::nullopt;
    values.push_back(v);
    if (values.size() > 16) return std::nullopt;
  }
  if (values.empty()) return std::nullopt;
  return values;
}

std::optional<std::vector<double>> uniform_text(SourceManager& sources,
                                                const compiler::ProgramInterface* interface,
                                                const std::string& name, const std::string& value,
                                                DiagnosticList& diagnostics) {
  std::string text = "--set " + name + "=" + value;
  FileId file = sources.add("<command line>", text);
  Span value_span{file, static_cast<uint32_t>(6 + name.size() + 1), static_cast<uint32_t>(text.size())};
  bool is_bool = false;
  std::optional<std::vector<double>> values = parse_values(value, is_bool);
  if (!values) {
    diagnostics.error(
        codes::set_syntax, value_span,
        "cannot read `" + value + "` as a value (a number, `true`/`false`, or numbers separated by commas)");
    return std::nullopt;
  }
  if (interface) {
    auto it = std::find_if(interface->uniforms.begin(), interface->uniforms.end(),
                           [&](const compiler::UniformInfo& u) { return u.name == name; });
    if (it == interface->uniforms.end()) {
      std::string known;
      for (const auto& u : interface->uniforms) known += (known.empty() ? "" : ", ") + u.name;
      diagnostics.error(
          codes::unknown_uniform, Span{file, 6, static_cast<uint32_t>(6 + name.size())},
          "the program has no uniform `" + name + "`" +
              (known.empty() ? std::string(" (it declares none)") : " (it declares: " + known + ")"));
      return std::nullopt;
    }
    if (static_cast<int>(values->size()) != it->components) {
      Diagnostic& d = diagnostics.error(
          codes::uniform_value, value_span,
          "uniform `" + name + "` is " + it->type + " (" + std::to_string(it->components) +
              (it->components == 1 ? " value" : " values") + "), but " + std::to_string(values->size()) +
              (values->size() == 1 ? " was given" : " were given"));
      d.notes.push_back({it->declared_at, true, "declared here"});
      return std::nullopt;
    }
    if (std::optional<std::string> problem = scene::uniform_value_problem(*it, *values)) {
      Diagnostic& d = diagnostics.error(codes::uniform_value, value_span, *problem);
      d.notes.push_back({it->declared_at, true, "declared here"});
      return std::nullopt;
    }
  }
  return values;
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

bool set_camera_text(SourceManager& sources, scene::Scene& scene, const std::string& name,
                     const std::string& value, DiagnosticList& diagnostics) {
  const size_t dot = name.find('.');
  std::string text = "--set " + name + "=" + value;
  FileId file = sources.add("<command line>", text);
  const uint32_t name_begin = 6, attribute_begin = static_cast<uint32_t>(6 + dot + 1);
  const uint32_t value_begin = static_cast<uint32_t>(6 + name.size() + 1);
  std::string camera_name = name.substr(0, dot), key = name.substr(dot + 1);
  std::optional<int> id = camera_id(scene, camera_name);
  if (!id) {
    diagnostics.error(codes::camera, Span{file, name_begin, static_cast<uint32_t>(name_begin + dot)},
                      "the scene has no camera `" + camera_name + "`" + camera_list(scene));
    return false;
  }
  scene::Camera& camera = scene.cameras[static_cast<size_t>(*id)];
  const scene::CameraAttribute* attribute = scene::find_camera_attribute(key);
  const bool look_at = camera.form == scene::Camera::Form::LookAt;
  if (!attribute || (attribute->form && *attribute->form != camera.form)) {
    std::string known;
    for (const scene::CameraAttribute& a : scene::camera_attributes())
      if (!a.form || *a.form == camera.form) known += (known.empty() ? "" : ", ") + std::string(a.key);
    std::string why = attribute ? "`" + key + "` belongs to the " + (look_at ? "image-plane" : "look-at") +
                                      " form, and camera `" + camera_name + "` uses the " +
                                      (look_at ? "look-at" : "image-plane") + " form"
                                : "cameras have no attribute `" + key + "`";
    diagnostics.error(codes::camera_attribute, Span{file, attribute_begin, value_begin - 1},
                      why + " (it has: " + known + ")");
    return false;
  }
  bool is_bool = false;
  std::optional<std::vector<double>> values = parse_values(value, is_bool);
  std::string problem = !values || is_bool
                            ? "`" + key + "` takes " +
                                  (attribute->components == 1 ? "a number" : "3 numbers, e.g. 0,0,1") +
                                  ", found `" + value + "`"
                            : scene::check_camera_value(*attribute, *values);
  if (problem.empty()) {
    scene::Camera changed = camera;
    scene::set_camera_value(changed, *attribute, *values);
    if (auto geometry = scene::check_camera_geometry(changed))
      problem = geometry->message;
    else
      camera = std::move(changed);
  }
  if (!problem.empty()) {
    diagnostics.error(codes::camera_attribute, Span{file, value_begin, static_cast<uint32_t>(text.size())},
                      problem);
    return false;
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
  if (lf.geometry().parameterization != lightfield::Parameterization::two_plane)
    return "is sphere-plane: depth is read from two-plane light fields only";
  return "";
}

compiler::SceneSymbols program_symbols(const scene::Scene& scene,
                                       const std::map<int, lightfield::LightField>& supplied) {
  // Supplied light fields are known exactly; the others as lsc and the language server see them
  // (scene/contents.h).
  return scene::symbols(scene, [&supplied, on_disk = scene::light_field_contents()](const scene::LightFieldRef& ref) {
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
    if (static_cast<int>(value.values.size()) != it->components) {
      Diagnostic& d = diagnostics.error(
          codes::uniform_value, value.span,
          "uniform `" + value.name + "` is " + it->type + " (" + std::to_string(it->components) +
              (it->components == 1 ? " value" : " values") + "), but the scene gives " +
              std::to_string(value.values.size()));
      d.notes.push_back({it->declared_at, true, "declared here"});
      ok = false;
    } else if (std::optional<std::string> problem = scene::uniform_value_problem(*it, value.values)) {
      Diagnostic& d = diagnostics.error(codes::uniform_value, value.span, *problem);
      d.notes.push_back({it->declared_at, true, "declared here"});
      ok = false;
    }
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
