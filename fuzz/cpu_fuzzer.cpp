// Fuzz target: the CPU backend (`lsrender --backend cpu`). The input is a program, or a scene and
// a program separated by a line `%%` (else a scene of one camera, parsed once for every such input):
// the scene is parsed as
// lsrender parses one, the program checked as lsrender checks it (every budget of docs/language.md
// "Limits" applies), then a 1 × 1 output is rendered on the reference interpreter, one thread,
// and another pixel traced (the top right one of a 2 × 2 output, so the inputs that tell pixels
// apart see two). Nothing may crash, trip a sanitizer or throw anything but the runtime's own
// errors.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"
#include "lightshop/scene/scene.h"

namespace {

constexpr const char* kScenePath = "/nonexistent/lightshop-fuzz/scene.toml";
constexpr const char* kOneCamera = "[[camera]]\nname = \"view\"\n";

// The scene of one camera that a program without its own scene is rendered with: parsed once, as
// it is the same for every such input (the scene fuzzer covers parsing). Its spans name the first
// file of a source manager, as they do in each input's renderer, which holds the same text first.
const lightshop::scene::Scene& one_camera_scene() {
  static const lightshop::scene::Scene scene = [] {
    lightshop::SourceManager sources;
    lightshop::DiagnosticList diagnostics;
    const lightshop::FileId file = sources.add(kScenePath, kOneCamera);
    std::optional<lightshop::scene::Scene> s =
        lightshop::scene::parse_scene(sources, file, kScenePath, diagnostics);
    if (!s) __builtin_trap();
    return std::move(*s);
  }();
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace runtime = lightshop::runtime;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view program = input;
  std::optional<std::string_view> scene_text;
  if (const size_t cut = input.find("\n%%\n"); cut != std::string_view::npos) {
    scene_text = input.substr(0, cut + 1);
    program = input.substr(cut + 4);
  }
  runtime::CpuRenderer r;
  lightshop::DiagnosticList diagnostics;
  try {
    if (scene_text) {
      // Paths in the scene are relative to a folder that does not exist: light fields it names
      // are missing (an error), never read from the machine running the fuzzer.
      const lightshop::FileId file = r.sources().add(kScenePath, std::string(*scene_text));
      std::optional<lightshop::scene::Scene> scene =
          lightshop::scene::parse_scene(r.sources(), file, kScenePath, diagnostics);
      if (!scene) return 0;
      r.set_scene(std::move(*scene));
    } else {
      (void)r.sources().add(kScenePath, kOneCamera);
      r.set_scene(one_camera_scene());
    }
    if (!r.set_program_source("/nonexistent/lightshop-fuzz/shader.lsl", std::string(program), diagnostics))
      return 0;
    (void)r.render(1, 1, 1);
    (void)r.trace(1, 1, 2, 2);
  } catch (const runtime::Error&) {
    // A clean error (a light field the scene names that cannot be read, say).
  }
  return 0;
}
