#pragma once
// One small helper per phase, so that an API change touches these, not every test.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/tokens.h"
#include "run_command.h"

namespace lightshop::compiler::testing {

std::string read_file(const std::filesystem::path& path);
void write_file(const std::filesystem::path& path, const std::string& text);
std::filesystem::path test_dir();

// Lexing: the kinds and texts of the tokens (without EndOfFile), and the diagnostics.
struct LexOutput {
  std::vector<Token> tokens;
  std::vector<std::string> texts;
  DiagnosticList diagnostics;
  SourceManager sources;
};
LexOutput lex_text(const std::string& text);

// Full compile of a text, optionally against a scene file (path relative to test_dir() or absolute).
struct CompileOutput {
  CompileResult result;
  SourceManager sources;
  std::string human;  // rendered diagnostics
};
CompileOutput compile_text(const std::string& text, Target target = Target::Glsl450,
                           const std::filesystem::path& scene = {}, const std::string& path = "test.lsl");
// The same with every other option given (options.scene is set from `scene`).
CompileOutput compile_text_with(const std::string& text, CompileOptions options,
                                const std::filesystem::path& scene, const std::string& path);

// Test inputs: NAME.lsl files of `folders` (relative to test_dir()), sorted; with
// `misprints`, only the paper's *typo* files, otherwise all but those.
enum class Misprints { Exclude, Only };
std::vector<std::filesystem::path> lsl_inputs(std::initializer_list<const char*> folders,
                                              Misprints misprints);
// A gtest parameter name for an input: its file name with every non-alphanumeric byte as `_`.
std::string test_name_for(const std::filesystem::path& input);

// The codes of the diagnostics (errors and warnings) of a compile, in order.
std::vector<std::string> codes_of(const CompileOutput& out);

// The `// scene: FILE` directive of a test input, resolved against its folder, or empty.
std::filesystem::path scene_directive(const std::filesystem::path& input, const std::string& text);

// glslang over a text, as lsc does.
bool glslang_accepts(const std::string& glsl, Target target, std::string* log = nullptr);

// Runs a command, capturing stdout+stderr; returns the exit status (tests/common).
using ::lightshop::test_support::run_command;

}  // namespace lightshop::compiler::testing
