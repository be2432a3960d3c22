#pragma once
// The attributes of a `[[camera]]`, named by their scene-file keys. One table serves the scene
// parser (which keys exist, which form each belongs to, what values are allowed), `lsrender --set
// CAMERA.ATTRIBUTE=VALUE` and the live window, so a key means the same thing everywhere.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/scene/scene.h"

namespace lightshop::scene {

struct CameraAttribute {
  std::string_view key;              // as written in scene files: "focal_distance"
  std::optional<Camera::Form> form;  // the form it belongs to; nullopt for `up`, which both read
  int components = 1;                // 1 (a number) or 3 (a vector)
  enum class Range { Any, NonNegative, Positive, Degrees } range = Range::Any;  // Degrees: (0, 180)
  std::string_view meaning;
};

// Every attribute, in the order docs/scene-format.md lists them (`name` is not one: it is not a value).
const std::vector<CameraAttribute>& camera_attributes();
const CameraAttribute* find_camera_attribute(std::string_view key);
std::vector<std::string_view> camera_attribute_keys();

// Empty when `values` are allowed for `attribute`, else why not ("must be positive, found -1").
// The number of values must be the attribute's components.
std::string check_camera_value(const CameraAttribute& attribute, std::span<const double> values);
// Stores `values` (already checked) into `camera`; `up` goes to the member of the camera's form.
void set_camera_value(Camera& camera, const CameraAttribute& attribute, std::span<const double> values);
// The current value, defaults resolved (`focal_distance` without a key: the image-plane distance).
std::vector<double> camera_value(const Camera& camera, const CameraAttribute& attribute);
// The value as a scene file holds it: no default resolved, nullopt for an optional attribute
// that is not set (`focal_distance`, `focus_distance`).
std::optional<std::vector<double>> written_camera_value(const Camera& camera,
                                                        const CameraAttribute& attribute);

// Whether the camera as a whole makes sense (its vectors span a plane, the eye is not the target,
// ...). Empty when it does; else the message and the key to blame (empty: the whole camera).
struct CameraProblem {
  std::string message;
  std::string_view key;
};
std::optional<CameraProblem> check_camera_geometry(const Camera& camera);

}  // namespace lightshop::scene
