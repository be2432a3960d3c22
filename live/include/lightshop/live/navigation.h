#pragma once
// Camera navigation for the live window: orbit, pan and dolly of a scene camera, in either form
// (docs/scene-format.md), read and written through the camera attribute table that `--set
// CAMERA.KEY=VALUE` uses, so a camera moved in the window is the one the same keys describe.
#include <optional>
#include <string>
#include <vector>

#include "lightshop/scene/scene.h"

namespace lightshop::live {

// The point the camera turns about: the look-at target, or (image-plane form) the point of the
// plane in focus at the centre of the view.
scene::Vec3 pivot(const scene::Camera& camera);

// Turns the camera about its pivot: `yaw` about its up direction, `pitch` about its right
// direction (radians; pitch stops short of looking straight along up). nullopt when the result is
// not a valid camera (check_camera_geometry).
std::optional<scene::Camera> orbit(const scene::Camera& camera, double yaw, double pitch);
// Moves the camera and its pivot sideways: `dx`, `dy` in units of the distance to the pivot.
std::optional<scene::Camera> pan(const scene::Camera& camera, double dx, double dy);
// Moves the camera toward its pivot: the distance is multiplied by `factor` (> 0; < 1 is closer).
// The plane in focus stays where it was.
std::optional<scene::Camera> dolly(const scene::Camera& camera, double factor);

// The thin-lens attributes of the camera's form: the keys of focal distance and of the lens size
// (`focus_distance` / `aperture`, or `focal_distance` / `lens_width` and `lens_height`).
struct LensKeys {
  std::string focus;
  std::vector<std::string> lens;
};
LensKeys lens_keys(const scene::Camera& camera);
double attribute(const scene::Camera& camera, const std::string& key);
// "" on success, else why the value is refused (the table's range check, then the geometry).
std::string set_attribute(scene::Camera& camera, const std::string& key, double value);

// `--set` arguments that give a camera this camera's values: `NAME.KEY=VALUE` for every attribute
// of its form (NAME: the name, else the id).
std::vector<std::string> camera_set_arguments(const scene::Camera& camera);

}  // namespace lightshop::live
