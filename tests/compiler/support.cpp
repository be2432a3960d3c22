#include "support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "lightshop/scene/scene.h"
#include "validate.h"

namespace lightshop::compiler::testing {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

std::filesystem::path test_dir() {
  return LIGHTSHOP_COMPILER_TEST_DIR;
}

LexOutput lex_text(const std::string& text) {
  LexOutput out;
  FileId id = out.sources.add("test.lsl", text);
  out.tokens = lex(out.sources.file(id), id, out.diagnostics);
  for (const Token& t : out.tokens)
    if (t.kind != TokenKind::EndOfFile) out.texts.emplace_back(t.text);
  return out;
}

CompileOutput compile_text(const std::string& text, Target target, const std::filesystem::path& scene,
                           const std::string& path) {
  CompileOptions options;
  options.target = target;
  return compile_text_with(text, options, scene, path);
}

CompileOutput compile_text_with(const std::string& text, CompileOptions options,
                                const std::filesystem::path& scene, const std::string& path) {
  CompileOutput out;
  FileId id = out.sources.add(path, text);
  SceneSymbols symbols;
  DiagnosticList scene_diagnostics;
  if (!scene.empty()) {
    std::filesystem::path p = scene.is_absolute() ? scene : test_dir() / scene;
    FileId sid = out.sources.add(p.string(), read_file(p));
    auto parsed = lightshop::scene::parse_scene(out.sources, sid, p, scene_diagnostics);
    if (parsed) {
      symbols = lightshop::scene::symbols(*parsed);
      options.scene = &symbols;
    }
  }
  out.result = compile(out.sources, id, options);
  DiagnosticList all = scene_diagnostics;
  all.append(out.result.diagnostics);
  out.result.diagnostics = all;
  out.human = render_human(out.result.diagnostics.all(), out.sources);
  return out;
}

std::vector<std::filesystem::path> lsl_inputs(std::initializer_list<const char*> folders,
                                              Misprints misprints) {
  std::vector<std::filesystem::path> inputs;
  for (const char* folder : folders)
    for (const auto& entry : std::filesystem::directory_iterator(test_dir() / folder)) {
      const std::filesystem::path& p = entry.path();
      bool misprint = p.filename().string().find("typo") != std::string::npos;
      if (p.extension() == ".lsl" && misprint == (misprints == Misprints::Only)) inputs.push_back(p);
    }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

std::string test_name_for(const std::filesystem::path& input) {
  std::string name = input.parent_path().filename().string() + "_" + input.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::vector<std::string> codes_of(const CompileOutput& out) {
  std::vector<std::string> codes;
  for (const Diagnostic& d : out.result.diagnostics.all()) codes.push_back(d.code);
  return codes;
}

std::filesystem::path scene_directive(const std::filesystem::path& input, const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  for (int i = 0; i < 5 && std::getline(lines, line); ++i) {
    const std::string prefix = "// scene: ";
    if (line.rfind(prefix, 0) == 0) return input.parent_path() / line.substr(prefix.size());
  }
  return {};
}

bool glslang_accepts(const std::string& glsl, Target target, std::string* log) {
  ValidationResult r = validate_glsl(glsl, target);
  if (log) *log = r.log;
  return r.ok;
}

}  // namespace lightshop::compiler::testing
