// The WebAssembly API of the compiler (docs/web.md): C functions that take UTF-8 strings and
// return JSON, wrapped for JavaScript by web/src/compiler.ts. Everything semantic is the same code
// the native tools and the language server run: compiler::compile and analyze, the scene parser,
// the ide layer (hover, completion, signature help, quick fixes) and the language server's
// UTF-16 positions (lsp::LineIndex), so that the page and an editor say the same things.
//
// Positions are LSP's: 0-based lines and UTF-16 columns, which is what a browser's strings and
// CodeMirror count in. Each returned string stays valid until the next call. The manifest
// parser's entry, ls_parse_manifest, is in manifest_api.cpp.
#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "api_write.h"
#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/vocabulary.h"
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
namespace modes = lightshop::modes;
using lightshop::lsp::LineIndex;

constexpr const char* kProgramName = "program.lsl";
constexpr const char* kSceneName = "scene.toml";

}  // namespace

namespace lightshop::web {
const char* give_json(const json& j) {
  static std::string result;
  result = j.dump(-1, ' ', false, json::error_handler_t::replace);
  return result.c_str();
}
}  // namespace lightshop::web

namespace {

using lightshop::web::give;
namespace shape = lightshop::shape;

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
          std::optional<modes::Content> content = modes::parse<modes::Content>(it->get<std::string>());
          if (!content) return compiler::LightFieldContent::Unknown;
          return *content == modes::Content::ray_table ? compiler::LightFieldContent::RayTable
                                                       : compiler::LightFieldContent::Color;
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
  shape::Position position(lightshop::FileId file, uint32_t offset) const {
    auto p = lines.at(file).position(offset);
    return {p.line, p.character};
  }
  shape::Range range(const lightshop::Span& span) const {
    lightshop::FileId file = span.file < sources.size() ? span.file : program;
    return {file == program ? shape::SourceFile::program : shape::SourceFile::scene,
            position(file, span.begin), position(file, span.end)};
  }
  // `span`'s range as the start of a shape that extends Range (a diagnostic, a hover, ...).
  template <class T>
  T at(const lightshop::Span& span) const {
    shape::Range r = range(span);
    T out;
    out.file = r.file;
    out.from = r.from;
    out.to = r.to;
    return out;
  }
  uint32_t offset(int line, int character) const {
    return lines.at(program).offset(
        {static_cast<uint32_t>(std::max(line, 0)), static_cast<uint32_t>(std::max(character, 0))});
  }
};

shape::Severity severity_of(lightshop::Severity s) {
  switch (s) {
    case lightshop::Severity::Error:
      return shape::Severity::error;
    case lightshop::Severity::Warning:
      return shape::Severity::warning;
  }
  return shape::Severity::error;
}

std::vector<shape::Diagnostic> diagnostics_shape(const Unit& unit,
                                                 const std::vector<lightshop::Diagnostic>& diagnostics,
                                                 const ide::Analysis* analysis) {
  std::vector<shape::Diagnostic> out;
  for (const lightshop::Diagnostic& d : diagnostics) {
    auto j = unit.at<shape::Diagnostic>(d.span);
    j.severity = severity_of(d.severity);
    j.code = d.code;
    j.message = d.message;
    for (const lightshop::DiagnosticNote& n : d.notes) {
      shape::Note note{n.message, std::nullopt};
      if (n.has_span) note.range = unit.range(n.span);
      j.notes.push_back(note);
    }
    if (analysis && d.span.file == unit.program) {
      const lightshop::SourceFile& file = unit.sources.file(unit.program);
      for (const ide::QuickFix& fix :
           ide::quick_fixes(*analysis, file, unit.program, d.span.begin, d.span.end)) {
        if (fix.diagnostic_code != d.code || fix.diagnostic_span.begin != d.span.begin) continue;
        shape::QuickFix quick_fix{fix.title, {}};
        for (const ide::TextEdit& e : fix.edits) {
          auto edit = unit.at<shape::Edit>(e.range);
          edit.text = e.text;
          quick_fix.edits.push_back(edit);
        }
        j.fixes.push_back(quick_fix);
      }
    }
    out.push_back(j);
  }
  return out;
}

// The layout of a light field as the page reads it.
shape::LightFieldLayout layout_shape(const compiler::LightFieldLayout& l) {
  return {modes::value(l.sampling), modes::value(l.wrap), l.identity, l.volume, l.sphere,
          modes::value(l.decode)};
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
    // A number outside the table is the mode's default.
    auto mode = [&]<class E>(const char* name, E otherwise) {
      return modes::from_value<E>(number(name, modes::value(otherwise))).value_or(otherwise);
    };
    l.sampling = mode("sampling", modes::Traits<modes::Sampling>::default_value);
    l.wrap = mode("wrap", modes::Traits<modes::Wrap>::default_value);
    l.identity = flag("identity", true);
    l.volume = flag("volume", false);
    l.sphere = flag("sphere", false);
    l.decode = mode("decode", modes::Decode::none);
  }
  return layouts;
}

// The interface as lsc writes it, with the layouts the text was written for.
shape::ProgramInterface page_interface(const compiler::ProgramInterface& iface) {
  shape::ProgramInterface out = compiler::interface_shape(iface);
  out.lightfield_layouts.emplace();
  for (const auto& [id, layout] : iface.lightfield_layouts)
    (*out.lightfield_layouts)[std::to_string(id)] = layout_shape(layout);
  return out;
}

shape::CompletionKind completion_kind(ide::CompletionKind kind) {
  static const shape::CompletionKind kinds[] = {
      shape::CompletionKind::keyword,  shape::CompletionKind::type,     shape::CompletionKind::function,
      shape::CompletionKind::variable, shape::CompletionKind::constant, shape::CompletionKind::parameter,
      shape::CompletionKind::field,    shape::CompletionKind::scene};
  return kinds[static_cast<int>(kind)];
}

}  // namespace

extern "C" {

const char* ls_version() {
  return compiler::version().data();
}

// The language's words (vocabulary.def), as the lexer knows them: what the editor highlights.
const char* ls_vocabulary() {
  shape::Vocabulary v;
  v.keywords = compiler::keywords();
  v.reservedKeywords = compiler::reserved_keywords();
  v.types = compiler::type_names();
  for (const std::string& name : compiler::lexer_type_names())
    if (std::find(v.types.begin(), v.types.end(), name) == v.types.end()) v.otherTypes.push_back(name);
  for (const compiler::ReservedPrefix& p : compiler::reserved_prefixes())
    v.reservedPrefixes.push_back({std::string(p.text), p.capital});
  return give<&ls_vocabulary>(v);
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
  shape::CompileResult j;
  j.ok = result.ok && !unit.scene_diagnostics.has_errors();
  j.glsl = result.glsl;
  j.diagnostics = diagnostics_shape(unit, all, analysis ? &*analysis : nullptr);
  if (result.ok) j.program_interface = page_interface(result.interface);
  return give<&ls_compile>(j);
}

// Turns the WebGL compiler's info log for the program's shader into diagnostics at the program's
// lines (compiler::map_driver_log, as lsrender does with a desktop driver's log).
const char* ls_map_driver_log(const char* source, const char* log) {
  Unit unit(source, nullptr, nullptr);
  lightshop::DiagnosticList mapped = compiler::map_driver_log(log ? log : "", unit.sources, unit.program);
  return give<&ls_map_driver_log>(diagnostics_shape(unit, mapped.all(), nullptr));
}

const char* ls_hover(const char* source, const char* scene_toml, const char* kinds_json, int line,
                     int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  auto h = ide::hover(analysis, unit.sources.file(unit.program), unit.offset(line, character),
                      unit.scene_symbols());
  if (!h) return give<&ls_hover>(std::nullopt);
  auto j = unit.at<shape::Hover>(h->range);
  j.markdown = h->markdown;
  return give<&ls_hover>(j);
}

const char* ls_complete(const char* source, const char* scene_toml, const char* kinds_json, int line,
                        int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  ide::Completion c = ide::complete(analysis, unit.sources.file(unit.program), unit.offset(line, character),
                                    unit.scene_symbols());
  auto j = unit.at<shape::Completion>(c.replace);
  for (const ide::CompletionItem& item : c.items)
    j.items.push_back(
        {item.label, completion_kind(item.kind), item.detail, item.documentation, item.sort_text});
  return give<&ls_complete>(j);
}

const char* ls_signature_help(const char* source, const char* scene_toml, const char* kinds_json, int line,
                              int character) {
  Unit unit(source, scene_toml, kinds_json);
  compiler::Analysis analysis = compiler::analyze(unit.sources, unit.program, unit.options(true));
  auto help = ide::signature_help(analysis, unit.sources.file(unit.program), unit.offset(line, character));
  if (!help) return give<&ls_signature_help>(std::nullopt);
  shape::SignatureHelp j;
  for (const ide::Signature& s : help->signatures) {
    shape::Signature signature{s.label, s.documentation, {}};
    for (const ide::SignatureParameter& p : s.parameters)
      signature.parameters.push_back({p.label_begin, p.label_end});
    j.signatures.push_back(signature);
  }
  j.activeSignature = help->active_signature;
  j.activeParameter = help->active_parameter;
  return give<&ls_signature_help>(j);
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
  shape::SceneResult j;
  j.ok = unit.parsed.has_value();
  j.diagnostics = diagnostics_shape(unit, diagnostics.all(), nullptr);
  if (!unit.parsed) return give<&ls_scene>(j);
  const scene::Scene& s = *unit.parsed;
  shape::Scene& out = j.scene.emplace();
  for (const scene::Camera& c : s.cameras) {
    scene::CameraFrame f = scene::camera_frame(c, aspect);
    out.cameras.push_back({c.name,
                           c.id,
                           f.position,
                           f.lower_left,
                           f.right,
                           f.up,
                           {f.lens_width, f.lens_height},
                           f.focal_distance});
  }
  for (const scene::LightFieldRef& l : s.lightfields)
    out.lightfields.push_back({l.name,
                               l.id,
                               l.path_text,
                               std::string(scene::to_string(l.format)),
                               modes::value(l.sampling),
                               modes::value(l.wrap),
                               {l.transform.begin(), l.transform.end()},
                               l.transform == scene::identity(),
                               unit.range(l.path_span)});
  for (const scene::UniformValue& u : s.uniforms) out.uniforms[u.name] = u.values;
  out.tracks = static_cast<int64_t>(s.tracks.size());
  out.animationEnd = scene::animation_end(s);
  return give<&ls_scene>(j);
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
