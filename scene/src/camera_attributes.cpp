#include "lightshop/scene/camera_attributes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vector_math.h"

namespace lightshop::scene {

using namespace detail;
using Range = CameraAttribute::Range;

const std::vector<CameraAttribute>& camera_attributes() {
  static const std::vector<CameraAttribute> table = {
      {"position", Camera::Form::ImagePlane, 3, Range::Any, "lens centre"},
      {"lower_left", Camera::Form::ImagePlane, 3, Range::Any, "image plane point of output (0, 0)"},
      {"right", Camera::Form::ImagePlane, 3, Range::Any, "image plane extent left to right"},
      {"up", std::nullopt, 3, Range::Any, "image plane extent bottom to top (look-at: a direction)"},
      {"lens_width", Camera::Form::ImagePlane, 1, Range::NonNegative, "thin lens extent along `right`"},
      {"lens_height", Camera::Form::ImagePlane, 1, Range::NonNegative, "thin lens extent along `up`"},
      {"focal_distance", Camera::Form::ImagePlane, 1, Range::Positive, "distance of the plane in focus"},
      {"eye", Camera::Form::LookAt, 3, Range::Any, "lens centre"},
      {"target", Camera::Form::LookAt, 3, Range::Any, "the point looked at"},
      {"fov", Camera::Form::LookAt, 1, Range::Degrees, "vertical field of view, degrees"},
      {"aperture", Camera::Form::LookAt, 1, Range::NonNegative, "lens diameter"},
      {"focus_distance", Camera::Form::LookAt, 1, Range::Positive, "distance of the plane in focus"},
  };
  return table;
}

const CameraAttribute* find_camera_attribute(std::string_view key) {
  for (const CameraAttribute& a : camera_attributes())
    if (a.key == key) return &a;
  return nullptr;
}

std::vector<std::string_view> camera_attribute_keys() {
  std::vector<std::string_view> keys;
  for (const CameraAttribute& a : camera_attributes()) keys.push_back(a.key);
  return keys;
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string check_camera_value(const CameraAttribute& a, std::span<const double> values) {
  std::string key = "`" + std::string(a.key) + "`";
  if (static_cast<int>(values.size()) != a.components)
    return key + (a.components == 1 ? " must be a number" : " must be 3 numbers") + ", found " +
           std::to_string(values.size()) + (values.size() == 1 ? " value" : " values");
  for (double v : values)
    if (!std::isfinite(v)) return key + " must be finite";
  double v = values[0];
  switch (a.range) {
    case Range::Any:
      return "";
    case Range::NonNegative:
      return v >= 0.0 ? "" : key + " must be zero or positive, found " + number_text(v);
    case Range::Positive:
      return v > 0.0 ? "" : key + " must be positive, found " + number_text(v);
    case Range::Degrees:
      return v > 0.0 && v < 180.0 ? "" : key + " must be between 0 and 180 degrees, found " + number_text(v);
  }
  return "";
}

namespace {

// The member an attribute lives in, for a camera of the attribute's form.
double* scalar_member(Camera& c, std::string_view key) {
  if (key == "lens_width") return &c.lens_width;
  if (key == "lens_height") return &c.lens_height;
  if (key == "fov") return &c.fov_degrees;
  if (key == "aperture") return &c.aperture;
  return nullptr;
}

std::optional<double>* optional_member(Camera& c, std::string_view key) {
  if (key == "focal_distance") return &c.focal_distance;
  if (key == "focus_distance") return &c.focus_distance;
  return nullptr;
}

Vec3* vector_member(Camera& c, std::string_view key) {
  if (key == "position") return &c.position;
  if (key == "lower_left") return &c.lower_left;
  if (key == "right") return &c.right;
  if (key == "up") return c.form == Camera::Form::LookAt ? &c.up_direction : &c.up;
  if (key == "eye") return &c.eye;
  if (key == "target") return &c.target;
  return nullptr;
}

}  // namespace

void set_camera_value(Camera& camera, const CameraAttribute& a, std::span<const double> values) {
  if (values.empty()) return;
  if (Vec3* v = vector_member(camera, a.key); v && values.size() == 3) *v = {values[0], values[1], values[2]};
  if (double* s = scalar_member(camera, a.key)) *s = values[0];
  if (std::optional<double>* o = optional_member(camera, a.key)) *o = values[0];
}

std::vector<double> camera_value(const Camera& camera, const CameraAttribute& a) {
  Camera& c = const_cast<Camera&>(camera);  // the accessors above only take addresses
  if (const Vec3* v = vector_member(c, a.key)) return {(*v)[0], (*v)[1], (*v)[2]};
  if (const double* s = scalar_member(c, a.key)) return {*s};
  if (optional_member(c, a.key)) return {camera_frame(camera, 1.0).focal_distance};
  return {};
}

std::optional<std::vector<double>> written_camera_value(const Camera& camera, const CameraAttribute& a) {
  Camera& c = const_cast<Camera&>(camera);  // the accessors above only take addresses
  if (const std::optional<double>* o = optional_member(c, a.key)) {
    if (!*o) return std::nullopt;
    return std::vector<double>{**o};
  }
  return camera_value(camera, a);
}

std::optional<CameraProblem> check_camera_geometry(const Camera& camera) {
  if (camera.form == Camera::Form::ImagePlane) {
    Vec3 normal = cross(camera.right, camera.up);
    if (length(normal) < 1e-12 * std::max(1.0, length(camera.right) * length(camera.up)))
      return CameraProblem{"camera's `right` and `up` must span a plane (they are parallel or zero)", ""};
    double distance = std::abs(dot(sub(camera.lower_left, camera.position), normalize(normal)));
    if (distance < 1e-12) return CameraProblem{"camera's `position` lies on its image plane", ""};
    return std::nullopt;
  }
  Vec3 forward = sub(camera.target, camera.eye);
  if (length(forward) < 1e-12) return CameraProblem{"camera's `eye` and `target` are the same point", ""};
  if (length(cross(forward, camera.up_direction)) <
      1e-9 * length(forward) * std::max(1e-30, length(camera.up_direction)))
    return CameraProblem{"camera's `up` must not be parallel to its view direction", "up"};
  return std::nullopt;
}

}  // namespace lightshop::scene
