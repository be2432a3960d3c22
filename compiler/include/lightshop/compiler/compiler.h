#pragma once
// The compiler library's entry point: LightShop source in, GLSL (or SPIR-V) and diagnostics out.
// Pure C++: no GL, no file system. glslang validates every text before it is returned.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lightshop/compiler/imports.h"
#include "lightshop/compiler/scene_symbols.h"
#include "lightshop/compiler/shape/interface.h"
#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/diagnostics/source.h"
#include "lightshop/stdlib/snippets.h"

namespace lightshop::compiler {

enum class Target { Glsl330, Glsl450, GlslEs300, SpirV };

// "glsl330" | "glsl450" | "glsles300" | "spirv"
std::optional<Target> parse_target(std::string_view name);
std::string_view target_name(Target target);

// How a runtime stores and samples a light field (docs/glsl-interface.md, "Specialisation").
using LightFieldLayout = stdlib::LightFieldLayout;

// Where a program with loops puts its loop status (docs/glsl-interface.md, "Loop status").
//   Attachment: `ls_loop_status_out`, output location 1, one status per pixel; the runtime's own
//     framebuffer has an R32I attachment for it. Every target.
//   StorageBuffer: the block `ls_loop_status_block` at storage-buffer binding
//     kLoopStatusBinding, for drawing into a framebuffer that is not the runtime's (a host
//     engine's, whose draw buffer 1 is GL_NONE or its own). GLSL 4.50 and SPIR-V only: glslang
//     rejects it for the other targets, an internal error.
enum class LoopStatusOutput { Attachment, StorageBuffer };
inline constexpr int kLoopStatusBinding = 0;

struct CompileOptions {
  Target target = Target::Glsl450;
  LoopStatusOutput loop_status = LoopStatusOutput::Attachment;
  const SceneSymbols* scene = nullptr;  // when set, scene names and constant ids are checked
  // Finds and reads the files the program imports (imports.h). Without one, an `import` is
  // E0700: the program was given as text alone.
  ImportLoader* imports = nullptr;
  bool line_directives = true;  // emit `#line` so driver messages map to LightShop lines
  bool validate = true;         // run glslang over the output (an internal error if it fails)
  bool check_only = false;      // stop after checking
  // E0501, loops one after another and nested (docs/language.md). Off only to measure what a
  // driver does past the limit (bench/budget_bench); lsc, lsrender and the runtime keep it on.
  bool loop_limits = true;
  // By light-field id: how the runtime stores each light field, so that the text is written for
  // it (Tint's writer options). Light fields without an entry are sampled through their uniforms.
  // glslang validates the text as written: what the driver compiles is exactly what was checked.
  std::map<int, LightFieldLayout> lightfield_layouts;
  // Rays for a lenticular display (docs/quilts.md, "The panel render"): the lens of one camera
  // slot moves per pixel to the view of the subpixel being drawn, from the `ls_display_*`
  // uniforms the runtime sets (docs/glsl-interface.md, "Display rays"). Off, the text is the
  // same as without the option.
  bool display_rays = false;
  // Per-pixel depth out (docs/glsl-interface.md, "Depth out"): main() also writes gl_FragDepth,
  // the nearest depth in front of the camera that the ray LiGetRay(camera, pixel, (0, 0)) meets in
  // these light fields (read as LiSampleDepth reads it, so each counts as one the program reads
  // the depth of), projected by `uniform mat4 ls_depth_view_projection` (world to clip space, the
  // host's) into the depth range; where it meets none, the fragment's own depth. For hosts that
  // occlude per pixel (the C API's LiDepthWrite).
  struct DepthOutput {
    int camera = 0;
    std::vector<int> lightfields;
    bool operator==(const DepthOutput&) const = default;
  };
  std::optional<DepthOutput> depth_output;
};

// Design metadata of a uniform, written after its declarator as in OSL:
// `uniform LtFloat focus = 1.0 [[ float min = 0, float max = 4, string label = "Focus" ]];`
// (docs/language.md, "Design metadata"). It changes nothing in the generated code: it tells a
// window which control to show. Every field is optional.
struct UniformMetadata {
  std::optional<double> min, max;  // per component for vectors
  std::optional<double> step;      // increment of a drag or a slider
  std::string label;               // shown instead of the name
  std::string help;                // a tooltip
  std::string widget;              // "slider" | "number" | "color" | "" (chosen by the type)
  bool empty() const { return !min && !max && !step && label.empty() && help.empty() && widget.empty(); }
};

// The metadata names the language knows, with their types and documentation (one table: the
// checker, the language server's completion and hover, and the docs read it).
struct MetadataKey {
  std::string_view type;  // "float" | "string"
  std::string_view name;  // "min"
  std::string_view doc;
};
const std::vector<MetadataKey>& metadata_keys();
// The values `string widget` takes, with what each shows.
const std::vector<std::pair<std::string_view, std::string_view>>& metadata_widgets();

// A user `uniform`: what a runtime needs to set it.
struct UniformInfo {
  std::string name;       // LightShop name (what scene files and --set use)
  std::string glsl_name;  // name in the generated GLSL
  std::string type;       // LightShop type name: "LtFloat", "LtVec3", ...
  int components = 1;     // scalars in the value (LtMat4: 16, column-major)
  bool is_integer = false;
  bool is_bool = false;
  std::vector<double> default_value;  // empty when the declaration has no default
  bool is_color = false;              // declared LtColor, or `string widget = "color"`
  UniformMetadata metadata;
  Span declared_at;
  // Whether the program reads it anywhere: a value set for one it never reads changes nothing
  // (a warning where a value is set, R0101).
  bool read = true;
};

// Loops (docs/language.md, "Loops and their limit"), the same on every driver. In one pixel,
// every loop statement may run at most kLoopIterationLimit iterations (counted over all the
// times it starts), and all loops together at most kLoopPassLimit passes (a pass is one
// iteration, or two for a light loop: one with no loop inside whose body weighs less than
// kHeavyLoopBody units of the complexity estimate; the pass that ends a loop counts). The
// iteration or pass past a limit ends the pixel's program and the render is an error naming
// the loop. Programs with loops write a status per pixel to `ls_loop_status_out` (output
// location 1): 0 when every loop finished, else loop_status_code() of the first that did not.
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
inline constexpr int kLoopIterationLimit = 100000;
// Below llvmpipe's 65 535 (which it enforces silently, for all loops of a shader together).
inline constexpr int kLoopPassLimit = 65000;
#else
// The fuzz build (docs/fuzzing.md, "Limits in the fuzz build") stops loops a hundred times
// sooner, so that an input whose loops run to their limit costs milliseconds, not a second: the
// paths that stop a loop are the same, only reached sooner.
inline constexpr int kLoopIterationLimit = 1000;
inline constexpr int kLoopPassLimit = 650;
#endif
// A loop body (condition and step included, every call inlined) of at least this many units of
// the complexity estimate is heavy: a loop with no loop inside makes two iterations a pass only
// when its body is lighter. Any LiSampleLF or LiWarpRayLookup weighs this much.
inline constexpr int64_t kHeavyLoopBody = 1000;
enum class LoopStop {
  Limit,   // the loop reached kLoopIterationLimit
  Passes,  // the pixel's loops reached kLoopPassLimit, in a pass of this loop
};
inline int loop_status_code(int loop, LoopStop why) {
  return 2 * loop + (why == LoopStop::Limit ? 1 : 2);
}
// What a stopped loop is told: "this loop did not finish within 100000 iterations, …".
inline std::string loop_stop_message(LoopStop why) {
  if (why == LoopStop::Limit)
    return "this loop did not finish within " + std::to_string(kLoopIterationLimit) +
           " iterations, the limit for a loop in one pixel";
  return "the loops of this pixel did not finish within " + std::to_string(kLoopPassLimit) +
         " passes in all, the limit for one pixel (this loop made the last)";
}
// The loop (an index into ProgramInterface::loops) and reason behind a non-zero status.
inline std::pair<int, LoopStop> decode_loop_status(int status) {
  return {(status - 1) / 2, (status - 1) % 2 == 0 ? LoopStop::Limit : LoopStop::Passes};
}

// The complexity budget (docs/language.md, "Complexity budget"): a program whose estimate, in
// units once every call is inlined, exceeds it is error E0500 before any driver sees it.
inline constexpr int64_t kComplexityBudget = 400'000;
// Loops one after another and nested (docs/language.md): once every call is inlined, at most this
// many loops with no loop inside run outside every loop, and loops nest at most this deep; past
// either it is error E0501 before any driver sees the program.
inline constexpr int64_t kLoopsInSequenceLimit = 12;
inline constexpr int kLoopNestingLimit = 12;
// Calls nested (docs/language.md, "Limits"): at most this many functions are active at once,
// `main` included; past it is error E0502 before any backend runs the program. GL drivers inline
// every call into its caller, one level at a time (Mesa took gigabytes for a chain of 3 000),
// and the reference interpreter recurses on its stack per call.
inline constexpr int kCallDepthLimit = 64;
// The scalars (an LtVec3 is three, an LtMat4 16, an LtRay six) that a pixel's variables hold at
// once: the globals, and along the deepest chain of calls every parameter and local of each
// function (an array counts all its elements); past it is error E0503 before any backend runs the
// program. A GL driver keeps them per pixel in registers and scratch memory, and a huge array
// (`LtMat4 a[65536]`, 4 MiB a pixel) made drivers run out of memory after minutes.
inline constexpr int64_t kVariableScalarLimit = 16384;

struct ProgramInterface {
  std::vector<UniformInfo> uniforms;
  std::vector<Span> loops;  // every loop statement emitted, by its status index
  LoopStatusOutput loop_status = LoopStatusOutput::Attachment;  // where `loops` report (as compiled)
  // Target::SpirV only: each uniform's explicit location and each sampler's binding, by GLSL
  // name (a SPIR-V module has no names for a host to look up).
  std::map<std::string, int> spirv_locations;
  std::map<std::string, int> spirv_bindings;
  std::vector<int> cameras_used;      // ids whose ls_cameras entries are read
  std::vector<int> lightfields_used;  // ids whose ls_lightfield_K / ls_lf_tex_K are declared
  // Ids whose depth texture ls_lf_depth_K is declared (LiSampleDepth; docs/glsl-interface.md,
  // "Depth"): each is also in lightfields_used, and must have depth when bound.
  std::vector<int> lightfields_depth;
  // The layouts the text was written for (CompileOptions::lightfield_layouts, for the light fields
  // used): a runtime must store each light field so; one without an entry as a 2D array of texels
  // that need no decoding.
  std::map<int, LightFieldLayout> lightfield_layouts;
  int num_cameras = 1;     // size of ls_cameras[]
  int64_t complexity = 0;  // the estimate the budget was checked against, in units
  bool uses_time = false;
  bool uses_resolution = false;
  bool uses_mouse = false;
  bool uses_keys = false;
  // LiFrameIndex() or LiFrameCount(): the program is refined by averaging frames
  // (docs/language.md, "Progressive refinement").
  bool uses_frame = false;
};

struct CompileResult {
  bool ok = false;
  std::string glsl;             // empty on failure; for SpirV, the GLSL the module was made from
  std::vector<uint32_t> spirv;  // only for Target::SpirV
  ProgramInterface interface;
  DiagnosticList diagnostics;
  // Every file the program reads: `file` first, then each file it imports, once, in the order
  // first imported. The `#line` directives name files[i] as source string i + 1; `lsc --deps`
  // lists them so. Filled as far as loading got, also on failure.
  std::vector<FileId> files;
};

// Compiles the file `file` of `sources`; the files it imports (options.imports) are added to
// `sources`. Diagnostics refer to `sources` (a scene file's spans may appear in notes when
// options.scene carries them).
CompileResult compile(SourceManager& sources, FileId file, const CompileOptions& options);

// Turns a GL driver's compile or link log for a shader made from `files` (CompileResult::files,
// the program's own first) into diagnostics at the LightShop lines: the generated code's
// `#line L S` directives make source string S the lines of files[S - 1]. Understands Mesa's
// `0:12(5): error: ...`, glslang's `ERROR: 1:12: ...` and `1(12) : error ...` forms; other lines
// become notes of one E9001 diagnostic.
DiagnosticList map_driver_log(const std::string& log, const SourceManager& sources,
                              const std::vector<FileId>& files);
inline DiagnosticList map_driver_log(const std::string& log, const SourceManager& sources, FileId file) {
  return map_driver_log(log, sources, std::vector<FileId>{file});
}

// Interface reflection as JSON (`lsc --interface`), and the shape that JSON is written from
// (shape/interface.def, from which the page's TypeScript is generated too).
shape::ProgramInterface interface_shape(const ProgramInterface& interface);
std::string interface_json(const ProgramInterface& interface);

std::string_view version();

}  // namespace lightshop::compiler
