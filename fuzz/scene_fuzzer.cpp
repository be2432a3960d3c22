// Fuzz target: any bytes as a scene file. parse_scene either returns a scene or reports errors
// (never both, never neither); diagnostics render; a scene gives the compiler its symbols, and its
// tracks evaluate at any time.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lightshop/scene/animation.h"
#include "lightshop/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace compiler = lightshop::compiler;
  lightshop::SourceManager sources;
  lightshop::DiagnosticList diagnostics;
  lightshop::FileId id = sources.add("fuzz.toml", std::string(reinterpret_cast<const char*>(data), size));
  std::optional<lightshop::scene::Scene> scene =
      lightshop::scene::parse_scene(sources, id, "/nonexistent/fuzz/scene.toml", diagnostics);
  if (scene.has_value() == diagnostics.has_errors()) std::abort();
  (void)lightshop::render_human(diagnostics.all(), sources, 50);
  (void)lightshop::render_json(diagnostics.all(), sources, 50);
  // Light fields under /nonexistent: the content probe finds no manifest and reads nothing.
  if (scene) (void)lightshop::scene::symbols(*scene);
  if (scene && !scene->tracks.empty())
    for (double t : {0.0, 0.37, 2.5, 86400.0, 1e12}) {
      lightshop::scene::Scene at = *scene;
      (void)lightshop::scene::animate(at, t);
    }
  return 0;
}
