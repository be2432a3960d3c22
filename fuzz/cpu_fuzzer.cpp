// Fuzz target: the CPU backend (`lsrender --backend cpu`). The input is a program, or a scene and
// a program separated by a line `%%` (else a scene of one camera): the scene is parsed as
// lsrender parses one, the program checked as lsrender checks it (every budget of docs/language.md
// "Limits" applies), then a 1 × 1 output is rendered on the reference interpreter, one thread,
// and another pixel traced (the top right one of a 2 × 2 output, so the inputs that tell pixels
// apart see two). Nothing may crash, trip a sanitizer or throw anything but the runtime's own
// errors.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace runtime = lightshop::runtime;
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string scene_text = "[[camera]]\nname = \"view\"\n", program = input;
  if (const size_t cut = input.find("\n%%\n"); cut != std::string::npos) {
    scene_text = input.substr(0, cut + 1);
    program = input.substr(cut + 4);
  }
  runtime::CpuRenderer r;
  lightshop::DiagnosticList diagnostics;
  try {
    // Paths in the scene are relative to a folder that does not exist: light fields it names are
    // missing (an error), never read from the machine running the fuzzer.
    const lightshop::FileId file = r.sources().add("/nonexistent/lightshop-fuzz/scene.toml", scene_text);
    std::optional<lightshop::scene::Scene> scene = lightshop::scene::parse_scene(
        r.sources(), file, "/nonexistent/lightshop-fuzz/scene.toml", diagnostics);
    if (!scene) return 0;
    r.set_scene(std::move(*scene));
    if (!r.set_program_source("/nonexistent/lightshop-fuzz/shader.lsl", program, diagnostics)) return 0;
    (void)r.render(1, 1, 1);
    (void)r.trace(1, 1, 2, 2);
  } catch (const runtime::Error&) {
    // A clean error (a light field the scene names that cannot be read, say).
  }
  return 0;
}
