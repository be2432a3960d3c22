// Tracks and camera paths (docs/scene-format.md, "Animation"): the one check of a track, whoever
// gives it (a scene file, a host), and the one evaluation of a scene at a time, whoever draws it
// (`lsrender --frames`, the live window, the Python package).
#include "lightshop/scene/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "codes.h"
#include "lightshop/compiler/vocabulary.h"
#include "lightshop/scene/camera_attributes.h"
#include "vector_math.h"

namespace lightshop::scene {
namespace {

using namespace detail;

constexpr double kPi = 3.14159265358979323846;

std::string number_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string list(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::string_view n : names) text += (text.empty() ? "" : ", ") + std::string(n);
  return text;
}

// The parameters each path takes; `start` and `duration` belong to all of them.
const std::vector<std::pair<std::string_view, std::vector<std::string_view>>>& path_parameters() {
  static const std::vector<std::pair<std::string_view, std::vector<std::string_view>>> table = {
      {"orbit", {"start", "duration", "center", "axis", "turns"}},
      {"circle", {"start", "duration", "radius", "turns"}},
      {"lawnmower", {"start", "duration", "width", "height", "rows"}},
      {"dolly", {"start", "duration", "distance"}},
      {"focus_pull", {"start", "duration", "from", "to"}},
  };
  return table;
}

// The camera attributes a track writes, for the rule "one track per attribute" and for `--set`
// pinning one.
std::vector<std::string_view> driven(const Track& track, Camera::Form form) {
  if (track.path == Track::Path::Keys) return {track.attribute};
  const bool look_at = form == Camera::Form::LookAt;
  if (track.path == Track::Path::Orbit)
    return look_at ? std::vector<std::string_view>{"eye", "target", "up"}
                   : std::vector<std::string_view>{"position", "lower_left", "right", "up"};
  return look_at ? std::vector<std::string_view>{"eye", "target"}
                 : std::vector<std::string_view>{"position", "lower_left"};
}

double ease(Interpolation interpolation, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return interpolation == Interpolation::Smooth ? u * u * (3.0 - 2.0 * u) : u;
}

// The path's progress at `t`: 0 until `start`, 1 from `start + duration`.
double progress(const Track& track, double t) {
  return ease(track.interpolation, (t - track.start) / track.duration);
}

// The unit directions of a camera's view: right, up and forward (towards the image plane's centre).
struct Basis {
  Vec3 right, up, forward;
};
Basis basis(const Camera& camera) {
  const CameraFrame f = camera_frame(camera, 1.0);
  const Vec3 centre = add(add(f.lower_left, mul(f.right, 0.5)), mul(f.up, 0.5));
  return {normalize(f.right), normalize(f.up), normalize(sub(centre, f.position))};
}

void translate_camera(Camera& camera, const Camera& base, const Vec3& offset) {
  if (base.form == Camera::Form::LookAt) {
    camera.eye = add(base.eye, offset);
    camera.target = add(base.target, offset);
  } else {
    camera.position = add(base.position, offset);
    camera.lower_left = add(base.lower_left, offset);
  }
}

// The offset of a lawnmower path at progress p: rows from bottom to top, the first left to right,
// each the next in the other direction, at one speed over the whole path.
Vec3 lawnmower_offset(const Track& track, const Basis& b, double p) {
  const int rows = track.rows;
  const double w = track.width, h = track.height, gap = h / (rows - 1);
  const double total = rows * w + h;
  double s = p * total;
  double x = -w / 2, y = -h / 2;
  for (int row = 0; row < rows; ++row) {
    const double direction = row % 2 == 0 ? 1.0 : -1.0;
    const double from = -direction * w / 2;
    y = -h / 2 + row * gap;
    if (s <= w || row == rows - 1) {
      x = from + direction * std::min(s, w);
      break;
    }
    s -= w;
    if (s <= gap) {
      x = direction * w / 2;
      y += s;
      break;
    }
    s -= gap;
  }
  return add(mul(b.right, x), mul(b.up, y));
}

void apply_path(Camera& camera, const Track& track, double t) {
  const Camera& base = track.base;
  const double p = progress(track, t);
  const Basis b = basis(base);
  switch (track.path) {
    case Track::Path::Orbit: {
      const double degrees = 360.0 * track.turns * p;
      const double v[4] = {degrees, track.axis[0], track.axis[1], track.axis[2]};
      const Mat4 r = *rotation(v);
      auto point = [&](const Vec3& q) {
        return add(track.center, transform_direction(r, sub(q, track.center)));
      };
      if (base.form == Camera::Form::LookAt) {
        camera.eye = point(base.eye);
        camera.target = point(base.target);
        camera.up_direction = transform_direction(r, base.up_direction);
      } else {
        camera.position = point(base.position);
        camera.lower_left = point(base.lower_left);
        camera.right = transform_direction(r, base.right);
        camera.up = transform_direction(r, base.up);
      }
      return;
    }
    case Track::Path::Circle: {
      const double angle = 2.0 * kPi * track.turns * p;
      translate_camera(
          camera, base,
          add(mul(b.right, track.radius * std::cos(angle)), mul(b.up, track.radius * std::sin(angle))));
      return;
    }
    case Track::Path::Lawnmower:
      translate_camera(camera, base, lawnmower_offset(track, b, p));
      return;
    case Track::Path::Dolly:
      translate_camera(camera, base, mul(b.forward, track.distance * p));
      return;
    case Track::Path::Keys:
      return;
  }
}

const Camera* find_camera(const Scene& scene, const std::string& name_or_id) {
  if (const Camera* c = scene.find_camera(name_or_id)) return c;
  if (!name_or_id.empty() && name_or_id.size() < 8 &&
      std::all_of(name_or_id.begin(), name_or_id.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const size_t id = std::stoul(name_or_id);
    if (id < scene.cameras.size()) return &scene.cameras[id];
  }
  return nullptr;
}

std::string camera_label(const Camera& c) {
  return c.name.empty() ? std::to_string(c.id) : c.name;
}

// "; did you mean `x`?" when one of `candidates` is close to `word`.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string best = compiler::closest_match(word, candidates);
  return best.empty() ? std::string() : "; did you mean `" + best + "`?";
}

// The value checks of a keyframe, by what the track drives; "" when the value is allowed.
std::string value_problem(const Scene& scene, const Track& track, const std::vector<double>& value,
                          size_t first_count) {
  for (double v : value)
    if (!std::isfinite(v)) return "keyframe values must be finite, found " + number_text(v);
  switch (track.target) {
    case Track::Target::Camera: {
      const CameraAttribute& a = *find_camera_attribute(track.attribute);
      if (std::string problem = check_camera_value(a, value); !problem.empty()) return problem;
      Camera changed = scene.cameras[size_t(track.object)];
      set_camera_value(changed, a, value);
      if (auto geometry = check_camera_geometry(changed)) return "at this keyframe: " + geometry->message;
      return "";
    }
    case Track::Target::LightField: {
      const std::string key = "`" + track.attribute + "`";
      if (track.attribute == "translate" && value.size() != 3)
        return key + " keyframes must be [x, y, z], found " + std::to_string(value.size()) + " numbers";
      if (track.attribute == "rotate") {
        if (value.size() != 3 && value.size() != 4)
          return key +
                 " keyframes must be [x, y, z] Euler angles or [angle, axis_x, axis_y, axis_z], found " +
                 std::to_string(value.size()) + " numbers";
        if (value.size() == 4 && value[1] == 0 && value[2] == 0 && value[3] == 0)
          return key + " axis must not be zero";
      }
      if (track.attribute == "scale") {
        if (value.size() != 1 && value.size() != 3)
          return key + " keyframes must be a number or [x, y, z], found " + std::to_string(value.size()) +
                 " numbers";
        for (double v : value)
          if (v <= 0)
            return key + " keyframes must be positive (a scale through zero would be singular), found " +
                   number_text(v);
      }
      if (value.size() != first_count)
        return "every keyframe of a track has as many numbers as the first (" + std::to_string(first_count) +
               "), found " + std::to_string(value.size());
      return "";
    }
    case Track::Target::Uniform:
      if (value.empty() || value.size() > 16)
        return "uniform values are 1 to 16 numbers, found " + std::to_string(value.size());
      if (value.size() != first_count)
        return "every keyframe of a track has as many numbers as the first (" + std::to_string(first_count) +
               "), found " + std::to_string(value.size());
      return "";
  }
  return "";
}

}  // namespace

const std::vector<std::string_view>& lightfield_track_attributes() {
  static const std::vector<std::string_view> names = {"translate", "rotate", "scale"};
  return names;
}

const std::vector<std::string_view>& track_paths() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const auto& [path, parameters] : path_parameters()) n.push_back(path);
    return n;
  }();
  return names;
}

std::optional<TrackProblem> keyframe_count_problem(std::size_t count, Span at) {
  if (count <= kMaxKeyframes) return std::nullopt;
  return TrackProblem{codes::kLimit, at,
                      "too many keyframes: " + std::to_string(count) + " (the limit is " +
                          std::to_string(kMaxKeyframes) + " a track)"};
}

TrackResult check_track(const Scene& scene, const TrackSpec& spec) {
  auto fail = [](std::string_view code, Span at, std::string message) {
    return TrackResult{std::nullopt, TrackProblem{code, at, std::move(message)}};
  };
  Track track;
  track.declared_at = spec.declared_at;
  track.spec = spec;
  const int targets =
      int(spec.camera.has_value()) + int(spec.lightfield.has_value()) + int(spec.uniform.has_value());
  if (targets != 1)
    return fail(codes::kUnknownTrackTarget, spec.target_span,
                targets == 0 ? "a track needs what it drives: `camera`, `lightfield` or `uniform`"
                             : "a track drives one thing: give one of `camera`, `lightfield` and `uniform`");

  // What it drives.
  const Camera* camera = nullptr;
  if (spec.camera) {
    camera = find_camera(scene, *spec.camera);
    if (!camera) {
      std::string known;
      std::vector<std::string> names;
      for (const Camera& c : scene.cameras) {
        known += (known.empty() ? "" : ", ") + camera_label(c);
        names.push_back(camera_label(c));
      }
      return fail(codes::kUnknownTrackTarget, spec.target_span,
                  "the scene has no camera `" + *spec.camera + "`" +
                      (known.empty() ? std::string(" (it has none)") : " (it has: " + known + ")") +
                      did_you_mean(*spec.camera, names));
    }
    track.target = Track::Target::Camera;
    track.object = camera->id;
  } else if (spec.lightfield) {
    const LightFieldRef* lf = scene.find_lightfield(*spec.lightfield);
    if (!lf)
      return fail(codes::kUnknownTrackTarget, spec.target_span,
                  "the scene has no light field `" + *spec.lightfield + "`");
    track.target = Track::Target::LightField;
    track.object = lf->id;
    if (!lf->parts)
      return fail(codes::kUnknownTrackTarget, spec.target_span,
                  "light field `" + lf->name +
                      "` is placed by `transform`; a track animates `translate`, `rotate` "
                      "or `scale`: write those instead");
  } else {
    if (std::string problem = object_name_problem(*spec.uniform); !problem.empty())
      return fail(codes::kUnknownTrackTarget, spec.target_span,
                  "uniform \"" + *spec.uniform + "\": " + problem);
    track.target = Track::Target::Uniform;
    track.attribute = *spec.uniform;
  }

  // A path, or keyframes of an attribute.
  if (!spec.interpolation.empty() && spec.interpolation != "linear" && spec.interpolation != "smooth")
    return fail(codes::kUnknownValue, spec.interpolation_span,
                "unknown interpolation \"" + spec.interpolation + "\" (expected one of: linear, smooth)");
  track.interpolation = spec.interpolation == "smooth" ? Interpolation::Smooth : Interpolation::Linear;
  const std::vector<TrackSpec::Key>& keys = spec.keys;
  if (!spec.path.empty()) {
    auto known = std::find_if(path_parameters().begin(), path_parameters().end(),
                              [&](const auto& p) { return p.first == spec.path; });
    if (known == path_parameters().end())
      return fail(codes::kInvalidPath, spec.path_span,
                  "unknown path \"" + spec.path + "\" (expected one of: " + list(track_paths()) + ")");
    if (!camera)
      return fail(codes::kInvalidPath, spec.path_span, "paths move cameras; this track drives no camera");
    if (!spec.attribute.empty())
      return fail(codes::kInvalidPath, spec.attribute_span,
                  "the " + spec.path + " path drives its own attributes: leave out `attribute`");
    if (!spec.keys.empty())
      return fail(codes::kInvalidPath, spec.declared_at, "a track has `keys` or a `path`, not both");
    const std::vector<std::string_view>& allowed = known->second;
    for (const auto& [name, value] : spec.parameters)
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        return fail(codes::kInvalidPath, value.second,
                    "`" + name + "` is not a parameter of the " + spec.path +
                        " path (it takes: " + list(allowed) + ")");
    // One parameter: `count` numbers, finite; nullopt (after `problem`) when wrong, else the values.
    std::optional<TrackProblem> problem;
    auto parameter = [&](const std::string& name, size_t count, bool required,
                         std::vector<double> fallback) -> std::vector<double> {
      auto it = spec.parameters.find(name);
      if (it == spec.parameters.end()) {
        if (required && !problem)
          problem = TrackProblem{codes::kInvalidPath, spec.path_span,
                                 "the " + spec.path + " path needs `" + name + "`"};
        return fallback;
      }
      const auto& [values, at] = it->second;
      if (values.size() != count) {
        if (!problem)
          problem = TrackProblem{codes::kInvalidPath, at,
                                 "`" + name + "` must be " + (count == 1 ? "a number" : "[x, y, z]") +
                                     ", found " + std::to_string(values.size()) + " numbers"};
        return fallback;
      }
      for (double v : values)
        if (!std::isfinite(v) && !problem)
          problem = TrackProblem{codes::kInvalidPath, at, "`" + name + "` must be finite"};
      return values;
    };
    auto positive = [&](const std::string& name, double v) {
      if (!(v > 0) && !problem)
        problem = TrackProblem{codes::kInvalidPath,
                               spec.parameters.count(name) ? spec.parameters.at(name).second : spec.path_span,
                               "`" + name + "` must be positive, found " + number_text(v)};
    };
    track.start = parameter("start", 1, false, {0})[0];
    track.duration = parameter("duration", 1, true, {1})[0];
    if (!problem && (track.start < 0 || track.start > kMaxTrackTime))
      problem = TrackProblem{codes::kInvalidKeyTime, spec.parameters.at("start").second,
                             "`start` must be from 0 to " + number_text(kMaxTrackTime) + " seconds"};
    positive("duration", track.duration);
    if (!problem && track.start + track.duration > kMaxTrackTime)
      problem = TrackProblem{codes::kInvalidKeyTime, spec.parameters.at("duration").second,
                             "the path ends after " + number_text(kMaxTrackTime) + " seconds"};
    const Basis b = basis(*camera);
    const CameraFrame frame = camera_frame(*camera, 1.0);
    if (spec.path == "orbit") {
      track.path = Track::Path::Orbit;
      const Vec3 centre = camera->form == Camera::Form::LookAt
                              ? camera->target
                              : add(frame.position, mul(b.forward, frame.focal_distance));
      auto c = parameter("center", 3, false, {centre[0], centre[1], centre[2]});
      auto a = parameter("axis", 3, false, {b.up[0], b.up[1], b.up[2]});
      track.center = {c[0], c[1], c[2]};
      track.axis = {a[0], a[1], a[2]};
      track.turns = parameter("turns", 1, false, {1})[0];
      if (!problem && length(track.axis) == 0)
        problem =
            TrackProblem{codes::kInvalidPath, spec.parameters.at("axis").second, "`axis` must not be zero"};
    } else if (spec.path == "circle") {
      track.path = Track::Path::Circle;
      track.radius = parameter("radius", 1, true, {1})[0];
      track.turns = parameter("turns", 1, false, {1})[0];
      positive("radius", track.radius);
    } else if (spec.path == "lawnmower") {
      track.path = Track::Path::Lawnmower;
      track.width = parameter("width", 1, true, {1})[0];
      track.height = parameter("height", 1, true, {1})[0];
      const double rows = parameter("rows", 1, false, {5})[0];
      positive("width", track.width);
      positive("height", track.height);
      if (!problem && (rows != std::trunc(rows) || rows < 2 || rows > kMaxLawnmowerRows))
        problem = TrackProblem{rows > kMaxLawnmowerRows ? codes::kLimit : codes::kInvalidPath,
                               spec.parameters.at("rows").second,
                               "`rows` must be a whole number from 2 to " +
                                   std::to_string(kMaxLawnmowerRows) + ", found " + number_text(rows)};
      if (!problem) track.rows = static_cast<int>(rows);
    } else if (spec.path == "dolly") {
      track.path = Track::Path::Dolly;
      track.distance = parameter("distance", 1, true, {0})[0];
    } else {  // focus_pull: two keyframes of the camera's focus distance
      const std::string attribute =
          camera->form == Camera::Form::LookAt ? "focus_distance" : "focal_distance";
      const double from = parameter("from", 1, false, {frame.focal_distance})[0];
      const double to = parameter("to", 1, true, {frame.focal_distance})[0];
      positive("from", from);
      positive("to", to);
      if (problem) return TrackResult{std::nullopt, problem};
      track.attribute = attribute;
      if (spec.interpolation.empty()) track.interpolation = Interpolation::Smooth;
      track.keys = {{track.start, {from}}, {track.start + track.duration, {to}}};
      track.spec_text = "the focus_pull path of camera `" + camera_label(*camera) + "`";
      return TrackResult{std::move(track), std::nullopt};
    }
    if (problem) return TrackResult{std::nullopt, problem};
    track.base = *camera;
    track.spec_text = "the " + spec.path + " path of camera `" + camera_label(*camera) + "`";
    // The camera must make sense along the whole path: checked at its ends and at 64 points between.
    for (int i = 0; i <= 64; ++i) {
      Camera moved = *camera;
      apply_path(moved, track, track.start + track.duration * i / 64.0);
      if (auto geometry = check_camera_geometry(moved))
        return fail(codes::kInvalidPath, spec.path_span,
                    "the " + spec.path + " path makes camera `" + camera_label(*camera) +
                        "` impossible: " + geometry->message);
    }
    return TrackResult{std::move(track), std::nullopt};
  }

  if (!spec.parameters.empty())
    return fail(codes::kInvalidPath, spec.parameters.begin()->second.second,
                "`" + spec.parameters.begin()->first + "` is a path's parameter; this track has no `path`");
  if (camera || track.target == Track::Target::LightField) {
    if (spec.attribute.empty())
      return fail(codes::kUnknownTrackTarget, spec.target_span,
                  "a track of a " + std::string(camera ? "camera" : "light field") +
                      " needs the `attribute` it animates, or a `path`");
    if (camera) {
      if (std::optional<std::string> problem = camera_key_problem(*camera, spec.attribute)) {
        std::vector<std::string> known;
        for (const CameraAttribute& a : camera_attributes())
          if (!a.form || *a.form == camera->form) known.emplace_back(a.key);
        return fail(
            codes::kUnknownTrackTarget, spec.attribute_span,
            *problem + (find_camera_attribute(spec.attribute) ? "" : did_you_mean(spec.attribute, known)));
      }
    } else if (std::find(lightfield_track_attributes().begin(), lightfield_track_attributes().end(),
                         spec.attribute) == lightfield_track_attributes().end()) {
      return fail(codes::kUnknownTrackTarget, spec.attribute_span,
                  "light-field tracks animate " + list(lightfield_track_attributes()) + ", not `" +
                      spec.attribute + "`");
    }
    track.attribute = spec.attribute;
  } else if (!spec.attribute.empty()) {
    return fail(codes::kUnknownTrackTarget, spec.attribute_span,
                "a uniform's track has no `attribute`: the uniform is the value");
  }
  if (keys.empty())
    return fail(codes::kInvalidKeyValue, spec.declared_at,
                "a track needs `keys` (at least one keyframe) or a `path`");
  if (auto problem = keyframe_count_problem(keys.size(), spec.declared_at))
    return TrackResult{std::nullopt, problem};
  track.keys.reserve(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    const TrackSpec::Key& k = keys[i];
    if (!std::isfinite(k.time) || k.time < 0 || k.time > kMaxTrackTime)
      return fail(codes::kInvalidKeyTime, k.time_span,
                  "a keyframe's time must be from 0 to " + number_text(kMaxTrackTime) + " seconds, found " +
                      number_text(k.time));
    if (i > 0 && !(k.time > keys[i - 1].time))
      return fail(codes::kUnsortedKeyframes, k.time_span,
                  k.time == keys[i - 1].time ? "two keyframes at time " + number_text(k.time)
                                             : "keyframe times must increase: " + number_text(k.time) +
                                                   " comes after " + number_text(keys[i - 1].time));
    if (std::string problem = value_problem(scene, track, k.value, keys.front().value.size());
        !problem.empty())
      return fail(codes::kInvalidKeyValue, k.value_span, problem);
    track.keys.push_back({k.time, k.value});
  }
  track.spec_text = camera ? "the track of camera `" + camera_label(*camera) + "`." + track.attribute
                    : track.target == Track::Target::LightField
                        ? "the track of light field `" + scene.lightfields[size_t(track.object)].name + "`." +
                              track.attribute
                        : "the track of uniform `" + track.attribute + "`";
  return TrackResult{std::move(track), std::nullopt};
}

std::optional<TrackProblem> add_track(Scene& scene, const TrackSpec& spec) {
  if (scene.tracks.size() >= kMaxTracks)
    return TrackProblem{codes::kLimit, spec.declared_at,
                        "too many tracks (the limit is " + std::to_string(kMaxTracks) + ")"};
  TrackResult result = check_track(scene, spec);
  if (result.problem) return result.problem;
  Track& track = *result.track;
  for (const Track& other : scene.tracks) {
    if (other.target != track.target ||
        (track.target != Track::Target::Uniform && other.object != track.object))
      continue;
    std::vector<std::string_view> mine = {track.attribute}, theirs = {other.attribute};
    if (track.target == Track::Target::Camera) {
      const Camera::Form form = scene.cameras[size_t(track.object)].form;
      mine = driven(track, form);
      theirs = driven(other, form);
    }
    for (std::string_view a : mine)
      if (std::find(theirs.begin(), theirs.end(), a) != theirs.end())
        return TrackProblem{codes::kUnknownTrackTarget,
                            spec.path.empty() ? spec.attribute_span : spec.path_span,
                            "`" + std::string(a) + "` is already driven by " + other.spec_text +
                                " (one track per attribute)"};
  }
  // A uniform's track gives the scene the uniform, so that it is checked against the program as
  // `[uniforms]` values are (R0101, R0102) when the program is loaded.
  if (track.target == Track::Target::Uniform && !scene.find_uniform(track.attribute)) {
    UniformValue u;
    u.name = track.attribute;
    u.values = track.keys.front().value;
    u.span = u.key_span = spec.target_span;
    scene.uniforms.push_back(std::move(u));
  }
  scene.tracks.push_back(std::move(track));
  return std::nullopt;
}

std::vector<double> track_value(const Track& track, double t) {
  const auto& keys = track.keys;
  if (keys.empty()) return {};
  if (!(t > keys.front().time)) return keys.front().value;
  if (t >= keys.back().time) return keys.back().value;
  auto next = std::upper_bound(keys.begin(), keys.end(), t,
                               [](double time, const Track::Key& k) { return time < k.time; });
  const Track::Key& b = *next;
  const Track::Key& a = *(next - 1);
  const double u = ease(track.interpolation, (t - a.time) / (b.time - a.time));
  std::vector<double> value(a.value.size());
  for (size_t i = 0; i < value.size(); ++i) value[i] = a.value[i] + (b.value[i] - a.value[i]) * u;
  return value;
}

std::optional<TrackProblem> animate(Scene& scene, double t) {
  if (!std::isfinite(t))
    return TrackProblem{codes::kInvalidKeyTime, Span{},
                        "the time must be a finite number of seconds, found " + number_text(t)};
  std::vector<bool> moved(scene.cameras.size(), false), placed(scene.lightfields.size(), false);
  for (const Track& track : scene.tracks) {
    if (track.target == Track::Target::Uniform) {
      for (UniformValue& u : scene.uniforms)
        if (u.name == track.attribute) u.values = track_value(track, t);
      continue;
    }
    if (size_t(track.object) >=
        (track.target == Track::Target::Camera ? scene.cameras.size() : scene.lightfields.size()))
      continue;  // the object is gone (a host replaced the scene's objects)
    if (track.target == Track::Target::LightField) {
      placed[size_t(track.object)] = true;
      continue;
    }
    Camera& camera = scene.cameras[size_t(track.object)];
    moved[size_t(track.object)] = true;
    if (track.path == Track::Path::Keys) {
      if (const CameraAttribute* a = find_camera_attribute(track.attribute)) {
        const std::vector<double> value = track_value(track, t);
        // `up` of a look-at camera is its direction, which set_camera_value writes.
        set_camera_value(camera, *a, value);
      }
    } else {
      apply_path(camera, track, t);
    }
  }
  // A light field's transform from its parts, the animated ones at `t`.
  for (size_t id = 0; id < placed.size(); ++id) {
    // A light field placed since by a matrix (the modeling API) has no parts to animate.
    if (!placed[id] || !scene.lightfields[id].parts) continue;
    LightFieldRef::Parts parts = *scene.lightfields[id].parts;
    for (const Track& track : scene.tracks) {
      if (track.target != Track::Target::LightField || size_t(track.object) != id) continue;
      const std::vector<double> v = track_value(track, t);
      if (track.attribute == "translate") {
        parts.t = identity();
        parts.t[3] = v[0];
        parts.t[7] = v[1];
        parts.t[11] = v[2];
      } else if (track.attribute == "rotate") {
        if (std::optional<Mat4> r = rotation(v)) parts.r = *r;
      } else {
        parts.s = identity();
        parts.s[0] = v[0];
        parts.s[5] = v.size() == 3 ? v[1] : v[0];
        parts.s[10] = v.size() == 3 ? v[2] : v[0];
      }
    }
    scene.lightfields[id].transform = multiply(parts.t, multiply(parts.r, parts.s));
  }
  for (size_t id = 0; id < moved.size(); ++id) {
    if (!moved[id]) continue;
    if (auto geometry = check_camera_geometry(scene.cameras[id])) {
      const Track* blamed = nullptr;
      for (const Track& track : scene.tracks)
        if (track.target == Track::Target::Camera && size_t(track.object) == id) blamed = &track;
      return TrackProblem{codes::kInvalidPath, blamed ? blamed->declared_at : Span{},
                          "at time " + number_text(t) + " s, the tracks make camera `" +
                              camera_label(scene.cameras[id]) + "` impossible: " + geometry->message};
    }
  }
  return std::nullopt;
}

double animation_end(const Scene& scene) {
  double end = 0;
  for (const Track& track : scene.tracks)
    end = std::max(end, track.path == Track::Path::Keys ? (track.keys.empty() ? 0.0 : track.keys.back().time)
                                                        : track.start + track.duration);
  return end;
}

void pin_camera_attribute(Scene& scene, int camera, std::string_view key) {
  if (camera < 0 || size_t(camera) >= scene.cameras.size()) return;
  const Camera::Form form = scene.cameras[size_t(camera)].form;
  std::erase_if(scene.tracks, [&](const Track& track) {
    if (track.target != Track::Target::Camera || track.object != camera) return false;
    const std::vector<std::string_view> attributes = driven(track, form);
    return std::find(attributes.begin(), attributes.end(), key) != attributes.end();
  });
}

}  // namespace lightshop::scene
