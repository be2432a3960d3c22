// lsc: the LightShop compiler driver. All the work is in the compiler library; this file only
// reads files, parses the command line and writes outputs (atomically: temp name, then rename).
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/format.h"
#include "lightshop/compiler/import_files.h"
#include "lightshop/compiler/tokens.h"
#include "lightshop/compiler/vocabulary.h"
#include "lightshop/input/command_line.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/write_file.h"
#ifdef LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS
#include "lightshop/scene/contents.h"
#endif
#include "lightshop/scene/discovery.h"
#include "lightshop/scene/scene.h"

namespace compiler = lightshop::compiler;
namespace fs = std::filesystem;

namespace {

// The program codes by name, from the one registry (as compiler/src/diagnostic_codes.h has them);
// lsc reports E0600 itself.
namespace codes {
#define LIGHTSHOP_PROGRAM_CODE(name, code, phase, meaning) inline constexpr std::string_view name = code;
#include "lightshop/diagnostics/codes.def"
}  // namespace codes

constexpr const char* kUsage =
    "usage: lsc [options] FILE.lsl\n"
    "\n"
    "Compiles a LightShop ray-shading program to GLSL (or SPIR-V).\n"
    "\n"
    "options:\n"
    "  --scene SCENE.toml        check scene names and ids against this scene (default: the\n"
    "                            scene the shader names on its first line, `// lightshop:\n"
    "                            scene=PATH`, else scene.toml beside it; lsc says which)\n"
    "  --no-scene                check without a scene, even where the shader names one\n"
    "  --include-dir DIR         look for imported files in DIR too (repeatable; after the\n"
    "                            importing file's folder, before the scene's include_dirs,\n"
    "                            LIGHTSHOP_INCLUDE_PATH and the library)\n"
    "  --deps                    print every file the program reads, one per line (itself\n"
    "                            first, then each import), and nothing else\n"
    "  --depfile FILE            with -o: also write a Make rule `OUT: FILES...` naming the\n"
    "                            program's files and its scene\n"
    "  --target T                glsl330 | glsl450 (default) | glsles300 | spirv\n"
    "  -o OUT                    write the output here (default: standard output)\n"
    "  --check                   only check the program; write nothing\n"
    "  --diagnostics FORMAT      human (default) | json, on standard error\n"
    "  --max-errors N            show at most N diagnostics (default 20; 0: all)\n"
    "  --interface OUT.json      also write the program's runtime interface as JSON\n"
    "  --no-line-directives      omit #line directives from the GLSL\n"
    "  --no-validate             skip the glslang check (for debugging LightShop itself)\n"
    "  --format                  print the program reformatted (nothing is compiled;\n"
    "                            a program with syntax errors is refused)\n"
    "  --in-place                with --format: rewrite FILE.lsl instead\n"
    "  --check                   with --format: write nothing; exit 1 if not formatted\n"
    "  --color WHEN              auto (default) | always | never\n"
    "  -h, --help                show this help\n"
    "  --version                 show the version\n"
    "\n"
    "exit status: 0 success, 1 the program has errors, 2 usage or I/O error\n";

int usage_error(const std::string& message) {
  std::cerr << "lsc: error: " << message << "\n"
            << "Try 'lsc --help' for more information.\n";
  return 2;
}

// A program is read only from a regular file of at most 16 MiB (the compiler's own limit):
// never a FIFO, a device or a folder. On failure, says why on stderr.
std::optional<std::string> read_file(const std::string& path, const char* what) {
  lightshop::input::ReadResult r =
      lightshop::input::read_regular_file(path, lightshop::input::kMaxTextFileBytes);
  if (r) return std::move(r.text);
  std::cerr << path << ": error: cannot read the " << what << ": " << r.message << "\n";
  return std::nullopt;
}

// Standard input, bounded like a file.
std::optional<std::string> read_stdin() {
  std::string text;
  char buffer[65536];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(std::cin.gcount()));
    if (text.size() > lightshop::input::kMaxTextFileBytes) {
      std::cerr << "<stdin>: error: cannot read the file: more than 16 MiB\n";
      return std::nullopt;
    }
  }
  return text;
}

// Lexing (E00xx) and parsing (E01xx) codes: docs/diagnostics.md.
bool is_syntax_code(std::string_view code) {
  return code.rfind("E00", 0) == 0 || code.rfind("E01", 0) == 0;
}

// True when `output` names the same file as `input` (also through links): writing it would
// replace an input.
bool same_file(const std::string& output, const std::string& input) {
  if (output.empty() || input.empty() || output == "-" || input == "-") return false;
  struct stat a {
  }, b{};
  if (::stat(output.c_str(), &a) != 0 || ::stat(input.c_str(), &b) != 0) return false;
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// An output that cannot be written, in the form lsrender and lsfield use:
// `lsc: error[E0600]: PATH: why`. Exit status 2.
int output_error(const std::string& path, const std::string& why) {
  std::cerr << "lsc: error[" << codes::kOutputUnwritable << "]: " << path << ": " << why << "\n";
  return 2;
}

// Writes `bytes` to `path` by the rule every tool writes by (input/write_file.h): atomically, and
// only where nothing or a regular file is.
int write_output(const std::string& path, const std::string& bytes) {
  std::string why = lightshop::input::write_file_atomically(path, bytes);
  return why.empty() ? 0 : output_error(path, why);
}

// A Make rule (`OUT: A B`), spaces, `#` and `$` escaped as Make reads them.
std::string make_rule(const std::string& target, const std::vector<std::string>& files) {
  auto escape = [](const std::string& path) {
    std::string out;
    for (char c : path) {
      if (c == ' ' || c == '#' || c == '\\') out += '\\';
      if (c == '$') out += '$';
      out += c;
    }
    return out;
  };
  std::string rule = escape(target) + ":";
  for (const std::string& f : files) rule += " \\\n  " + escape(f);
  return rule + "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, output, scene_path, interface_path, depfile, diagnostics_format = "human",
                                                                  color = "auto";
  compiler::CompileOptions options;
  size_t max_errors = 20;
  bool format = false, in_place = false, no_scene = false, deps = false;
  std::vector<fs::path> include_dirs;
  lightshop::input::CommandLine args(argc, argv);
  while (args.next()) {
    const std::string a = args.current();
    auto value = [&](const char* name) { return args.value(name); };
    auto is = [&](const char* name) { return args.is(name); };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--version") {
      std::cout << "lsc " << compiler::version() << "\n";
      return 0;
    } else if (is("--no-scene")) {
      no_scene = true;
    } else if (is("--scene")) {
      auto v = value("--scene");
      if (!v) return usage_error("--scene needs a file");
      scene_path = *v;
    } else if (is("--include-dir")) {
      auto v = value("--include-dir");
      if (!v || v->empty()) return usage_error("--include-dir needs a folder");
      if (!fs::is_directory(*v)) return usage_error("--include-dir '" + *v + "' is not a folder");
      include_dirs.emplace_back(*v);
    } else if (a == "--deps") {
      deps = true;
    } else if (is("--depfile")) {
      auto v = value("--depfile");
      if (!v || v->empty()) return usage_error("--depfile needs a file");
      depfile = *v;
    } else if (is("--target")) {
      auto v = value("--target");
      if (!v) return usage_error("--target needs a value");
      auto t = compiler::parse_target(*v);
      if (!t)
        return usage_error("unknown target '" + *v + "' (expected glsl330, glsl450, glsles300 or spirv)");
      options.target = *t;
    } else if (a == "-o" || (a.rfind("-o", 0) == 0 && a.size() > 2 && a[2] != '-')) {
      if (a == "-o") {
        if (!args.take_value(output)) return usage_error("-o needs a file");
      } else {
        output = a.substr(2);
      }
    } else if (is("--output")) {
      auto v = value("--output");
      if (!v) return usage_error("--output needs a file");
      output = *v;
    } else if (a == "--check") {
      options.check_only = true;
    } else if (is("--diagnostics")) {
      auto v = value("--diagnostics");
      if (!v || (*v != "human" && *v != "json"))
        return usage_error("--diagnostics must be 'human' or 'json'");
      diagnostics_format = *v;
    } else if (is("--max-errors")) {
      auto v = value("--max-errors");
      char* end = nullptr;
      if (!v || v->empty()) return usage_error("--max-errors needs a number");
      long n = std::strtol(v->c_str(), &end, 10);
      if (*end != '\0' || n < 0) return usage_error("--max-errors needs a non-negative number");
      max_errors = size_t(n);
    } else if (is("--interface")) {
      auto v = value("--interface");
      if (!v) return usage_error("--interface needs a file");
      interface_path = *v;
    } else if (a == "--no-validate") {
      // For debugging LightShop itself: write the GLSL even if glslang would reject it.
      options.validate = false;
    } else if (a == "--no-line-directives") {
      options.line_directives = false;
    } else if (a == "--format") {
      format = true;
    } else if (a == "--in-place" || a == "-i") {
      in_place = true;
    } else if (is("--color")) {
      auto v = value("--color");
      if (!v || (*v != "auto" && *v != "always" && *v != "never"))
        return usage_error("--color must be auto, always or never");
      color = *v;
    } else if (a == "-") {
      if (!input.empty()) return usage_error("more than one input file");
      input = a;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + a + "'" + compiler::option_suggestion(a, kUsage));
    } else {
      if (!input.empty()) return usage_error("more than one input file ('" + input + "' and '" + a + "')");
      input = a;
    }
  }
  if (input.empty()) return usage_error("no input file");
  if (in_place && !format) return usage_error("--in-place only goes with --format");
  if (in_place && options.check_only) return usage_error("--in-place and --check exclude each other");
  // --check writes nothing, so an output asked for beside it is a contradiction, not ignored.
  if (options.check_only && !interface_path.empty())
    return usage_error("--interface writes a file and --check writes nothing; drop one of them");
  if (options.check_only && !output.empty() && output != "-")
    return usage_error("-o writes a file and --check writes nothing; drop one of them");
  for (const std::string* out : {&output, &interface_path})
    for (const std::string* in : {&input, &scene_path})
      if (same_file(*out, *in))
        return usage_error("the output '" + *out + "' is the input '" + *in + "'; refusing to overwrite it");
  if (same_file(output, interface_path)) return usage_error("-o and --interface name the same file");
  if (deps &&
      (format || options.check_only || !output.empty() || !interface_path.empty() || !depfile.empty()))
    return usage_error("--deps prints the program's files and nothing else; drop the other outputs");
  if (!depfile.empty() && (output.empty() || output == "-"))
    return usage_error("--depfile names the rule's target by -o; give -o FILE");
  if (!depfile.empty())
    for (const std::string* other : {&input, &scene_path, &output, &interface_path})
      if (same_file(depfile, *other) || depfile == *other)
        return usage_error("--depfile '" + depfile +
                           "' is another file of this run; refusing to overwrite it");
  // Before any work: a device, FIFO or folder at an output's path is found now, not after the
  // compile.
  for (const std::string* out : {&output, &interface_path, &depfile})
    if (!out->empty() && *out != "-" && !options.check_only)
      if (std::string why = lightshop::input::output_problem(*out); !why.empty())
        return output_error(*out, why);

  lightshop::SourceManager sources;
  bool use_color =
      color == "always" || (color == "auto" && ::isatty(2) && std::getenv("NO_COLOR") == nullptr);
  // With --diagnostics json the list is printed even when empty (`{"diagnostics":[]}`), so that
  // a reader always finds a document.
  auto report = [&](const lightshop::DiagnosticList& list) {
    if (diagnostics_format == "json")
      std::cerr << lightshop::render_json(list.all(), sources, max_errors);
    else if (!list.all().empty())
      std::cerr << lightshop::render_human(list.all(), sources, max_errors, use_color);
  };
  if (input != "-" && lightshop::input::regular_file_problem(input).empty()) {
    // A program over the size limit is the program's error (E0005, exit 1), as lsrender reports
    // it, found before the file is read.
    std::error_code ec;
    const std::uintmax_t bytes = fs::file_size(input, ec);
    if (!ec && bytes > lightshop::input::kMaxTextFileBytes) {
      lightshop::DiagnosticList too_large;
      compiler::report_program_too_large(too_large, sources.add(input, ""), bytes);
      report(too_large);
      return 1;
    }
  }
  std::optional<std::string> text = input == "-" ? read_stdin() : read_file(input, "file");
  if (!text) return 2;
  lightshop::FileId file = sources.add(input == "-" ? "<stdin>" : input, std::move(*text));

  if (format) {
    lightshop::DiagnosticList diagnostics;
    std::string formatted = compiler::format_source(sources.file(file), file, diagnostics);
    if (diagnostics.has_errors()) {
      report(diagnostics);
      return 1;
    }
    // The formatter lays out half-written code too (an editor formats as you type); a file is
    // rewritten only when it parses, so that a typo is never hidden by a re-layout.
    lightshop::DiagnosticList syntax;
    compiler::Analysis parsed = compiler::analyze(sources, file, options);
    for (const lightshop::Diagnostic& d : parsed.diagnostics.all())
      if (d.severity == lightshop::Severity::Error && is_syntax_code(d.code)) syntax.add(d);
    if (syntax.has_errors()) {
      report(syntax);
      return 1;
    }
    if (options.check_only) return formatted == sources.file(file).text() ? 0 : 1;
    if (in_place) {
      if (input == "-") return usage_error("--in-place needs a file, not standard input");
      return formatted == sources.file(file).text() ? 0 : write_output(input, formatted);
    }
    if (!output.empty() && output != "-") return write_output(output, formatted);
    std::cout << formatted;
    return 0;
  }

  lightshop::DiagnosticList scene_diagnostics;
  std::optional<lightshop::scene::Scene> scene;
  compiler::SceneSymbols symbols;
  if (scene_path.empty() && !no_scene) {
    // The scene the shader names, or the one beside it: the rule the language server and
    // lsrender follow (scene/discovery.h).
    std::optional<std::string> shader_path;
    if (input != "-") shader_path = input;
    if (std::optional<lightshop::scene::SceneLocation> found =
            lightshop::scene::find_scene(sources.file(file).text(), shader_path)) {
      scene_path = found->path.string();
      for (const std::string* out : {&output, &interface_path})
        if (same_file(*out, scene_path))
          return usage_error("the output '" + *out + "' is the scene '" + scene_path +
                             "'; refusing to overwrite it");
      if (diagnostics_format != "json")
        std::cerr << sources.file(file).path() << ": note: " << lightshop::scene::describe(*found) << "\n";
    }
  }
  if (!scene_path.empty()) {
    // The same limits as lsrender's (lightshop::scene::kMaxSceneBytes, regular files only).
    std::optional<std::string> scene_text = read_file(scene_path, "scene file");
    if (!scene_text) return 2;
    if (scene_text->size() > lightshop::scene::kMaxSceneBytes) {
      std::cerr << scene_path << ": error: cannot read the scene file: larger than 16 MiB\n";
      return 2;
    }
    lightshop::FileId scene_file = sources.add(scene_path, std::move(*scene_text));
    scene = lightshop::scene::parse_scene(sources, scene_file, scene_path, scene_diagnostics);
    if (!scene) {
      report(scene_diagnostics);
      return 1;
    }
#ifdef LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS
    symbols = lightshop::scene::symbols(*scene, lightshop::scene::light_field_contents());
#else
    symbols = lightshop::scene::symbols(*scene);
#endif
    options.scene = &symbols;
  }

  // Imports: beside the importing file, then --include-dir, the scene's include_dirs,
  // LIGHTSHOP_INCLUDE_PATH and the library (docs/language.md, "Imports").
  if (scene) include_dirs.insert(include_dirs.end(), scene->include_dirs.begin(), scene->include_dirs.end());
  compiler::FileImportLoader loader(compiler::import_search_path(include_dirs));
  options.imports = &loader;
  if (deps) {
    options.check_only = true;
    options.validate = false;
  }
  compiler::CompileResult result = compiler::compile(sources, file, options);
  if (deps) {
    for (lightshop::FileId f : result.files) std::cout << sources.file(f).path() << "\n";
    std::cout.flush();
  }
  lightshop::DiagnosticList all = scene_diagnostics;
  all.append(result.diagnostics);
  if (result.ok && scene) {
    // The scene's [uniforms] must fit the program's, as lsrender will insist.
    for (const lightshop::scene::UniformValue& value : scene->uniforms) {
      auto it = std::find_if(result.interface.uniforms.begin(), result.interface.uniforms.end(),
                             [&](const compiler::UniformInfo& u) { return u.name == value.name; });
      if (it == result.interface.uniforms.end()) continue;  // one scene may serve several programs
      if (!lightshop::scene::check_uniform_value(*it, value.values, value.span, all, value.is_bool))
        result.ok = false;
    }
  }
  report(all);
  if (!result.ok) return 1;
  if (options.check_only) return 0;

  if (!interface_path.empty())
    if (int status = write_output(interface_path, compiler::interface_json(result.interface)); status != 0)
      return status;
  std::string bytes;
  if (options.target == compiler::Target::SpirV) {
    bytes.assign(reinterpret_cast<const char*>(result.spirv.data()), result.spirv.size() * sizeof(uint32_t));
    if (output.empty() && ::isatty(1)) {
      std::cerr << "lsc: error: refusing to write binary SPIR-V to a terminal; use -o FILE.spv\n";
      return 2;
    }
  } else {
    bytes = result.glsl;
  }
  if (output.empty() || output == "-") {
    std::cout.write(bytes.data(), std::streamsize(bytes.size()));
    std::cout.flush();
    return std::cout ? 0 : 2;
  }
  if (int status = write_output(output, bytes); status != 0) return status;
  if (depfile.empty()) return 0;
  std::vector<std::string> read;
  for (lightshop::FileId f : result.files) read.push_back(sources.file(f).path());
  if (!scene_path.empty()) read.push_back(scene_path);
  return write_output(depfile, make_rule(output, read));
}
