#include "lightshop/lsp/pixel_tracer.h"

#include <stdexcept>

#include "lightshop/runtime/pixel_trace.h"

namespace lightshop::lsp {

PixelTracer interpreter_pixel_tracer() {
  return [](const TraceRequest& q) {
    runtime::PixelTraceRequest r;
    if (q.scene_path) r.scene = *q.scene_path;
    r.shader = q.shader_path;
    r.text = q.text;
    r.x = q.x;
    r.y = q.y;
    r.width = q.width;
    r.height = q.height;
    runtime::PixelTrace t = runtime::trace_pixel(r);
    if (!t.ok) {
      // The first error, as the editor's message (the diagnostics themselves are published).
      std::string message = "the pixel cannot be traced";
      for (const Diagnostic& d : t.diagnostics.all())
        if (d.severity == Severity::Error) {
          message = "cannot trace: error[" + d.code + "]: " + d.message;
          break;
        }
      throw std::runtime_error(message);
    }
    return nlohmann::json::parse(t.json());
  };
}

}  // namespace lightshop::lsp
