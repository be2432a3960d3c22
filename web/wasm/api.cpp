// The WebAssembly API of the compiler (docs/web.md): C functions that take UTF-8 strings and
// return JSON, wrapped for JavaScript by web/src/compiler.ts. Everything semantic is the same code
// the native tools and the language server run: compiler::compile and analyze, the scene parser,
// the ide layer (hover, completion, signature help, quick fixes) and the language server's
// UTF-16 positions (lsp::LineIndex), so that the page and an editor say the same things.
//
// Positions are LSP's: 0-based lines and UTF-16 columns, which is what a browser's strings and
// CodeMirror count in. Each returned string stays valid until the next call. The manifest
// parser's entry, ls_parse_manifest, is in manifest_api.cpp.
#include "api.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/ide/ide.h"
#include "lightshop/lsp/line_index.h"
#include "lightshop/runtime/camera_depth.h"
#include "lightshop/scene/animation.h"
#include "lightshop/scene/scene.h"

namespace {

using nlohmann::json;
namespace compiler = lightshop::compiler;
namespace ide = lightshop::ide;
namespace scene = lightshop::scene;
using lightshop::lsp::LineIndex;

constexpr const char* kProgramName = "program.lsl";
constexpr const char* kSceneName = "scene.toml";

}  // namespace

namespace lightshop::web {
const char* give(const json& j) {
  static std::string result;
  result = j.dump(-1, ' ', false, json::error_handler_t::replace);
  return result.c_str();
}
}  // namespace lightshop::web

namespace {

using lightshop::web::give;

// One compilation unit of the page: the program and (optionally) its scene, with the scene's
// symbols; `kinds` says what each light field holds once the page has loaded it.
struct Unit {
  lightshop::SourceManager sources;
  lightshop::FileId program = 0;
  std::optional<lightshop::FileId> scene_file;
  std::optional<scene::Scene> parsed;
  compiler::SceneSymbols symbols;
  lightshop::DiagnosticList scene_diagnostics;
  std::vector<LineIndex> lines;  // per file id

  Unit(const char* source, const char* scene_toml, const char* kinds_json) {
    program = sources.add(kProgramName, source ? source : "");
    if (scene_toml && *scene_toml) {
      scene_file = sources.add(kSceneName, scene_toml);
      parsed = scene::parse_scene(sources, *scene_file, kSceneName, scene_diagnostics);
      json kinds = json::parse(kinds_json ? kinds_json : "{}", nullptr, false);
      if (!kinds.is_object()) kinds = json::object();
      if (parsed)
        symbols = scene::symbols(*parsed, [&](const scene::LightFieldRef& ref) {
          auto it = kinds.find(ref.name);
          if (it == kinds.end() || !it->is_string()) return compiler::LightFieldContent::Unknown;
          if (*it == "raytable") return compiler::LightFieldContent::RayTable;
          if (*it == "color") return compiler::LightFieldContent::Color;
          return compiler::LightFieldContent::Unknown;
        });
    }
    for (size_t id = 0; id < sources.size(); ++id) lines.emplace_back(sources.file(id).text());
  }
  const compiler::SceneSymbols* scene_symbols() const { return parsed ? &symbols : nullptr; }
  compiler::CompileOptions options(bool check_only) const {
    compiler::CompileOptions o;
    o.target = compiler::Target::GlslEs300;
    o.scene = scene_symbols();
    o.validate = false;
    o.check_only = check_only;
    o.line_directives = !check_only;
    return o;
  }
  json position(lightshop::FileId file, uint32_t offset) const {
    auto p = lines.at(file).position(offset);
    return {{"line", p.line}, {"character", p.character}};
  }
  json range(const lightshop::Span& span) const {
    lightshop::FileId file = span.file < sources.size() ? span.file : program;
    return {{"file", file == program ? "program" : "scene"},
            {"from", position(file, span.begin)},
            {"to", position(file, span.end)}};
  }
  uint32_t offset(int line, int character) const {
    return lines.at(program).offset(
        {static_cast<uint32_t>(std::max(line, 0)), static_cast<uint32_t>(std::max(character, 0))});
  }
};

const char* severity_name(lightshop::Severity s) {
  switch (s) {
    case lightshop::Severity::Error:
      return "error";
    case lightshop::Severity::Warning:
      return "warning";
  }
  return "error";
}

json diagnostics_json(const Unit& unit, const std::vector<lightshop::Diagnostic>& diagnostics,
                      const ide::Analysis* analysis) {
  json out = json::array();
  for (const lightshop::Diagnostic& d : diagnostics) {
    json j = unit.range(d.span);
    j["severity"] = severity_name(d.severity);
    j["code"] = d.code;
    j["message"] = d.message;
    json notes = json::array();
    for (const lightshop::DiagnosticNote& n : d.notes) {
      json jn = {{"message", n.message}};
      if (n.has_span) jn["range"] = unit.range(n.span);
      notes.push_back(jn);
    }
    j["notes"] = notes;
    json fixes = json::array();
    if (analysis && d.span.file == unit.program) {
      const lightshop::SourceFile& file = unit.sources.file(unit.program);
      for (const ide::QuickFix& fix :
           ide::quick_fixes(*analysis, file, unit.program, d.span.begin, d.span.end)) {
        if (fix.diagnostic_code != d.code || fix.diagnostic_span.begin != d.span.begin) continue;
        json edits = json::array();
        for (const ide::TextEdit& e : fix.edits) {
          json je = unit.range(e.range);
          je["text"] = e.text;
          edits.push_back(je);
        }
        fixes.push_back({{"title", fix.title}, {"edits", edits}});
      }
    }
    j["fixes"] = fixes;
    out.push_back(j);
  }
  return out;
}

// The layout of a light field as JSON: {sampling, wrap, identity, volume, sphere, decode}.
json layout_object(const compiler::LightFieldLayout& l) {
  return {{"sampling", l.sampling}, {"wrap", l.wrap},     {"identity", l.identity},
          {"volume", l.volume},     {"sphere", l.sphere}, {"decode", l.decode}};
}

// `{"ID": layout, ...}`: how the page stores each light field (renderer.ts, Renderer.layouts()),
// for CompileOptions::lightfield_layouts. Entries that are not objects are left out.
std::map<int, compiler::LightFieldLayout> parse_layouts(const char* layouts_json) {
  std::map<int, compiler::LightFieldLayout> layouts;
  json j = json::parse(layouts_json ? layouts_json : "{}", nullptr, false);
  if (!j.is_object()) return layouts;
  for (auto entry = j.begin(); entry != j.end(); ++entry) {
    const std::string& key = entry.key();
    const json& value = entry.value();
    if (!value.is_object() || key.empty() || key.size() > 4 ||
        key.find_first_not_of("0123456789") != std::string::npos)
      continue;
    // Read without exceptions (the wasm build ignores them): a value of another type is the default.
    auto number = [&](const char* name, int otherwise) {
      auto it = value.find(name);
      return it != value.end() && it->is_number_integer() ? it->get<int>() : otherwise;
    };
    auto flag = [&](const char* name, bool otherwise) {
      auto it = value.find(name);
      return it != value.end() && it->is_boolean() ? it->get<bool>() : otherwise;
    };
    compiler::LightFieldLayout& l = layouts[std::stoi(key)];
    l.sampling = number("sampling", 1) == 0 ? 0 : 1;
    l.wrap = std::clamp(number("wrap", 0), 0, 2);
    l.identity = flag("identity", true);
    l.volume = flag("volume", false);
    l.sphere = flag("sphere", false);
    l.decode = std::clamp(number("decode", 0), 0, 2);
  }
  return layouts;
}

// The interface as lsc writes it, with the layouts the text was written for.
json interface_object(const compiler::ProgramInterface& iface) {
  json j = json::parse(compiler::interface_json(iface), nullptr, false);
  if (j.is_discarded()) return json::object();
  json layouts = json::object();
  for (const auto& [id, layout] : iface.lightfield_layouts)
    layouts[std::to_string(id)] = layout_object(layout);
  j["lightfield_layouts"] = layouts;
  return j;
}

json vec(const std::array<double, 3>& v) {
  return json::array({v[0], v[1], v[2]});
}

}  // namespace

extern "C" {

const char* ls_version() {
  return compiler::version().data();
}

// {ok, glsl, diagnostics, interface}: the program compiled for WebGL2 (`#version 300 es`), for
// the light fields as the page stores them (`layouts`, CompileOptions::lightfield_layouts, as the
// native runtime compiles): the text the page links is the compiler's, unchanged. Diagnostics
// come from the scene (its own errors) and the program; each carries the quick fixes the ide
// layer offers for it. `display_rays` non-zero: every pixel's ray is a lenticular panel's subpixel's
// (CompileOptions::display_rays, as lsrender --display compiles; the page binds the calibration).
const char* ls_compile(const char* source, const char* scene_toml, const char* kinds_json,
                       const char* layouts_json, int display_rays) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::CompileOptions options = unit.options(false);
  options.lightfield_layouts = parse_layouts(layouts_json);
  options.display_rays = display_rays != 0;
  compiler::CompileResult result = compiler::compile(unit.sources, unit.program, options);
  std::vector<lightshop::Diagnostic> all = unit.scene_diagnostics.all();
  all.insert(all.end(), result.diagnostics.all().begin(), result.diagnostics.all().end());
  std::optional<compiler::Analysis> analysis;
  if (!all.empty()) analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  json j;
  j["ok"] = result.ok && !unit.scene_diagnostics.has_errors();
  j["glsl"] = result.glsl;
  j["diagnostics"] = diagnostics_json(unit, all, analysis ? &*analysis : nullptr);
  j["interface"] = result.ok ? interface_object(result.interface) : json(nullptr);
  return give(j);
}

// Turns the WebGL compiler's info log for the program's shader into diagnostics at the program's
// lines (compiler::map_driver_log, as lsrender does with a desktop driver's log).
const char* ls_map_driver_log(const char* source, const char* log) {
  Unit unit(source, nullptr, nullptr);
  lightshop::DiagnosticList mapped = compiler::map_driver_log(log ? log : "", unit.sources, unit.program);
  return give(diagnostics_json(unit, mapped.all(), nullptr));
}

const char* ls_hover(const char* source, const char* scene_toml, const char* kinds_json, int line,
                     int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  auto h = ide::hover(analysis, unit.sources.file(unit.program), unit.offset(line, character),
                      unit.scene_symbols());
  if (!h) return give(nullptr);
  json j = unit.range(h->range);
  j["markdown"] = h->markdown;
  return give(j);
}

const char* ls_complete(const char* source, const char* scene_toml, const char* kinds_json, int line,
                        int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  ide::Completion c = ide::complete(analysis, unit.sources.file(unit.program), unit.offset(line, character),
                                    unit.scene_symbols());
  static const char* kKinds[] = {"keyword",  "type",      "function", "variable",
                                 "constant", "parameter", "field",    "scene"};
  json items = json::array();
  for (const ide::CompletionItem& item : c.items)
    items.push_back({{"label", item.label},
                     {"kind", kKinds[static_cast<int>(item.kind)]},
                     {"detail", item.detail},
                     {"documentation", item.documentation},
                     {"sortText", item.sort_text}});
  json j = unit.range(c.replace);
  j["items"] = items;
  return give(j);
}

const char* ls_signature_help(const char* source, const char* scene_toml, const char* kinds_json, int line,
                              int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  auto help = ide::signature_help(analysis, unit.sources.file(unit.program), unit.offset(line, character));
  if (!help) return give(nullptr);
  json signatures = json::array();
  for (const ide::Signature& s : help->signatures) {
    json params = json::array();
    for (const ide::SignatureParameter& p : s.parameters) params.push_back({p.label_begin, p.label_end});
    signatures.push_back({{"label", s.label}, {"documentation", s.documentation}, {"parameters", params}});
  }
  return give({{"signatures", signatures},
               {"activeSignature", help->active_signature},
               {"activeParameter", help->active_parameter}});
}

// The scene as the renderer needs it at time `time` (seconds, LiTime()): its tracks evaluated
// there by scene::animate (the evaluator of lsrender --time and --frames), then every camera in
// the canonical frame for an output of aspect ratio `aspect` (scene::camera_frame, as lsrender
// computes it), the light fields with their sampling, wrap and transform, the [uniforms] values,
// and how many tracks there are and when the last ends. {ok, diagnostics, scene}.
const char* ls_scene(const char* scene_toml, double aspect, double time) {
  Unit unit("", scene_toml, nullptr);
  lightshop::DiagnosticList diagnostics = unit.scene_diagnostics;
  if (unit.parsed && !unit.parsed->tracks.empty()) {
    if (std::optional<scene::TrackProblem> problem = scene::animate(*unit.parsed, time)) {
      diagnostics.error(problem->code, problem->at, problem->message);
      unit.parsed.reset();
    }
  }
  json j;
  j["ok"] = unit.parsed.has_value();
  j["diagnostics"] = diagnostics_json(unit, diagnostics.all(), nullptr);
  if (!unit.parsed) return give(j);
  const scene::Scene& s = *unit.parsed;
  json cameras = json::array();
  for (const scene::Camera& c : s.cameras) {
    scene::CameraFrame f = scene::camera_frame(c, aspect);
    cameras.push_back({{"name", c.name},
                       {"id", c.id},
                       {"position", vec(f.position)},
                       {"lowerLeft", vec(f.lower_left)},
                       {"right", vec(f.right)},
                       {"up", vec(f.up)},
                       {"lensSize", json::array({f.lens_width, f.lens_height})},
                       {"focalDistance", f.focal_distance}});
  }
  json lightfields = json::array();
  for (const scene::LightFieldRef& l : s.lightfields) {
    lightfields.push_back({{"name", l.name},
                           {"id", l.id},
                           {"path", l.path_text},
                           {"format", scene::to_string(l.format)},
                           {"sampling", l.sampling == scene::Sampling::Nearest ? 0 : 1},
                           {"wrap", static_cast<int>(l.wrap)},
                           {"transform", l.transform},
                           {"identity", l.transform == scene::identity()},
                           {"pathRange", unit.range(l.path_span)}});
  }
  json uniforms = json::object();
  for (const scene::UniformValue& u : s.uniforms) uniforms[u.name] = u.values;
  j["scene"] = {{"cameras", cameras},
                {"lightfields", lightfields},
                {"uniforms", uniforms},
                {"tracks", s.tracks.size()},
                {"animationEnd", scene::animation_end(s)}};
  return give(j);
}

// Click to focus (docs/web.md): the focal distance, along the camera's axis, that puts the point
// at `depth` along the centre ray through pixel (x, y), from the lower left, of a width × height
// output on the focal plane; the camera given by its frame as ls_scene gives it (position, lower
// left, right, up). lightshop::runtime::CameraDepth::focal_distance, the live window's.
double ls_focal_distance(double px, double py, double pz, double lx, double ly, double lz, double rx,
                         double ry, double rz, double ux, double uy, double uz, int width, int height, int x,
                         int y, double depth) {
  scene::CameraFrame f;
  f.position = {px, py, pz};
  f.lower_left = {lx, ly, lz};
  f.right = {rx, ry, rz};
  f.up = {ux, uy, uz};
  return lightshop::runtime::CameraDepth::focal_distance(f, width, height, x, y, depth);
}

}  // extern "C"
