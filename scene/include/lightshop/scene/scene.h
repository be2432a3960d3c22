#pragma once
// Scene files (docs/scene-format.md): cameras, light fields and uniform values read
// from TOML. Parsing needs no GL and no light-field data: `lsc --scene` uses it to check names, the
// runtime to know what to load. Errors are compiler diagnostics (codes S0001…) with spans into the
// scene file, so they print as `FILE:LINE:COL: error[CODE]: message`.
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/scene_symbols.h"
#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/diagnostics/source.h"
#include "lightshop/modes/modes.h"

namespace lightshop::scene {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
// Row-major 4×4 (m[row * 4 + col]), local-to-world, acting on column vectors.
using Mat4 = std::array<double, 16>;

Mat4 identity();
Mat4 multiply(const Mat4& a, const Mat4& b);
// Inverse of an affine or general 4×4 matrix; nullopt when singular.
std::optional<Mat4> inverse(const Mat4& m);
Vec3 transform_point(const Mat4& m, const Vec3& p);
Vec3 transform_direction(const Mat4& m, const Vec3& d);

// Where a camera's lens and image plane are (docs/scene-format.md): the lens centre, the image
// plane's lower-left corner and its edges, the lens's extent.
struct ImagePlaneGeometry {
  Vec3 position{0.0, 0.0, 0.0};
  Vec3 lower_left{-1.0, -1.0, -1.0};
  Vec3 right{2.0, 0.0, 0.0};
  Vec3 up{0.0, 2.0, 0.0};
  double lens_width = 0.0;
  double lens_height = 0.0;
};

// The canonical camera of docs/scene-format.md (the form the shader's LsCamera holds).
struct CameraFrame : ImagePlaneGeometry {
  double focal_distance = 1.0;  // always resolved (> 0)
};

// A scene's camera as written: the image-plane form (the fields of ImagePlaneGeometry and an
// optional focal distance) or the look-at form.
struct Camera : ImagePlaneGeometry {
  enum class Form { ImagePlane, LookAt };
  std::string name;  // may be empty: then only the id names it
  int id = 0;
  Form form = Form::ImagePlane;
  // Image-plane form: the inherited fields, and
  std::optional<double> focal_distance;
  // Look-at form.
  Vec3 eye{0.0, 0.0, 3.0};
  Vec3 target{0.0, 0.0, 0.0};
  Vec3 up_direction{0.0, 1.0, 0.0};
  double fov_degrees = 40.0;
  double aperture = 0.0;
  std::optional<double> focus_distance;

  Span declared_at;  // the [[camera]] header
  Span name_span;    // the name value (== declared_at when unnamed)
};

// Animation (docs/scene-format.md, "Animation"; animation.h has the functions).
// Limits, checked before memory is spent: a scene's tracks, one track's keyframes, a
// lawnmower's rows, and the range of key times in seconds (a day; a sequence of 100 000 frames
// at 24 fps lasts 69 minutes).
inline constexpr std::size_t kMaxTracks = 1024;
inline constexpr std::size_t kMaxKeyframes = 4096;
inline constexpr int kMaxLawnmowerRows = 1000;
inline constexpr double kMaxTrackTime = 86400.0;

// The track as written, before it is checked: what a `[[track]]` table holds, or what a host
// (Python) gives. Spans are where the parser found each part (empty from a host).
struct TrackSpec {
  // What it drives: exactly one of camera, lightfield, uniform.
  std::optional<std::string> camera;  // a camera's name or id
  std::optional<std::string> lightfield;
  std::optional<std::string> uniform;
  std::string attribute;      // a camera key or translate/rotate/scale; "" for uniforms and paths
  std::string path;           // "" (keyframes), orbit, circle, lawnmower, dolly, focus_pull
  std::string interpolation;  // "" (the default: linear; smooth for focus_pull), linear, smooth
  struct Key {
    double time = 0;
    std::vector<double> value;
    Span time_span, value_span, span;
  };
  std::vector<Key> keys;
  // A path's parameters by name (start, duration, center, axis, turns, radius, width, height,
  // rows, distance, from, to), each with its span.
  std::map<std::string, std::pair<std::vector<double>, Span>> parameters;
  Span declared_at, target_span, attribute_span, path_span, interpolation_span;
};

enum class Interpolation { Linear, Smooth };

// A checked track.
struct Track {
  enum class Target { Camera, LightField, Uniform };
  enum class Path { Keys, Orbit, Circle, Lawnmower, Dolly };
  Target target = Target::Camera;
  int object = 0;         // the camera's or light field's id
  std::string attribute;  // camera key, translate/rotate/scale, or the uniform's name
  Path path = Path::Keys;
  Interpolation interpolation = Interpolation::Linear;
  struct Key {
    double time = 0;
    std::vector<double> value;
  };
  std::vector<Key> keys;  // strictly increasing times
  // Paths: progress runs from 0 at `start` to 1 at `start + duration` (eased when smooth).
  double start = 0, duration = 1;
  Vec3 center{0, 0, 0}, axis{0, 1, 0};
  double turns = 1, radius = 0, width = 0, height = 0, distance = 0;
  int rows = 2;
  // A path's camera as written: what the path moves from (its lens, its frame), so that evaluating
  // at any time gives the same camera whatever was evaluated before.
  Camera base;
  TrackSpec spec;  // as given: what to_toml writes back
  Span declared_at;
  std::string
      spec_text;  // the track as `--set` and messages name it: `camera0.focus_distance`, `orbit of camera0`
};

// The canonical frame of `camera` for an output of aspect ratio width/height (the look-at form's
// horizontal extent follows the aspect; the image-plane form ignores it).
CameraFrame camera_frame(const Camera& camera, double aspect);

// A light field's sampling and wrap: the one table's enums (modes/modes.def), spelt as it spells
// them (modes::name, modes::parse).
using Sampling = modes::Sampling;
using Wrap = modes::Wrap;
enum class ImportFormat { None, Stanford, Hci, Quilt, Grid };

std::string_view to_string(ImportFormat format);

struct LightFieldRef {
  std::string name;
  int id = 0;
  std::string path_text;       // as written in the file
  std::filesystem::path path;  // resolved against the scene file's folder
  ImportFormat format = ImportFormat::None;
  Sampling sampling = modes::Traits<Sampling>::default_value;
  Wrap wrap = modes::Traits<Wrap>::default_value;
  Mat4 transform = identity();  // local-to-world
  // The parts `translate`, `rotate` and `scale` gave (transform == t · r · s), which tracks of
  // them animate; nullopt when `transform` was written as a matrix.
  struct Parts {
    Mat4 t = identity(), r = identity(), s = identity();
  };
  std::optional<Parts> parts = Parts{};

  Span declared_at;
  Span name_span;
  Span path_span;  // the path value, for load errors
};

struct UniformValue {
  std::string name;
  std::vector<double> values;  // a scalar, or an array's elements (matrices column by column)
  bool is_bool = false;
  bool all_integers = false;  // every element was written as a TOML integer
  Span span;                  // the value
  Span key_span;
};

struct Scene {
  FileId file = 0;
  std::filesystem::path folder;  // relative paths are resolved against this
  std::vector<Camera> cameras;
  std::vector<LightFieldRef> lightfields;
  std::vector<UniformValue> uniforms;
  std::vector<Track> tracks;
  // `include_dirs`: folders a program's imports are looked for in, resolved against `folder`,
  // after the command line's and before LIGHTSHOP_INCLUDE_PATH's (docs/language.md, "Imports").
  std::vector<std::filesystem::path> include_dirs;

  const Camera* find_camera(std::string_view name) const;
  const LightFieldRef* find_lightfield(std::string_view name) const;
  const UniformValue* find_uniform(std::string_view name) const;
};

// Parses the scene text already added to `sources` as `file`; `path` is the scene file's path on
// disk (for resolving relative paths). Returns nullopt when there were errors (all reported).
std::optional<Scene> parse_scene(const SourceManager& sources, FileId file, const std::filesystem::path& path,
                                 DiagnosticList& diagnostics);

// At most this many `include_dirs` (each is looked in for every import that is not found sooner).
inline constexpr std::size_t kMaxIncludeDirs = 64;

// A scene file is a few kilobytes; larger files are refused before they are read.
inline constexpr std::size_t kMaxSceneBytes = 16u << 20;

// Reads `path` into `sources` and parses it. An unreadable file (missing, not a regular file, over
// kMaxSceneBytes) gives S0011 (with an empty span on a file entry that holds only the path).
std::optional<Scene> load_scene(const std::filesystem::path& path, SourceManager& sources,
                                DiagnosticList& diagnostics);

// What the compiler needs. `content` says what each light field holds (scene/contents.h has the
// light-field library's answer); without it every light field's content is Unknown, so
// `LiSampleLF` and `LiWarpRayLookup` arguments are not checked against it.
using ContentProbe = std::function<compiler::LightFieldContent(const LightFieldRef&)>;
compiler::SceneSymbols symbols(const Scene& scene, const ContentProbe& content = {});

// Why `values` (from `[uniforms]` or `--set`) cannot set uniform `u`, if they cannot: the wrong
// number of values; for LtBool uniforms a value other than true or false (1 or 0); for LtInt
// uniforms a value that is not an integer in LtInt's range (-2147483648 to 2147483647; 1.5 is not
// rounded, 2147483648 not wrapped); for the others a boolean (`given_as_bool`: the value was
// written `true`/`false`) or a number beyond a 32-bit float's range (1e39 would be infinite).
// `lsc --scene` and `lsrender` both ask this, so they agree (docs/language.md, "Limits").
std::optional<std::string> uniform_value_problem(const compiler::UniformInfo& u,
                                                 const std::vector<double>& values,
                                                 bool given_as_bool = false);

// The one check of a uniform's values, whatever sets them (a scene's `[uniforms]` against the
// program, `lsrender --set`, `lsc --scene`, the C API, the Python package, the live window):
// false with R0102 at `at`, and a note at the declaration, when uniform_value_problem says so.
bool check_uniform_value(const compiler::UniformInfo& u, const std::vector<double>& values, Span at,
                         DiagnosticList& diagnostics, bool given_as_bool = false);

// "the program has no uniform `NAME` (it declares: a, b)": what every entry point says of a
// uniform the program lacks (R0101).
std::string unknown_uniform_message(const compiler::ProgramInterface& interface, const std::string& name);

// A change to one camera of a loaded scene by its scene-file key (`lsrender --set CAMERA.KEY=VALUE`,
// the live window, Python's Renderer.set_camera, the C API's LiCameraSet...): refused (R0105) for
// a key the camera's form lacks (its form is kept: a look-at camera has no `focal_distance`), a
// value out of range, or a camera the change would make impossible; otherwise made. Unlike
// set_camera_attribute, the modeling call that builds a camera, it never changes the form.
struct CameraChangeProblem {
  bool at_key;  // the key is refused (else the value)
  std::string message;
};
std::optional<CameraChangeProblem> change_camera(Camera& camera, std::string_view key,
                                                 std::span<const double> values);
// The first of those checks alone: why `key` cannot be set on `camera`, if it cannot.
std::optional<std::string> camera_key_problem(const Camera& camera, std::string_view key);

// Limits of a scene's objects and the rule for their names, the same for a scene file and for
// the modeling API (C, Python): at most this many cameras and light fields; a name is an
// identifier the compiler accepts as a user name ("" when `name` may be used, else why not).
inline constexpr std::size_t kMaxCameras = 1024;
inline constexpr std::size_t kMaxLightFields = 1024;
std::string object_name_problem(std::string_view name);

// `rotate` in degrees: [x, y, z] Euler angles (R = Rz·Ry·Rx) or [angle, axis_x, axis_y, axis_z].
// nullopt for another count or a zero axis.
std::optional<Mat4> rotation(std::span<const double> degrees);

// The modeling API (the paper's LiAttributeCam / LiAttributeLF; the C API and the Python package
// use these): one attribute set from numbers. The names are the scene file's keys, plus
// `inverse_view_projection` for cameras (16 numbers, column-major as GL keeps them: the image plane
// becomes the host camera's near plane). Translate, rotate and scale apply on top of the current
// transform; `transform` (16, row-major) replaces it; `sampling` is 0 (nearest) or 1
// (quadralinear), `wrap` 0 (border), 1 (clamp) or 2 (repeat). Returns "" on success, else what is
// wrong, and then changes nothing.
std::string set_camera_attribute(Camera& camera, std::string_view attribute, std::span<const double> values);
std::string set_lightfield_attribute(LightFieldRef& lightfield, std::string_view attribute,
                                     std::span<const double> values);
// The names set_camera_attribute and set_lightfield_attribute accept.
const std::vector<std::string_view>& camera_attribute_names();
const std::vector<std::string_view>& lightfield_attribute_names();

// Scene TOML that parse_scene reads back as the same scene: cameras in their own form, transforms
// as 16 numbers, light-field paths relative to `folder` (where the file will be) when they can be.
std::string to_toml(const Scene& scene, const std::filesystem::path& folder);

}  // namespace lightshop::scene
