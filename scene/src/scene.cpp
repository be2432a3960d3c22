#include "lightshop/scene/scene.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "codes.h"
#include "lightshop/compiler/vocabulary.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/toml_bounds.h"
#include "lightshop/scene/animation.h"
#include "lightshop/scene/camera_attributes.h"
#include "vector_math.h"

namespace lightshop::scene {
namespace {

using namespace detail;

// A scene with more objects than this is a mistake, not a scene; the limit is checked before any
// per-object memory is spent. (A shader could not bind that many textures anyway.)
constexpr size_t kMaxUniformElements = 16;  // an LtMat4

constexpr double kPi = 3.14159265358979323846;

std::string closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  return compiler::closest_match(word, std::vector<std::string>(candidates.begin(), candidates.end()));
}
std::string did_you_mean(const std::string& best) {
  return best.empty() ? std::string() : "; did you mean `" + best + "`?";
}

bool is_identifier(std::string_view s) {
  if (s.empty() || s.size() > 256) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

// Reads one scene file; every helper reports into `diagnostics` and returns whether it succeeded.
class Parser {
 public:
  Parser(const SourceFile& source, FileId file, DiagnosticList& diagnostics)
      : source_(source), file_(file), diagnostics_(diagnostics) {}

  Span span(const toml::source_region& region) const {
    Span s{file_, 0, 0};
    if (region.begin.line == 0) return s;
    s.begin = source_.offset(region.begin.line, region.begin.column);
    s.end = region.end.line == 0 ? s.begin : source_.offset(region.end.line, region.end.column);
    if (s.end < s.begin) s.end = s.begin;
    // A region that ends at the start of a line (a multi-line table) is shown on its first line.
    if (s.end == s.begin) {
      uint32_t line_end = s.begin;
      const std::string& text = source_.text();
      while (line_end < text.size() && text[line_end] != '\n' && text[line_end] != '\r') ++line_end;
      s.end = std::min<uint32_t>(line_end, s.begin + 1);
    }
    return s;
  }

  void error(std::string_view code, Span at, std::string message) {
    diagnostics_.error(code, at, std::move(message));
  }

  // Header span of an array-of-tables element: toml++ records the `[[name]]` line as the table's
  // region begin.
  Span header_span(const toml::table& table) const {
    Span s = span(table.source());
    const std::string& text = source_.text();
    uint32_t end = s.begin;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    s.end = std::max(s.begin, end);
    return s;
  }

  bool check_keys(const toml::table& table, std::string_view where,
                  const std::vector<std::string_view>& allowed) {
    bool ok = true;
    for (auto&& [key, node] : table) {
      (void)node;
      if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
      std::string best = closest(key.str(), allowed);
      Span at = span(key.source());
      Diagnostic& d = diagnostics_.error(
          codes::kUnknownKey, at,
          "unknown key `" + std::string(key.str()) + "` in " + std::string(where) + did_you_mean(best));
      if (!best.empty()) d.fixes.push_back(DiagnosticFix{at, best});
      ok = false;
    }
    return ok;
  }

  std::optional<double> number(const toml::node& node, std::string_view key) {
    if (node.is_integer()) return static_cast<double>(*node.value<int64_t>());
    if (node.is_floating_point()) {
      double v = *node.value<double>();
      if (!std::isfinite(v)) {
        error(codes::kWrongType, span(node.source()), "`" + std::string(key) + "` must be a finite number");
        return std::nullopt;
      }
      return v;
    }
    error(codes::kWrongType, span(node.source()),
          "`" + std::string(key) + "` must be a number, found " + std::string(type_name(node)));
    return std::nullopt;
  }

  template <size_t N>
  std::optional<std::array<double, N>> vector(const toml::node& node, std::string_view key) {
    const toml::array* array = node.as_array();
    if (!array || array->size() != N) {
      std::string found =
          array ? "an array of " + std::to_string(array->size()) : std::string(type_name(node));
      error(
          codes::kWrongType, span(node.source()),
          "`" + std::string(key) + "` must be an array of " + std::to_string(N) + " numbers, found " + found);
      return std::nullopt;
    }
    std::array<double, N> result{};
    for (size_t i = 0; i < N; ++i) {
      std::optional<double> v = number(*array->get(i), key);
      if (!v) return std::nullopt;
      result[i] = *v;
    }
    return result;
  }

  std::optional<std::string> string(const toml::node& node, std::string_view key) {
    if (const auto* s = node.as_string()) return s->get();
    error(codes::kWrongType, span(node.source()),
          "`" + std::string(key) + "` must be a string, found " + std::string(type_name(node)));
    return std::nullopt;
  }

  // `name`: an identifier, because shaders use it as one.
  bool read_name(const toml::table& table, std::string& name, Span& name_span) {
    const toml::node* node = table.get("name");
    if (!node) return true;
    std::optional<std::string> s = string(*node, "name");
    if (!s) return false;
    name_span = span(node->source());
    if (std::string problem = object_name_problem(*s); !problem.empty()) {
      error(codes::kInvalidName, name_span, problem);
      return false;
    }
    name = *s;
    return true;
  }

  bool camera(const toml::table& table, Camera& camera) {
    // The keys, their forms and their ranges come from camera_attributes(), which `--set
    // CAMERA.ATTRIBUTE=VALUE` and the live window use too.
    std::vector<std::string_view> keys = camera_attribute_keys();
    keys.insert(keys.begin(), "name");
    bool ok = check_keys(table, "[[camera]]", keys);
    camera.declared_at = header_span(table);
    camera.name_span = camera.declared_at;
    ok = read_name(table, camera.name, camera.name_span) && ok;

    const toml::node* first_image_plane = nullptr;
    const toml::node* first_look_at = nullptr;
    std::string_view image_plane_key, look_at_key;
    for (auto&& [key, node] : table) {
      const CameraAttribute* a = find_camera_attribute(key.str());
      if (!a || !a->form) continue;
      if (!first_image_plane && *a->form == Camera::Form::ImagePlane) {
        first_image_plane = &node;
        image_plane_key = a->key;
      }
      if (!first_look_at && *a->form == Camera::Form::LookAt) {
        first_look_at = &node;
        look_at_key = a->key;
      }
    }
    if (first_image_plane && first_look_at) {
      Diagnostic& d =
          diagnostics_.error(codes::kInvalidCamera, span(first_look_at->source()),
                             "camera mixes the look-at form (`" + std::string(look_at_key) +
                                 "`) with the image-plane form (`" + std::string(image_plane_key) + "`)");
      d.notes.push_back({span(first_image_plane->source()), true, "image-plane key here"});
      return false;
    }
    camera.form = first_look_at ? Camera::Form::LookAt : Camera::Form::ImagePlane;

    for (const CameraAttribute& a : camera_attributes()) {
      const toml::node* n = table.get(a.key);
      if (!n) continue;
      std::vector<double> values;
      if (a.components == 3) {
        auto v = vector<3>(*n, a.key);
        if (!v) {
          ok = false;
          continue;
        }
        values.assign(v->begin(), v->end());
      } else {
        std::optional<double> v = number(*n, a.key);
        if (!v) {
          ok = false;
          continue;
        }
        values.push_back(*v);
      }
      if (std::string problem = check_camera_value(a, values); !problem.empty()) {
        error(codes::kInvalidCamera, span(n->source()), problem);
        ok = false;
        continue;
      }
      set_camera_value(camera, a, values);
    }
    if (!ok) return false;
    if (std::optional<CameraProblem> problem = check_camera_geometry(camera)) {
      const toml::node* blamed = problem->key.empty() ? nullptr : table.get(problem->key);
      error(codes::kInvalidCamera, blamed ? span(blamed->source()) : camera.declared_at, problem->message);
      return false;
    }
    return ok;
  }

  std::optional<Mat4> transform(const toml::table& table, std::optional<LightFieldRef::Parts>& parts) {
    const toml::node* matrix = table.get("transform");
    const toml::node* translate = table.get("translate");
    const toml::node* rotate = table.get("rotate");
    const toml::node* scale = table.get("scale");
    if (matrix && (translate || rotate || scale)) {
      const toml::node* other = translate ? translate : rotate ? rotate : scale;
      error(codes::kInvalidTransform, span(other->source()),
            "give either `transform` or `translate`/`rotate`/`scale`, not both");
      return std::nullopt;
    }
    if (matrix) {
      auto m = vector<16>(*matrix, "transform");
      if (!m) return std::nullopt;
      if (!inverse(*m)) {
        error(codes::kInvalidTransform, span(matrix->source()),
              "`transform` is singular (it has no inverse)");
        return std::nullopt;
      }
      parts.reset();
      return *m;
    }
    Mat4 s = identity(), r = identity(), t = identity();
    if (scale) {
      Vec3 k;
      if (scale->is_number()) {
        std::optional<double> v = number(*scale, "scale");
        if (!v) return std::nullopt;
        k = {*v, *v, *v};
      } else {
        auto v = vector<3>(*scale, "scale");
        if (!v) return std::nullopt;
        k = *v;
      }
      if (k[0] == 0.0 || k[1] == 0.0 || k[2] == 0.0) {
        error(codes::kInvalidTransform, span(scale->source()),
              "`scale` must not be zero (the transform would be singular)");
        return std::nullopt;
      }
      s[0] = k[0];
      s[5] = k[1];
      s[10] = k[2];
    }
    if (rotate) {
      const toml::array* a = rotate->as_array();
      if (a && a->size() == 4) {
        auto v = vector<4>(*rotate, "rotate");
        if (!v) return std::nullopt;
        Vec3 axis{(*v)[1], (*v)[2], (*v)[3]};
        if (length(axis) == 0.0) {
          error(codes::kInvalidTransform, span(rotate->source()), "`rotate` axis must not be zero");
          return std::nullopt;
        }
        r = *rotation(*v);
      } else {
        if (a && a->size() != 3) {
          error(codes::kWrongType, span(rotate->source()),
                "`rotate` must be [x, y, z] Euler angles or [angle, axis_x, axis_y, axis_z], in degrees; "
                "found an array of " +
                    std::to_string(a->size()));
          return std::nullopt;
        }
        auto v = vector<3>(*rotate, "rotate");
        if (!v) return std::nullopt;
        r = *rotation(*v);
      }
    }
    if (translate) {
      auto v = vector<3>(*translate, "translate");
      if (!v) return std::nullopt;
      t[3] = (*v)[0];
      t[7] = (*v)[1];
      t[11] = (*v)[2];
    }
    parts = LightFieldRef::Parts{t, r, s};
    return multiply(t, multiply(r, s));
  }

  template <typename E>
  bool choice(const toml::table& table, std::string_view key,
              const std::vector<std::pair<std::string_view, E>>& options, E& out) {
    const toml::node* node = table.get(key);
    if (!node) return true;
    std::optional<std::string> s = string(*node, key);
    if (!s) return false;
    std::vector<std::string_view> names;
    std::string list;
    for (const auto& [name, value] : options) {
      if (name == *s) {
        out = value;
        return true;
      }
      names.push_back(name);
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    std::string best = closest(*s, names);
    Span at = span(node->source());
    Diagnostic& d = diagnostics_.error(codes::kUnknownValue, at,
                                       "unknown " + std::string(key) + " \"" + *s +
                                           "\" (expected one of: " + list + ")" + did_you_mean(best));
    if (!best.empty()) d.fixes.push_back(DiagnosticFix{at, "\"" + best + "\""});
    return false;
  }

  bool lightfield(const toml::table& table, const std::filesystem::path& folder, LightFieldRef& lf) {
    // The keys a light field has besides its attributes (the modeling API's, which the C API and the
    // Python package set by the same names).
    static const std::vector<std::string_view> kKeys = [] {
      std::vector<std::string_view> keys = {"name", "path", "format"};
      for (std::string_view a : lightfield_attribute_names()) keys.push_back(a);
      return keys;
    }();
    bool ok = check_keys(table, "[[lightfield]]", kKeys);
    lf.declared_at = header_span(table);
    lf.name_span = lf.declared_at;
    ok = read_name(table, lf.name, lf.name_span) && ok;
    if (const toml::node* p = table.get("path")) {
      std::optional<std::string> s = string(*p, "path");
      lf.path_span = span(p->source());
      if (s && s->empty()) {
        error(codes::kMissingKey, lf.path_span, "`path` must not be empty");
        ok = false;
      } else if (s && input::has_nul(*s)) {
        // The operating system would see the name only up to the NUL.
        error(codes::kWrongType, lf.path_span, "`path` must not contain a NUL character");
        ok = false;
      } else if (s) {
        lf.path_text = *s;
        std::filesystem::path path(*s);
        lf.path = path.is_absolute() ? path : (folder / path).lexically_normal();
      } else {
        ok = false;
      }
    } else {
      error(codes::kMissingKey, lf.declared_at,
            "light field" + (lf.name.empty() ? std::string() : " `" + lf.name + "`") +
                " has no `path` (a folder with lightfield.toml, a .lsf file, or a folder to import)");
      ok = false;
    }
    ok = choice<ImportFormat>(table, "format",
                              {{"stanford", ImportFormat::Stanford},
                               {"hci", ImportFormat::Hci},
                               {"quilt", ImportFormat::Quilt},
                               {"grid", ImportFormat::Grid}},
                              lf.format) &&
         ok;
    ok = choice<Sampling>(table, "sampling", modes::options<Sampling>(), lf.sampling) && ok;
    ok = choice<Wrap>(table, "wrap", modes::options<Wrap>(), lf.wrap) && ok;
    if (std::optional<Mat4> m = transform(table, lf.parts))
      lf.transform = *m;
    else
      ok = false;
    return ok;
  }

  bool uniform(const toml::key& key, const toml::node& node, UniformValue& u) {
    u.name = std::string(key.str());
    u.key_span = span(key.source());
    u.span = span(node.source());
    if (!is_identifier(u.name)) {
      error(codes::kInvalidName, u.key_span, "uniform name `" + u.name + "` is not an identifier");
      return false;
    }
    if (node.is_boolean()) {
      u.is_bool = true;
      u.values = {*node.value<bool>() ? 1.0 : 0.0};
      return true;
    }
    if (node.is_number()) {
      u.all_integers = node.is_integer();
      std::optional<double> v = number(node, u.name);
      if (!v) return false;
      u.values = {*v};
      return true;
    }
    if (const toml::array* a = node.as_array()) {
      if (a->empty() || a->size() > kMaxUniformElements) {
        error(codes::kInvalidUniformValue, u.span,
              "uniform `" + u.name + "` must have 1 to 16 elements, found " + std::to_string(a->size()));
        return false;
      }
      u.all_integers = true;
      for (const toml::node& element : *a) {
        if (!element.is_number()) {
          error(
              codes::kInvalidUniformValue, span(element.source()),
              "uniform `" + u.name + "` elements must be numbers, found " + std::string(type_name(element)));
          return false;
        }
        u.all_integers = u.all_integers && element.is_integer();
        std::optional<double> v = number(element, u.name);
        if (!v) return false;
        u.values.push_back(*v);
      }
      return true;
    }
    error(codes::kInvalidUniformValue, u.span,
          "uniform `" + u.name + "` must be a number, a boolean or an array of numbers, found " +
              std::string(type_name(node)));
    return false;
  }

  // Numbers as written, NaN and infinities included (check_track says what is wrong with them, with
  // the track's codes); nullopt for anything but a number or an array of numbers.
  std::optional<std::vector<double>> raw_numbers(const toml::node& node) {
    std::vector<double> values;
    auto one = [&](const toml::node& n) {
      if (n.is_integer())
        values.push_back(static_cast<double>(*n.value<int64_t>()));
      else if (n.is_floating_point())
        values.push_back(*n.value<double>());
      else
        return false;
      return true;
    };
    if (const toml::array* a = node.as_array()) {
      if (a->size() > 16) return std::nullopt;  // no attribute has more
      for (const toml::node& e : *a)
        if (!one(e)) return std::nullopt;
      return values;
    }
    if (!one(node)) return std::nullopt;
    return values;
  }

  // A `[[track]]` table as a TrackSpec, for check_track (animation.cpp) to judge.
  bool track(const toml::table& table, Scene& scene) {
    static const std::vector<std::string_view> kKeys = {
        "camera", "lightfield", "uniform",  "attribute", "path",  "interpolation", "keys",
        "start",  "duration",   "center",   "axis",      "turns", "radius",        "width",
        "height", "rows",       "distance", "from",      "to"};
    if (!check_keys(table, "[[track]]", kKeys)) return false;
    TrackSpec spec;
    spec.declared_at = header_span(table);
    spec.target_span = spec.declared_at;
    bool ok = true;
    for (std::string_view target : {"camera", "lightfield", "uniform"}) {
      const toml::node* n = table.get(target);
      if (!n) continue;
      std::optional<std::string> name;
      if (target == "camera" && n->is_integer())
        name = std::to_string(*n->value<int64_t>());
      else
        name = string(*n, target);
      if (!name) {
        ok = false;
        continue;
      }
      if (spec.camera || spec.lightfield || spec.uniform) {
        error(codes::kUnknownTrackTarget, span(n->source()),
              "a track drives one thing: give one of `camera`, `lightfield` and `uniform`");
        return false;
      }
      spec.target_span = span(n->source());
      (target == "camera" ? spec.camera : target == "lightfield" ? spec.lightfield : spec.uniform) = *name;
    }
    auto text = [&](std::string_view key, std::string& out, Span& at) {
      const toml::node* n = table.get(key);
      if (!n) return;
      at = span(n->source());
      if (std::optional<std::string> s = string(*n, key))
        out = *s;
      else
        ok = false;
    };
    text("attribute", spec.attribute, spec.attribute_span);
    text("path", spec.path, spec.path_span);
    text("interpolation", spec.interpolation, spec.interpolation_span);
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      if (name == "camera" || name == "lightfield" || name == "uniform" || name == "attribute" ||
          name == "path" || name == "interpolation" || name == "keys")
        continue;
      std::optional<std::vector<double>> values = raw_numbers(node);
      if (!values) {
        error(
            codes::kInvalidPath, span(node.source()),
            "`" + name + "` must be a number or an array of numbers, found " + std::string(type_name(node)));
        ok = false;
        continue;
      }
      spec.parameters[name] = {std::move(*values), span(node.source())};
    }
    if (const toml::node* keys = table.get("keys")) {
      const toml::array* array = keys->as_array();
      if (!array) {
        error(codes::kInvalidKeyValue, span(keys->source()),
              "`keys` must be an array of keyframes such as `[{time = 0, value = 1.0}, {time = 2, value = "
              "3.0}]`, "
              "found " +
                  std::string(type_name(*keys)));
        return false;
      }
      // The limit before any keyframe is read.
      if (auto problem = keyframe_count_problem(array->size(), span(keys->source()))) {
        error(problem->code, problem->at, problem->message);
        return false;
      }
      spec.keys.reserve(array->size());
      for (const toml::node& k : *array) {
        const toml::table* key = k.as_table();
        if (!key) {
          error(codes::kInvalidKeyValue, span(k.source()),
                "a keyframe must be a table `{time = T, value = V}`, found " + std::string(type_name(k)));
          ok = false;
          continue;
        }
        if (!check_keys(*key, "a keyframe", {"time", "value"})) {
          ok = false;
          continue;
        }
        TrackSpec::Key out;
        out.span = span(k.source());
        const toml::node* time = key->get("time");
        const toml::node* value = key->get("value");
        if (!time || !value) {
          error(
              !time ? codes::kInvalidKeyTime : codes::kInvalidKeyValue, out.span,
              std::string("a keyframe needs `") + (!time ? "time" : "value") + "`: `{time = T, value = V}`");
          ok = false;
          continue;
        }
        out.time_span = span(time->source());
        out.value_span = span(value->source());
        if (!time->is_number()) {
          error(codes::kInvalidKeyTime, out.time_span,
                "a keyframe's `time` must be a number of seconds, found " + std::string(type_name(*time)));
          ok = false;
          continue;
        }
        out.time = time->is_integer() ? static_cast<double>(*time->value<int64_t>()) : *time->value<double>();
        std::optional<std::vector<double>> v = raw_numbers(*value);
        if (!v) {
          error(
              codes::kInvalidKeyValue, out.value_span,
              "a keyframe's `value` must be a number or an array of 1 to 16 numbers, found " +
                  std::string(value->is_array() ? "an array of " + std::to_string(value->as_array()->size()) +
                                                      " that is not that"
                                                : std::string(type_name(*value))));
          ok = false;
          continue;
        }
        out.value = std::move(*v);
        spec.keys.push_back(std::move(out));
      }
    }
    if (!ok) return false;
    if (std::optional<TrackProblem> problem = add_track(scene, spec)) {
      error(problem->code, problem->at, problem->message);
      return false;
    }
    return true;
  }

 private:
  const SourceFile& source_;
  FileId file_;
  DiagnosticList& diagnostics_;
};

}  // namespace

Mat4 identity() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[i * 4 + k] * b[k * 4 + j];
      r[i * 4 + j] = sum;
    }
  return r;
}

std::optional<Mat4> inverse(const Mat4& m) {
  // Gauss–Jordan with partial pivoting: exact enough for scene transforms, and it says "singular".
  std::array<double, 32> a{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[i * 8 + j] = m[i * 4 + j];
      a[i * 8 + 4 + j] = i == j ? 1.0 : 0.0;
    }
  double scale = 0.0;
  for (double v : m) scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return std::nullopt;
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r * 8 + c]) > std::abs(a[pivot * 8 + c])) pivot = r;
    if (std::abs(a[pivot * 8 + c]) < 1e-12 * scale) return std::nullopt;
    if (pivot != c)
      for (int j = 0; j < 8; ++j) std::swap(a[c * 8 + j], a[pivot * 8 + j]);
    double inv = 1.0 / a[c * 8 + c];
    for (int j = 0; j < 8; ++j) a[c * 8 + j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      double f = a[r * 8 + c];
      if (f == 0.0) continue;
      for (int j = 0; j < 8; ++j) a[r * 8 + j] -= f * a[c * 8 + j];
    }
  }
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i * 4 + j] = a[i * 8 + 4 + j];
  return r;
}

Vec3 transform_point(const Mat4& m, const Vec3& p) {
  Vec3 r;
  for (int i = 0; i < 3; ++i)
    r[i] = m[i * 4] * p[0] + m[i * 4 + 1] * p[1] + m[i * 4 + 2] * p[2] + m[i * 4 + 3];
  double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
  if (w != 1.0 && w != 0.0) r = mul(r, 1.0 / w);
  return r;
}

Vec3 transform_direction(const Mat4& m, const Vec3& d) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = m[i * 4] * d[0] + m[i * 4 + 1] * d[1] + m[i * 4 + 2] * d[2];
  return r;
}

CameraFrame camera_frame(const Camera& camera, double aspect) {
  CameraFrame f;
  if (camera.form == Camera::Form::ImagePlane) {
    static_cast<ImagePlaneGeometry&>(f) = camera;
    Vec3 normal = normalize(cross(camera.right, camera.up));
    double image_distance = std::abs(dot(sub(camera.lower_left, camera.position), normal));
    f.focal_distance = camera.focal_distance.value_or(image_distance);
    return f;
  }
  // Look-at: the image plane one unit in front of the eye, the vertical extent from the fov and
  // the horizontal one from the output's aspect ratio (docs/scene-format.md).
  Vec3 forward = normalize(sub(camera.target, camera.eye));
  Vec3 r = normalize(cross(forward, camera.up_direction));
  Vec3 u = cross(r, forward);
  double height = 2.0 * std::tan(camera.fov_degrees * kPi / 360.0);
  double width = height * (aspect > 0.0 ? aspect : 1.0);
  f.position = camera.eye;
  f.right = mul(r, width);
  f.up = mul(u, height);
  f.lower_left = sub(sub(add(camera.eye, forward), mul(f.right, 0.5)), mul(f.up, 0.5));
  f.lens_width = camera.aperture;
  f.lens_height = camera.aperture;
  f.focal_distance = camera.focus_distance.value_or(length(sub(camera.target, camera.eye)));
  return f;
}

std::string_view to_string(ImportFormat format) {
  switch (format) {
    case ImportFormat::Stanford:
      return "stanford";
    case ImportFormat::Hci:
      return "hci";
    case ImportFormat::Quilt:
      return "quilt";
    case ImportFormat::Grid:
      return "grid";
    default:
      return "";
  }
}

const Camera* Scene::find_camera(std::string_view name) const {
  for (const Camera& c : cameras)
    if (!c.name.empty() && c.name == name) return &c;
  return nullptr;
}
const LightFieldRef* Scene::find_lightfield(std::string_view name) const {
  for (const LightFieldRef& l : lightfields)
    if (!l.name.empty() && l.name == name) return &l;
  return nullptr;
}
const UniformValue* Scene::find_uniform(std::string_view name) const {
  for (const UniformValue& u : uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

std::optional<Scene> parse_scene(const SourceManager& sources, FileId file, const std::filesystem::path& path,
                                 DiagnosticList& diagnostics) {
  const SourceFile& source = sources.file(file);
  Parser parser(source, file, diagnostics);
  size_t errors_before = diagnostics.error_count();

  if (auto deep = input::check_toml_depth(source.text())) {
    toml::source_position at{static_cast<toml::source_index>(deep->line),
                             static_cast<toml::source_index>(deep->column)};
    parser.error(codes::kLimit, parser.span(toml::source_region{at, at, nullptr}), deep->message);
    return std::nullopt;
  }
  toml::table root;
  try {
    root = toml::parse(std::string_view(source.text()), std::string_view(source.path()));
  } catch (const toml::parse_error& e) {
    Span at = parser.span(e.source());
    parser.error(codes::kInvalidToml, at, "invalid TOML: " + std::string(e.description()));
    return std::nullopt;
  }

  Scene scene;
  scene.file = file;
  scene.folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");

  parser.check_keys(root, "the scene", {"camera", "lightfield", "uniforms", "track", "include_dirs"});

  auto tables = [&](std::string_view key, size_t limit) -> const toml::array* {
    const toml::node* node = root.get(key);
    if (!node) return nullptr;
    const toml::array* array = node->as_array();
    if (!array || !array->is_array_of_tables()) {
      parser.error(
          codes::kWrongType, parser.span(node->source()),
          "`" + std::string(key) + "` must be an array of tables (write `[[" + std::string(key) + "]]`)");
      return nullptr;
    }
    if (array->size() > limit) {
      parser.error(codes::kLimit, parser.span(node->source()),
                   "too many `[[" + std::string(key) + "]]` entries: " + std::to_string(array->size()) +
                       " (the limit is " + std::to_string(limit) + ")");
      return nullptr;
    }
    return array;
  };

  // Names share one namespace: shaders use camera and light-field names alike as LtInt constants.
  std::vector<std::pair<std::string, Span>> names;
  auto claim = [&](const std::string& name, Span at) {
    if (name.empty()) return;
    for (const auto& [other, other_at] : names)
      if (other == name) {
        Diagnostic& d = diagnostics.error(codes::kDuplicateName, at, "duplicate scene name `" + name + "`");
        d.notes.push_back({other_at, true, "first used here"});
        return;
      }
    names.emplace_back(name, at);
  };

  if (const toml::array* cameras = tables("camera", kMaxCameras)) {
    scene.cameras.reserve(cameras->size());
    for (const toml::node& node : *cameras) {
      Camera camera;
      camera.id = static_cast<int>(scene.cameras.size());
      parser.camera(*node.as_table(), camera);
      claim(camera.name, camera.name_span);
      scene.cameras.push_back(std::move(camera));
    }
  }
  if (const toml::array* lightfields = tables("lightfield", kMaxLightFields)) {
    scene.lightfields.reserve(lightfields->size());
    for (const toml::node& node : *lightfields) {
      LightFieldRef lf;
      lf.id = static_cast<int>(scene.lightfields.size());
      parser.lightfield(*node.as_table(), scene.folder, lf);
      claim(lf.name, lf.name_span);
      scene.lightfields.push_back(std::move(lf));
    }
  }
  if (const toml::node* node = root.get("uniforms")) {
    if (const toml::table* table = node->as_table()) {
      for (auto&& [key, value] : *table) {
        UniformValue u;
        if (parser.uniform(key, value, u)) scene.uniforms.push_back(std::move(u));
      }
    } else {
      parser.error(codes::kWrongType, parser.span(node->source()),
                   "`uniforms` must be a table (write `[uniforms]`)");
    }
  }

  // Folders the program's imports are looked for in (docs/language.md, "Imports").
  if (const toml::node* node = root.get("include_dirs")) {
    const toml::array* dirs = node->as_array();
    bool strings = dirs != nullptr;
    if (dirs)
      for (const toml::node& d : *dirs) strings = strings && d.is_string() && !d.as_string()->get().empty();
    if (!strings) {
      parser.error(codes::kWrongType, parser.span(node->source()),
                   "`include_dirs` must be an array of folder names (`include_dirs = [\"lib\"]`)");
    } else if (dirs->size() > kMaxIncludeDirs) {
      parser.error(codes::kLimit, parser.span(node->source()),
                   "too many `include_dirs`: " + std::to_string(dirs->size()) + " (the limit is " +
                       std::to_string(kMaxIncludeDirs) + ")");
    } else {
      for (const toml::node& d : *dirs) scene.include_dirs.push_back(scene.folder / d.as_string()->get());
    }
  }

  // Tracks last: they name the cameras, light fields and uniforms above, and only when those read
  // without errors (a track of a broken camera would only repeat its error).
  if (diagnostics.error_count() == errors_before)
    if (const toml::array* tracks = tables("track", kMaxTracks)) {
      scene.tracks.reserve(tracks->size());
      for (const toml::node& node : *tracks) parser.track(*node.as_table(), scene);
    }

  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return scene;
}

std::optional<Scene> load_scene(const std::filesystem::path& path, SourceManager& sources,
                                DiagnosticList& diagnostics) {
  // A scene file is a few kilobytes: anything but a regular file of at most 16 MiB is refused
  // before it is read (a FIFO, /dev/zero, a symlink loop).
  input::ReadResult read = input::read_regular_file(path, kMaxSceneBytes);
  FileId id = sources.add(path.string(), read ? std::move(read.text) : std::string());
  if (!read) {
    diagnostics.error(codes::kUnreadable, Span{id, 0, 0}, "cannot read the scene file: " + read.message);
    return std::nullopt;
  }
  return parse_scene(sources, id, path, diagnostics);
}

std::optional<std::string> uniform_value_problem(const compiler::UniformInfo& u,
                                                 const std::vector<double>& values, bool given_as_bool) {
  if (static_cast<int>(values.size()) != u.components)
    return "uniform `" + u.name + "` is " + u.type + " (" + std::to_string(u.components) +
           (u.components == 1 ? " value" : " values") + "), but " + std::to_string(values.size()) +
           (values.size() == 1 ? " was given" : " were given");
  auto text = [](double v) {
    // 15 significant digits print what a user typed (2.7, 2147483648); std::to_chars for
    // floating point is missing from the WebAssembly build's C++ library.
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.15g", v);
    return std::string(buffer);
  };
  if (u.is_bool) {
    for (double v : values)
      if (v != 0.0 && v != 1.0)
        return "uniform `" + u.name + "` is " + u.type + ": true or false (or 1 or 0), but " + text(v) +
               " was given";
    return std::nullopt;
  }
  if (given_as_bool) return "uniform `" + u.name + "` is " + u.type + ", a number, but a boolean was given";
  for (double v : values) {
    if (!std::isfinite(v))
      return "uniform `" + u.name + "` is " + u.type + ", but " + text(v) + " is not a finite number";
    if (u.is_integer) {
      if (v != std::trunc(v))
        return "uniform `" + u.name + "` is " + u.type + ", but " + text(v) + " is not an integer";
      if (v < -2147483648.0 || v > 2147483647.0)
        return "uniform `" + u.name + "` is " + u.type + ", but " + text(v) +
               " is outside its range (-2147483648 to 2147483647)";
    } else if (std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
      return "uniform `" + u.name + "` is " + u.type + ", but " + text(v) +
             " is outside a 32-bit float's range (it would be infinite)";
    }
  }
  return std::nullopt;
}

bool check_uniform_value(const compiler::UniformInfo& u, const std::vector<double>& values, Span at,
                         DiagnosticList& diagnostics, bool given_as_bool) {
  std::optional<std::string> problem = uniform_value_problem(u, values, given_as_bool);
  if (!problem) return true;
  Diagnostic& d = diagnostics.error(value_codes::uniform_value, at, *problem);
  d.notes.push_back({u.declared_at, true, "declared here"});
  return false;
}

std::string unknown_uniform_message(const compiler::ProgramInterface& interface, const std::string& name) {
  std::string known;
  for (const auto& u : interface.uniforms) known += (known.empty() ? "" : ", ") + u.name;
  return "the program has no uniform `" + name + "`" +
         (known.empty() ? std::string(" (it declares none)") : " (it declares: " + known + ")");
}

std::string object_name_problem(std::string_view name) {
  if (!is_identifier(name))
    return "`name` must be an identifier (letters, digits and `_`, not starting with a digit), found \"" +
           std::string(name) + "\"";
  // Shaders use the name as a variable: the compiler's rule for user names decides.
  if (std::string problem = compiler::user_name_problem(std::string(name)); !problem.empty())
    return "`name` cannot be used: " + problem;
  return "";
}

std::optional<std::string> camera_key_problem(const Camera& camera, std::string_view key) {
  const CameraAttribute* attribute = find_camera_attribute(key);
  if (attribute && (!attribute->form || *attribute->form == camera.form)) return std::nullopt;
  const bool look_at = camera.form == Camera::Form::LookAt;
  std::string known;
  for (const CameraAttribute& a : camera_attributes())
    if (!a.form || *a.form == camera.form) known += (known.empty() ? "" : ", ") + std::string(a.key);
  const std::string label = camera.name.empty() ? std::to_string(camera.id) : camera.name;
  std::string why = attribute ? "`" + std::string(key) + "` belongs to the " +
                                    (look_at ? "image-plane" : "look-at") + " form, and camera `" + label +
                                    "` uses the " + (look_at ? "look-at" : "image-plane") + " form"
                              : "cameras have no attribute `" + std::string(key) + "`";
  return why + " (it has: " + known + ")";
}

std::optional<CameraChangeProblem> change_camera(Camera& camera, std::string_view key,
                                                 std::span<const double> values) {
  if (std::optional<std::string> problem = camera_key_problem(camera, key))
    return CameraChangeProblem{true, *problem};
  const CameraAttribute& attribute = *find_camera_attribute(key);
  std::string problem = check_camera_value(attribute, values);
  if (problem.empty()) {
    Camera changed = camera;
    set_camera_value(changed, attribute, values);
    if (auto geometry = check_camera_geometry(changed))
      problem = geometry->message;
    else
      camera = std::move(changed);
  }
  if (!problem.empty()) return CameraChangeProblem{false, problem};
  return std::nullopt;
}

compiler::SceneSymbols symbols(const Scene& scene, const ContentProbe& content) {
  compiler::SceneSymbols result;
  result.camera_count = static_cast<int>(scene.cameras.size());
  result.lightfield_count = static_cast<int>(scene.lightfields.size());
  for (const Camera& c : scene.cameras) {
    if (c.name.empty()) continue;
    compiler::SceneObject o;
    o.name = c.name;
    o.kind = compiler::SceneObjectKind::Camera;
    o.id = c.id;
    o.declared_at = c.name_span;
    result.objects.push_back(std::move(o));
  }
  for (const LightFieldRef& l : scene.lightfields) {
    compiler::LightFieldContent kind = content ? content(l) : compiler::LightFieldContent::Unknown;
    if (l.name.empty()) continue;
    compiler::SceneObject o;
    o.name = l.name;
    o.kind = compiler::SceneObjectKind::LightField;
    o.id = l.id;
    o.content = kind;
    o.declared_at = l.name_span;
    result.objects.push_back(std::move(o));
  }
  return result;
}

}  // namespace lightshop::scene
