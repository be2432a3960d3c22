#pragma once
// What every backend binds the same way: `--set` values, `--camera`, uniform precedence, the
// cameras' shader form, the scene symbols a program is checked against and the light fields it
// loads. The GL renderer and the CPU renderer share these, so both mean one thing.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/scene/scene.h"

namespace lightshop::runtime::bindings {

using Overrides = std::vector<std::pair<std::string, std::vector<double>>>;

// `0.5`, `true`, `1,2,3`, `[1, 2, 3]`, `(1 2 3)`.
std::optional<std::vector<double>> parse_values(std::string text, bool& is_bool);

// A `--set NAME=VALUE`: the values, or nullopt with R0103/R0101/R0102 in `diagnostics`.
// `interface` is the current program's (nullptr: none yet, any name is accepted).
std::optional<std::vector<double>> uniform_text(SourceManager& sources,
                                                const compiler::ProgramInterface* interface,
                                                const std::string& name, const std::string& value,
                                                DiagnosticList& diagnostics);

// The scene's camera with this name or integer id.
std::optional<int> camera_id(const scene::Scene& scene, const std::string& name_or_id);

// `--set CAMERA.KEY=VALUE` (`name` holds the dot): changes that camera of `scene` by its
// scene-file key. False with R0104 (no such camera) or R0105 (an attribute the camera lacks or a
// value it cannot take) in `diagnostics`.
bool set_camera_text(SourceManager& sources, scene::Scene& scene, const std::string& name,
                     const std::string& value, DiagnosticList& diagnostics);

// Camera slots a program reads -> the scene camera shown there (`--camera`).
using CameraBindings = std::map<int, int>;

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

// Why a program cannot read light field `lf`'s depth ("has no depth", "is sphere-plane: ..."), or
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
