// Fuzz target: any bytes through the whole compiler (lex, parse, check, lower, glslang) and the
// diagnostic renderers. Must never crash, hang or trip a sanitizer; and whatever the compiler
// accepts, glslang must accept too (compile() reports E9000 otherwise, which we treat as a crash).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lightshop/compiler/compiler.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace compiler = lightshop::compiler;
  lightshop::SourceManager sources;
  lightshop::FileId id = sources.add("fuzz.lsl", std::string(reinterpret_cast<const char*>(data), size));
  compiler::CompileOptions options;
  options.target = (size % 3 == 0)   ? compiler::Target::Glsl330
                   : (size % 3 == 1) ? compiler::Target::GlslEs300
                                     : compiler::Target::Glsl450;
  compiler::CompileResult result = compiler::compile(sources, id, options);
  (void)lightshop::render_human(result.diagnostics.all(), sources, 50);
  (void)lightshop::render_json(result.diagnostics.all(), sources, 50);
  for (const lightshop::Diagnostic& d : result.diagnostics.all())
    if (d.code == "E9000") std::abort();  // generated GLSL rejected: a compiler bug
  return 0;
}
