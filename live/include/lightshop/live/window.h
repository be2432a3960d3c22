#pragma once
// The live window (docs/live.md): the shader and scene in an editor, the frame, the parameters,
// the cameras and a HUD, drawn with Dear ImGui on a GLFW window over a lightshop_live Session.
#include <csignal>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "lightshop/live/session.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/gpu.h"
#include "lightshop/runtime/renderer.h"

namespace lightshop::live {

struct WindowOptions {
  SessionOptions session{.preview_pixels = 128 * 128};
  int width = 512, height = 512;  // the output (full resolution)
  int window_width = 1280, window_height = 800;
  double time = 0;  // LiTime() at the start
  // Frames averaged for a program that reads LiFrameIndex() (`lsrender --watch --accumulate N`).
  int refine = runtime::kDefaultFrameCount;
  std::string output;  // when set, every full-resolution frame is also written there (`lsrender --watch -o`)
  runtime::ImageDepth depth = runtime::ImageDepth::Default;
  std::filesystem::path captures = ".";  // where screenshots and recordings go
  bool quiet = false;
  // The EGL device the program renders on (the window itself is on the display's GPU, which GLFW
  // picks); LIGHTSHOP_GPU's choice when unset.
  std::optional<runtime::GpuChoice> gpu;
  // A folder the window answers test requests in (LIGHTSHOP_LIVE_PROBE; docs/live.md, "Testing").
  std::filesystem::path probe;
  bool draw_ui = true;  // false: the frame alone (the UI benchmark's baseline)
  // Draw and present every frame, even when the picture would not change (benchmarks: the cost of
  // a UI that changes every frame, as while typing or dragging).
  bool present_every_frame = false;
};

// Per-frame times of the last frame, milliseconds.
struct FrameTimes {
  double ui = 0;           // building the ImGui frame (its drawing is in `present`)
  double render = 0;       // drawing the program (0 when no frame was drawn)
  double present = 0;      // drawing what changed, the copy into the window, the swap (0: nothing changed)
  bool presented = false;  // whether this frame was drawn and presented
};

class Window {
 public:
  explicit Window(WindowOptions options);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  // One iteration: input, UI, a frame when something changed, present. False once closed.
  bool frame();
  const FrameTimes& times() const;
  // The session and the renderer run on a thread of their own (render_worker.h): use them under
  // lock() only.
  std::unique_lock<std::mutex> lock();
  Session& session();
  const runtime::Renderer& renderer() const;
  // Pictures of the renderer shown whole so far.
  int pictures() const;
  // What the view shows now (benchmarks): the shader text it was made from (Document::version),
  // whether it is a preview, a finished picture (every band; every frame of a refinement) or the
  // bands or frames drawn so far, and the scale it was drawn at.
  struct Shown {
    uint64_t shader_version = 0;
    bool preview = false;
    bool complete = false;
    double scale = 1;  // of the output's side
  };
  Shown shown() const;
  // Forces the next frame() to draw the program again (benchmarks).
  void invalidate();
  // Makes the next frame() copy its picture to the window and swap, drawing nothing again
  // (benchmarks: what presenting costs, whatever changed).
  void present_again();
  // Whether something is going on (a frame to draw, a drag, recent input): frames should follow
  // quickly. Otherwise the loop may wait() longer.
  bool busy() const;
  // Waits up to `seconds` for input (returns at once when some arrives).
  void wait(double seconds);

  struct State;  // (public for the GLFW callback that reaches it through the window's user pointer)

 private:
  std::unique_ptr<State> s_;
};

// Runs the window until it is closed or `stop` becomes non-zero. Returns the exit status.
int run_window(const WindowOptions& options, const volatile std::sig_atomic_t& stop);

}  // namespace lightshop::live
