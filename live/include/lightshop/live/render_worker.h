#pragma once
// The live window's renderer on a thread of its own, so that the window never waits for it.
//
// The worker owns a headless GL context (EGL, as `lsrender` renders), the runtime::Renderer on it
// and the Session. It builds when the session says so, lets the driver compile, draws frames band
// by band (abandoned between bands when something newer is asked for) and hands each finished or
// partial frame over as pixels. The window's thread draws the panels and the last picture at
// display rate and never makes a GL call on the renderer's context.
//
// Sharing: the window takes lock() for each frame's UI passes, reads the session and the renderer
// under it and changes what is the session's own (the documents' text, parameter values). Changes
// that touch the renderer (uniform values, cameras, captures, builds) are post()ed and run on the
// worker's thread. The worker holds the lock to build and to start a frame, never while the
// driver compiles or a frame draws, so the window waits at most for a build's front end.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "lightshop/live/adaptive.h"
#include "lightshop/live/session.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/renderer.h"

namespace lightshop::live {

struct WorkerOptions {
  SessionOptions session;
  runtime::Backend backend = runtime::Backend::Egl;
  std::optional<runtime::GpuChoice> gpu;  // the EGL device; LIGHTSHOP_GPU's choice when unset
  int width = 512, height = 512;          // the output at full resolution
  // A frame is drawn in bands of about this many milliseconds each (the first band measures).
  double band_ms = 25;
  // A partial frame is handed over at most this often while a frame draws, and the running mean
  // of a refinement at most this often.
  double progress_ms = 100;
  // Frames averaged for a program that reads LiFrameIndex() (progressive refinement,
  // runtime/accumulate.h): the first shows at once, each next one refines the mean.
  int refine = runtime::kDefaultFrameCount;
  // Every full-resolution frame is also written there (`lsrender --watch -o`), when set.
  std::string output;
  runtime::ImageDepth depth = runtime::ImageDepth::Default;
  // Called from the worker's thread when a picture, a preview or a build result is ready (the
  // window wakes its event loop).
  std::function<void()> wake;
};

// A frame handed over: linear premultiplied RGBA, top row first.
struct Picture {
  runtime::Image image;
  double scale = 1;  // of the output's side
  // Every band drawn and, for a refined program, every frame averaged (else the bands drawn so
  // far, over the last frame, or the mean of the frames drawn so far).
  bool complete = false;
  double progress = 0;  // the fraction of bands (of a refinement: of frames) drawn
  int generation = 0;   // the session's build it shows
  uint64_t shader_version = 0;
  double ms = 0;  // drawing it (so far)
};

class RenderWorker {
 public:
  explicit RenderWorker(WorkerOptions options);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  // The session and the renderer, to be used under lock() only.
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
  std::unique_lock<std::mutex> try_lock() { return std::unique_lock<std::mutex>(mutex_, std::try_to_lock); }
  Session& session() { return *session_; }
  const runtime::Renderer& renderer() const { return *renderer_; }
  // Under lock(): the frame state (keys, mouse, time) the next frame is drawn with.
  runtime::FrameState& frame_state() { return frame_; }

  // Under lock(): runs `change` on the worker's thread, under the lock, before its next frame;
  // `redraw`: a frame follows (drawn at a lower scale while `interacting`).
  void post(std::function<void(Session&, runtime::Renderer&)> change, bool redraw = true,
            bool interacting = false);
  // Under lock(): a new frame is wanted (the frame state changed, say), abandoning one in progress.
  void request_draw(bool interacting = false);
  // Under lock(): the newest picture when it is newer than the last one taken.
  std::optional<Picture> take_picture();
  // Under lock(): what the worker is doing, for the HUD.
  bool drawing() const { return drawing_; }
  double progress() const { return progress_; }
  // Under lock(): of a refined program, the frames averaged so far and how many will be.
  int refined() const { return refined_; }
  int refine_count() const { return refine_count_; }
  double last_frame_ms() const { return last_frame_ms_; }
  double full_frame_ms() const { return adaptive_.full_frame_ms(); }
  int draws() const { return draws_; }                     // frames drawn whole
  int abandoned() const { return abandoned_; }             // frames abandoned for a newer one
  const std::string& message() const { return message_; }  // the last draw's error, or ""
  std::string renderer_name() const { return renderer_name_; }
  // Whether the worker has something to do (the window keeps its frame rate up meanwhile).
  bool busy() const { return drawing_ || draw_wanted_ || !changes_.empty(); }
  // The error that stopped the worker from starting (no GL context), or "".
  const std::string& failure() const { return failure_; }

 private:
  void run();
  // The picture at `scale`: one frame, or for a program that reads LiFrameIndex() the mean of
  // options_.refine frames; false when abandoned or failed.
  bool draw_picture(double scale, std::unique_lock<std::mutex>& lock);
  // Frame `index` of `count` at `scale`, band by band; false when abandoned or failed.
  bool draw_frame(double scale, int index, int count, std::unique_lock<std::mutex>& lock);
  // Hands `image` over (or, when null, the renderer's frame, read back without the lock).
  void publish(const runtime::Image* image, double scale, bool complete, double progress, double ms,
               std::unique_lock<std::mutex>& lock);

  WorkerOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_worker_;
  std::unique_ptr<runtime::Context> context_;
  std::unique_ptr<runtime::Renderer> renderer_;
  std::unique_ptr<Session> session_;
  runtime::FrameState frame_;
  AdaptiveResolution adaptive_;
  std::vector<std::function<void(Session&, runtime::Renderer&)>> changes_;
  bool draw_wanted_ = true;
  bool coarse_first_ = false;  // the next frame is a rebuilt program's: drawn small first
  uint64_t requests_ = 0;      // counts what was asked for: a frame in progress is abandoned when it moves
  bool drawing_ = false;
  double progress_ = 0, last_frame_ms_ = 0, last_scale_ = 1;
  int draws_ = 0, abandoned_ = 0;
  int refined_ = 0, refine_count_ = 0;
  runtime::Accumulator accumulator_;
  Clock::time_point refinement_start_{}, last_refinement_publish_{};
  std::optional<Picture> picture_;
  uint64_t picture_serial_ = 0, taken_serial_ = 0;
  std::string message_, renderer_name_, failure_;
  bool started_ = false;
  std::condition_variable started_cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace lightshop::live
