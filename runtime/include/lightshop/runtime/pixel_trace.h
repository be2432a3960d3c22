#pragma once
// The pixel debugger as one library call, for tools that show a program's values for one pixel:
// the live window (a clicked pixel), the language server (inlay hints), `lsrender --trace`'s
// options in a struct. It runs the program for that pixel with the reference interpreter, bound
// exactly as `lsrender` binds it (scene, `--set`, `--camera`, frame state), and keeps the record.
//
//   runtime::PixelTraceRequest q;
//   q.scene = "scene.toml";
//   q.shader = "refocus.lsl";
//   q.x = 64, q.y = 64, q.width = 128, q.height = 128;
//   runtime::PixelTrace t = runtime::trace_pixel(q);
//   if (t.ok) std::cout << t.text(); else print t.diagnostics with t.renderer->sources()
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/interp/trace.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/frame_state.h"

namespace lightshop::runtime {

struct PixelTraceRequest {
  std::filesystem::path scene;            // empty: the program is traced without a scene
  std::optional<std::string> scene_text;  // the scene's text when it is not the file's (an editor's)
  std::filesystem::path shader;           // the program's file (its name in the record and in messages)
  std::optional<std::string> text;  // the program's text when it is not the file's (an unsaved editor buffer)
  std::vector<std::pair<std::string, std::string>>
      sets;                       // `--set NAME=VALUE` and `CAMERA.KEY=VALUE`, in order
  std::string camera;             // `--camera NAME` or `OLD=NEW`; empty: none
  FrameState frame;               // time, mouse, keys
  int x = 0, y = 0;               // the pixel, from the lower-left
  int width = 512, height = 512;  // the output it is a pixel of
};

struct PixelTrace {
  bool ok = false;
  std::unique_ptr<CpuRenderer> renderer;  // its sources() are the files the record refers to
  interp::Tracer tracer;
  DiagnosticList diagnostics;  // the errors when !ok; the scene's warnings either way
  std::string text(bool color = false) const {
    return interp::trace_text(tracer, renderer->sources(), color);
  }
  std::string json() const { return interp::trace_json(tracer, renderer->sources()); }
};

// Never throws for bad input: a scene, program, value or pixel that is wrong gives ok = false
// with its diagnostics (R0106 for a pixel outside the output).
PixelTrace trace_pixel(const PixelTraceRequest& request);

}  // namespace lightshop::runtime
