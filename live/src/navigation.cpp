#include "lightshop/live/navigation.h"

#include <charconv>
#include <cmath>

#include "lightshop/scene/camera_attributes.h"

namespace lightshop::live {
namespace {

using scene::Vec3;
Vec3 add(Vec3 a, Vec3 b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 sub(Vec3 a, Vec3 b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 mul(Vec3 a, double k) {
  return {a[0] * k, a[1] * k, a[2] * k};
}
double dot(Vec3 a, Vec3 b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(Vec3 a, Vec3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(Vec3 a) {
  return std::sqrt(dot(a, a));
}
Vec3 normalize(Vec3 a) {
  double l = length(a);
  return l > 0 ? mul(a, 1 / l) : a;
}
// Rodrigues: `v` turned by `angle` about the unit `axis`.
Vec3 rotate(Vec3 v, Vec3 axis, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  return add(add(mul(v, c), mul(cross(axis, v), s)), mul(axis, dot(axis, v) * (1 - c)));
}

bool look_at(const scene::Camera& c) {
  return c.form == scene::Camera::Form::LookAt;
}

Vec3 get(const scene::Camera& c, std::string_view key) {
  std::vector<double> v = scene::camera_value(c, *scene::find_camera_attribute(key));
  return {v[0], v[1], v[2]};
}
void put(scene::Camera& c, std::string_view key, Vec3 value) {
  scene::set_camera_value(c, *scene::find_camera_attribute(key), value);
}

// The camera's view axes: forward (unit), right (unit), up (unit, on screen).
struct Axes {
  Vec3 forward, right, up;
};
Axes axes(const scene::Camera& c) {
  if (look_at(c)) {
    Vec3 f = normalize(sub(get(c, "target"), get(c, "eye")));
    Vec3 r = normalize(cross(f, normalize(get(c, "up"))));
    return {f, r, cross(r, f)};
  }
  Vec3 right = get(c, "right"), up = get(c, "up");
  Vec3 centre = add(get(c, "lower_left"), add(mul(right, 0.5), mul(up, 0.5)));
  return {normalize(sub(centre, get(c, "position"))), normalize(right), normalize(up)};
}

std::optional<scene::Camera> checked(scene::Camera c) {
  if (scene::check_camera_geometry(c)) return std::nullopt;
  return c;
}

// Points turned about `centre`, vectors turned, by the rotation `turn`.
template <class Turn>
scene::Camera transformed(scene::Camera c, Vec3 centre, Turn turn) {
  if (look_at(c)) {
    put(c, "eye", add(centre, turn(sub(get(c, "eye"), centre))));
    put(c, "target", add(centre, turn(sub(get(c, "target"), centre))));
  } else {
    put(c, "position", add(centre, turn(sub(get(c, "position"), centre))));
    put(c, "lower_left", add(centre, turn(sub(get(c, "lower_left"), centre))));
    put(c, "right", turn(get(c, "right")));
    put(c, "up", turn(get(c, "up")));
  }
  return c;
}

std::string number(double v) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

}  // namespace

Vec3 pivot(const scene::Camera& c) {
  if (look_at(c)) return get(c, "target");
  double distance = scene::camera_value(c, *scene::find_camera_attribute("focal_distance"))[0];
  return add(get(c, "position"), mul(axes(c).forward, distance));
}

std::optional<scene::Camera> orbit(const scene::Camera& c, double yaw, double pitch) {
  Axes a = axes(c);
  // Look-at cameras turn like a turntable about their `up` direction; image-plane cameras have no
  // world up and turn about their own.
  Vec3 yaw_axis = look_at(c) ? normalize(get(c, "up")) : a.up;
  Vec3 right = rotate(a.right, yaw_axis, yaw);
  Vec3 forward = rotate(rotate(a.forward, yaw_axis, yaw), right, pitch);
  if (look_at(c) && std::abs(dot(forward, yaw_axis)) > 0.995) pitch = 0;  // never straight along up
  auto turn = [&](Vec3 v) { return rotate(rotate(v, yaw_axis, yaw), right, pitch); };
  return checked(transformed(c, pivot(c), turn));
}

std::optional<scene::Camera> pan(const scene::Camera& c, double dx, double dy) {
  Axes a = axes(c);
  double distance = length(sub(pivot(c), look_at(c) ? get(c, "eye") : get(c, "position")));
  Vec3 offset = add(mul(a.right, dx * distance), mul(a.up, dy * distance));
  scene::Camera moved = c;
  for (std::string_view key : look_at(c) ? std::vector<std::string_view>{"eye", "target"}
                                         : std::vector<std::string_view>{"position", "lower_left"})
    put(moved, key, add(get(c, key), offset));
  return checked(moved);
}

std::optional<scene::Camera> dolly(const scene::Camera& c, double factor) {
  if (!(factor > 0)) return std::nullopt;
  scene::Camera moved = c;
  if (look_at(c)) {
    Vec3 target = get(c, "target");
    Vec3 eye = add(target, mul(sub(get(c, "eye"), target), factor));
    put(moved, "eye", eye);
    // The plane in focus stays where it was (while it is still ahead of the lens).
    if (c.focus_distance) {
      double closer = length(sub(get(c, "eye"), target)) * (1 - factor);
      if (*c.focus_distance - closer > 1e-6) moved.focus_distance = *c.focus_distance - closer;
    }
  } else {
    double distance = length(sub(pivot(c), get(c, "position")));
    Vec3 step = mul(axes(c).forward, distance * (1 - factor));
    put(moved, "position", add(get(c, "position"), step));
    put(moved, "lower_left", add(get(c, "lower_left"), step));
  }
  return checked(moved);
}

LensKeys lens_keys(const scene::Camera& c) {
  if (look_at(c)) return {"focus_distance", {"aperture"}};
  return {"focal_distance", {"lens_width", "lens_height"}};
}

double attribute(const scene::Camera& c, const std::string& key) {
  const scene::CameraAttribute* a = scene::find_camera_attribute(key);
  return a ? scene::camera_value(c, *a)[0] : 0.0;
}

std::string set_attribute(scene::Camera& c, const std::string& key, double value) {
  const scene::CameraAttribute* a = scene::find_camera_attribute(key);
  if (!a || a->components != 1) return "cameras have no number attribute `" + key + "`";
  double values[1] = {value};
  if (std::string why = scene::check_camera_value(*a, values); !why.empty()) return why;
  scene::Camera changed = c;
  scene::set_camera_value(changed, *a, values);
  if (auto problem = scene::check_camera_geometry(changed)) return problem->message;
  c = std::move(changed);
  return "";
}

std::vector<std::string> camera_set_arguments(const scene::Camera& c) {
  std::vector<std::string> out;
  const std::string name = c.name.empty() ? std::to_string(c.id) : c.name;
  for (const scene::CameraAttribute& a : scene::camera_attributes()) {
    if (a.form && *a.form != c.form) continue;
    std::string text;
    for (double v : scene::camera_value(c, a)) text += (text.empty() ? "" : ",") + number(v);
    out.push_back(name + "." + std::string(a.key) + "=" + text);
  }
  return out;
}

}  // namespace lightshop::live
