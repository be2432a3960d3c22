#pragma once
// What every backend binds the same way: `--set` values, `--camera`, uniform precedence, the
// cameras' shader form, the scene symbols a program is checked against and the light fields it
// loads. The GL renderer and the CPU renderer share these, so both mean one thing.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/import_files.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime::bindings {

using Overrides = std::vector<std::pair<std::string, std::vector<double>>>;

// `0.5`, `true`, `1,2,3`, `[1, 2, 3]`, `(1 2 3)`: 1 to 16 finite numbers within a 32-bit float's
// range (`1e39` is refused as `inf` is), separated by commas or spaces, with no element left out
// (`1,,3`), or one boolean. `problem` says why not (then `values` is empty).
struct ParsedValues {
  std::vector<double> values;
  bool is_bool = false;  // written `true` or `false`
  std::string problem;
};
ParsedValues parse_values(std::string text);

// Sets uniform `name` in `overrides`, replacing an earlier value.
void set_override(Overrides& overrides, const std::string& name, std::vector<double> values);

// A `--set NAME=VALUE`: the values, or nullopt with R0103/R0101/R0102 in `diagnostics`.
// `interface` is the current program's (nullptr: none yet, any name is accepted).
std::optional<std::vector<double>> uniform_text(SourceManager& sources,
                                                const compiler::ProgramInterface* interface,
                                                const std::string& name, const std::string& value,
                                                DiagnosticList& diagnostics);

// The loader a program's imports are read with, as lsc reads them: beside the importing file,
// then `include_dirs` (a tool's --include-dir), the scene's include_dirs, LIGHTSHOP_INCLUDE_PATH
// and the library (docs/language.md, "Imports").
std::unique_ptr<compiler::FileImportLoader> import_loader(
    const std::vector<std::filesystem::path>& include_dirs, const scene::Scene* scene);

// The paths of a program's files (CompileResult::files): what a watch watches.
std::vector<std::filesystem::path> file_paths(const SourceManager& sources, const std::vector<FileId>& files);

// A program file's text, read as lsc reads it (a regular file of at most 16 MiB): nullopt with
// E0005 in `diagnostics` for a larger one (the program's error, as the compiler reports it); an
// Error (R0202, exit status 2) for a file that cannot be read.
std::optional<std::string> read_program(SourceManager& sources, const std::filesystem::path& path,
                                        DiagnosticList& diagnostics);

// Values a host sets uniform `name` to (the C API, the Python package): by the rule `--set` applies,
// without the text. False with R0101 (a uniform the program lacks) or R0102 in `diagnostics`;
// `interface` nullptr: none yet, any name is accepted.
bool check_uniform_values(const compiler::ProgramInterface* interface, const std::string& name,
                          const std::vector<double>& values, DiagnosticList& diagnostics);

// The scene's camera with this name or integer id.
std::optional<int> camera_id(const scene::Scene& scene, const std::string& name_or_id);

// `--set CAMERA.KEY=VALUE` (`name` holds the dot): changes that camera of `scene` by its
// scene-file key. False with R0104 (no such camera) or R0105 (an attribute the camera lacks or a
// value it cannot take) in `diagnostics`.
bool set_camera_text(SourceManager& sources, scene::Scene& scene, const std::string& name,
                     const std::string& value, DiagnosticList& diagnostics);

// Camera slots a program reads -> the scene camera shown there (`--camera`).
using CameraBindings = std::map<int, int>;

// Every `--set NAME=VALUE` and `--set CAMERA.KEY=VALUE` of one command line, in order: uniforms
// into `overrides` (as uniform_text), camera attributes into `scene` (as set_camera_text), each
// changed camera checked as a whole once, after all of them, so values that only together make a
// camera that makes sense are taken. On an error nothing of the cameras changes. A camera the
// program (`interface`, through `camera_bindings`) never reads gets a warning, in `diagnostics`.
using Sets = std::vector<std::pair<std::string, std::string>>;
bool apply_sets(SourceManager& sources, scene::Scene& scene, const compiler::ProgramInterface* interface,
                const CameraBindings& camera_bindings, const Sets& sets, Overrides& overrides,
                DiagnosticList& diagnostics);

// `--camera NAME` or `--camera OLD=NAME` (after the program is loaded; `interface` nullptr when
// none is): the binding it adds, or false with R0104 in `diagnostics` when the scene has no such
// camera or the program reads several and the option does not say which one to replace.
bool bind_camera(SourceManager& sources, const scene::Scene& scene,
                 const compiler::ProgramInterface* interface, const std::string& spec,
                 CameraBindings& camera_bindings, DiagnosticList& diagnostics);

// The scene camera shown through the camera the program reads (its only one, else slot 0).
int view_camera(const compiler::ProgramInterface& interface, const CameraBindings& camera_bindings);

// A uniform's values: the program's default, then the scene's value, then the overrides (each
// only when it has the uniform's size); zeros when none applies.
std::vector<double> uniform_values(const compiler::UniformInfo& uniform, const scene::Scene* scene,
                                   const Overrides& overrides);

// LsCamera as the shader holds it, for camera slot `slot` of an output of `aspect` (width/height).
struct CameraUniform {
  float position[3], lower_left[3], right[3], up[3];
  float lens_size[2];
  float focal_distance;
  float lens_right[3], lens_up[3];
  float focal_scale;
};
CameraUniform camera_uniform(const scene::Scene* scene, int slot, const CameraBindings& camera_bindings,
                             double aspect);

// An integer uniform's value from a double (API callers may pass any): truncated toward zero, as
// LtInt(x) is, and clamped to the type's range.
int32_t integer_uniform(double value);

// The scene symbols a program is compiled against; `supplied` light fields say what they hold.
compiler::SceneSymbols program_symbols(const scene::Scene& scene,
                                       const std::map<int, lightfield::LightField>& supplied);

// Light field `id` as the scene says to load it (transparent black 1×1 where the scene has no
// such id). nullopt with R0004 in `diagnostics` when it does not load.
std::optional<lightfield::LightField> load_lightfield(const scene::Scene* scene, int id,
                                                      DiagnosticList& diagnostics);

// Why a program cannot read light field `lf`'s depth ("has no depth", "is a ray table: ..."), or
// "" when it can (R0008; docs/depth.md, "Depth in programs").
std::string depth_problem(const lightfield::LightField& lf);
// The note R0008 carries: where depth comes from.
inline constexpr const char* kDepthHelp =
    "depth comes from `lsfield synth` (exact), `lsfield depth SRC -o OUT.lsf` (estimated), a manifest's "
    "`depth` pattern or `lsfield import hci` (docs/depth.md)";

// Scene values must fit the uniforms they name (R0102 errors); names the program lacks are only
// warnings (R0101), since one scene may serve several programs. False on errors.
bool check_scene_uniforms(const scene::Scene& scene, const compiler::ProgramInterface& interface,
                          DiagnosticList& diagnostics, DiagnosticList& warnings);

// `name` in messages: "`cards`" or "#2".
std::string lightfield_name(const scene::Scene* scene, int id);

}  // namespace lightshop::runtime::bindings
