#include "lightshop/compiler/compiler.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "ast.h"
#include "checker.h"
#include "complexity.h"
#include "diagnostic_codes.h"
#include "front_end.h"
#include "glsl_writer.h"
#include "lightshop/compiler/shape/interface_write.h"
#include "validate.h"

namespace lightshop::compiler {

std::optional<Target> parse_target(std::string_view name) {
  if (name == "glsl330") return Target::Glsl330;
  if (name == "glsl450") return Target::Glsl450;
  if (name == "glsles300") return Target::GlslEs300;
  if (name == "spirv") return Target::SpirV;
  return std::nullopt;
}

std::string_view target_name(Target target) {
  switch (target) {
    case Target::Glsl330:
      return "glsl330";
    case Target::Glsl450:
      return "glsl450";
    case Target::GlslEs300:
      return "glsles300";
    case Target::SpirV:
      return "spirv";
  }
  return "glsl450";
}

std::string_view version() {
  return LIGHTSHOP_VERSION;
}

namespace {

// Depth out (CompileOptions::depth_output): the program as if it also called LiGetRay on the
// camera and LiSampleDepth on each light field, so that their library code, uniforms and
// textures are there for main() to read (ids the program's scene lacks are left out).
void add_depth_output(CheckedProgram& program, CompileOptions::DepthOutput& depth) {
  const Library& library = program.library;
  for (const char* name : {"LiGetRay", "LiSampleDepth"}) {
    const std::vector<int>* overloads = library.find(name);
    if (!overloads || overloads->empty()) throw std::logic_error(std::string("the library lacks ") + name);
    const BuiltinOverload& o = library.overloads[size_t(overloads->front())];
    if (!o.snippet.empty()) program.snippets.insert(o.snippet);
    program.used_builtins.insert(overloads->front());
  }
  if (depth.camera < 0 || depth.camera >= program.num_cameras) depth.camera = 0;
  program.camera_ids.insert(depth.camera);
  std::vector<int> kept;
  for (int id : depth.lightfields)
    if (id >= 0 && id < program.num_lightfields) {
      program.sample_lf_ids.insert(id);
      program.depth_lf_ids.insert(id);
      kept.push_back(id);
    }
  depth.lightfields = std::move(kept);
}

}  // namespace

CompileResult compile(SourceManager& sources, FileId file, const CompileOptions& options) {
  CompileResult result;
  FrontEnd fe = run_front_end(sources, file, options, result.diagnostics);
  result.files = fe.files.ids();
  if (fe.files.imports_failed) return result;
  int64_t complexity = 0;
  if (!result.diagnostics.has_errors()) complexity = check_budgets(*fe.program, options, result.diagnostics);
  if (result.diagnostics.has_errors()) return result;
  CompileOptions written = options;
  if (written.depth_output) add_depth_output(*fe.program, *written.depth_output);
  const GlslNames names(*fe.program);
  result.interface = program_interface(*fe.program, names, written);
  result.interface.complexity = complexity;
  if (options.check_only && !options.validate) {
    result.ok = true;
    return result;
  }
  WriterOutput out = write_glsl(*fe.module, *fe.program, names, sources, result.files, written);
  // The loop statuses the runtime decodes name the interface's loops.
  auto same_span = [](const Span& a, const Span& b) {
    return a.file == b.file && a.begin == b.begin && a.end == b.end;
  };
  if (!std::equal(out.loops.begin(), out.loops.end(), result.interface.loops.begin(),
                  result.interface.loops.end(), same_span))
    throw std::logic_error("the writer emitted other loops than the program interface lists");
  result.interface.spirv_locations = std::move(out.spirv_locations);
  result.interface.spirv_bindings = std::move(out.spirv_bindings);
  if (options.validate || options.target == Target::SpirV) {
    ValidationResult v = validate_glsl(out.text, options.target);
    if (!v.ok) {
      Diagnostic& d = result.diagnostics.error(codes::kInternalGlslRejected, Span{file, 0, 0},
                                               "internal error: the generated GLSL was rejected by glslang");
      d.notes.push_back(DiagnosticNote{
          Span{}, false,
          "this is a bug in LightShop, not in your program; please report it with the program"});
      d.notes.push_back(DiagnosticNote{Span{}, false, "glslang said: " + v.log});
      return result;
    }
    result.spirv = std::move(v.spirv);
  }
  if (!options.check_only) result.glsl = std::move(out.text);
  result.ok = true;
  return result;
}

DiagnosticList map_driver_log(const std::string& log, const SourceManager& sources,
                              const std::vector<FileId>& files) {
  const FileId file = files.front();
  DiagnosticList out;
  // string:line(column) or string(line), as the drivers print them.
  static const std::regex location(
      R"((?:ERROR|WARNING|error|warning)?:?\s*(\d+)(?::(\d+)(?:\((\d+)\))?|\((\d+)\))\s*:?\s*(.*))");
  std::istringstream lines(log);
  std::string line;
  std::vector<std::string> unplaced;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::smatch m;
    if (!std::regex_search(line, m, location) || m.position(0) > 8) {
      unplaced.push_back(line);
      continue;
    }
    int string_number = std::stoi(m[1]);
    int line_number = m[2].matched ? std::stoi(m[2]) : std::stoi(m[4]);
    int column = m[3].matched ? std::stoi(m[3]) : 0;
    std::string message = m[5];
    if (string_number < 1 || size_t(string_number) > files.size()) {
      unplaced.push_back("generated line " + std::to_string(line_number) + ": " + message);
      continue;
    }
    const FileId at = files[size_t(string_number - 1)];
    const SourceFile& source = sources.file(at);
    Diagnostic d;
    d.code = std::string(codes::kDriverRejected);
    d.severity = line.find("arning") != std::string::npos && line.find("rror") == std::string::npos
                     ? Severity::Warning
                     : Severity::Error;
    d.message = "the GL driver rejected this line: " + message;
    // Columns of the generated text do not map back to the program; the line does: underline it.
    uint32_t begin = source.offset(uint32_t(line_number), 1);
    std::string_view text = source.line_text(uint32_t(line_number));
    size_t indent = text.find_first_not_of(" \t");
    if (indent == std::string_view::npos) indent = 0;
    d.span = Span{at, begin + uint32_t(indent), begin + uint32_t(std::max<size_t>(text.size(), indent + 1))};
    d.notes.push_back(DiagnosticNote{Span{}, false,
                                     "reported by the driver at line " + std::to_string(line_number) +
                                         (column ? ", column " + std::to_string(column) : "")});
    d.notes.push_back(DiagnosticNote{
        Span{}, false, "this is a bug in LightShop: glslang accepted the program; please report it"});
    out.add(d);
  }
  if (!unplaced.empty()) {
    Diagnostic d;
    d.code = std::string(codes::kDriverRejected);
    d.span = Span{file, 0, 0};
    d.message = "the GL driver rejected the generated GLSL";
    for (const std::string& u : unplaced) d.notes.push_back(DiagnosticNote{Span{}, false, u});
    d.notes.push_back(DiagnosticNote{
        Span{}, false, "this is a bug in LightShop: glslang accepted the program; please report it"});
    out.add(d);
  }
  return out;
}

shape::ProgramInterface interface_shape(const ProgramInterface& iface) {
  shape::ProgramInterface out;
  for (const UniformInfo& u : iface.uniforms) {
    shape::UniformInfo ju;
    ju.name = u.name;
    ju.glsl_name = u.glsl_name;
    ju.type = u.type;
    ju.components = u.components;
    if (!u.default_value.empty()) ju.default_value = u.default_value;
    ju.color = u.is_color;
    // Only what the program declares: a window picks its controls from this.
    ju.metadata.min = u.metadata.min;
    ju.metadata.max = u.metadata.max;
    ju.metadata.step = u.metadata.step;
    if (!u.metadata.label.empty()) ju.metadata.label = u.metadata.label;
    if (!u.metadata.help.empty()) ju.metadata.help = u.metadata.help;
    if (!u.metadata.widget.empty()) ju.metadata.widget = u.metadata.widget;
    out.uniforms.push_back(std::move(ju));
  }
  out.cameras_used = iface.cameras_used;
  out.lightfields_used = iface.lightfields_used;
  out.lightfields_depth = iface.lightfields_depth;
  out.num_cameras = iface.num_cameras;
  out.uses_time = iface.uses_time;
  out.uses_resolution = iface.uses_resolution;
  out.uses_mouse = iface.uses_mouse;
  out.uses_keys = iface.uses_keys;
  out.uses_frame = iface.uses_frame;
  for (const Span& s : iface.loops) out.loops.push_back({s.begin, s.end});
  if (!iface.spirv_locations.empty() || !iface.spirv_bindings.empty())
    out.spirv = shape::SpirvLayout{{iface.spirv_locations.begin(), iface.spirv_locations.end()},
                                   {iface.spirv_bindings.begin(), iface.spirv_bindings.end()}};
  return out;
}

std::string interface_json(const ProgramInterface& iface) {
  return nlohmann::json(interface_shape(iface)).dump(2) + "\n";
}

}  // namespace lightshop::compiler
