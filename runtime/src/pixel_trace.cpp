#include "lightshop/runtime/pixel_trace.h"

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

PixelTrace trace_pixel(const PixelTraceRequest& q) {
  PixelTrace t;
  t.renderer = std::make_unique<CpuRenderer>();
  CpuRenderer& r = *t.renderer;
  DiagnosticList& d = t.diagnostics;
  try {
    if (q.width < 1 || q.height < 1 || q.width > kMaxOutputSide || q.height > kMaxOutputSide || q.x < 0 ||
        q.y < 0 || q.x >= q.width || q.y >= q.height) {
      d.error(codes::trace_pixel, Span{},
              "pixel (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ") is outside the " +
                  std::to_string(q.width) + "x" + std::to_string(q.height) + " output (at most " +
                  std::to_string(kMaxOutputSide) + " a side)");
      return t;
    }
    // The order lsrender uses: scene, program, --camera (it replaces the camera the program
    // reads), then the values.
    if (!q.scene.empty() && q.scene_text) {
      // Paths in it are relative to the file's folder, as when it is read from disk.
      const FileId file = r.sources().add(q.scene.string(), *q.scene_text);
      std::optional<scene::Scene> s = scene::parse_scene(r.sources(), file, q.scene, d);
      if (!s) return t;
      r.set_scene(std::move(*s));
    } else if (!q.scene.empty() && !r.load_scene(q.scene, d)) {
      return t;
    }
    const bool loaded =
        q.text ? r.set_program_source(q.shader.string(), *q.text, d) : r.load_program(q.shader, d);
    if (!loaded) return t;
    if (!q.camera.empty() && !r.set_view_camera(q.camera, d)) return t;
    bool ok = r.set_texts(q.sets, d);
    d.append(r.warnings());
    if (!ok) return t;
    r.frame() = q.frame;
    t.tracer = r.trace(q.x, q.y, q.width, q.height);
    t.ok = true;
  } catch (const Error& e) {
    d.error(e.code(), Span{}, e.what());
  }
  return t;
}

}  // namespace lightshop::runtime
