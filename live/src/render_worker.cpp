#include "lightshop/live/render_worker.h"

#include <algorithm>
#include <cmath>

#include "lightshop/runtime/error.h"

namespace lightshop::live {

namespace {
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
// How often the session looks at its debounce and the files when nothing else happens.
constexpr auto kIdlePoll = std::chrono::milliseconds(20);
// The first frame of a program just built is drawn small enough to take about this long.
constexpr double kCoarseFirstMs = 15;
}  // namespace

RenderWorker::RenderWorker(WorkerOptions options) : options_(std::move(options)) {
  options_.session.output_width = options_.width;
  options_.session.output_height = options_.height;
  thread_ = std::thread([this] { run(); });
  // The session exists once the worker's context does: the window reads it from its first frame.
  std::unique_lock<std::mutex> l(mutex_);
  started_cv_.wait(l, [&] { return started_; });
  if (!failure_.empty()) {
    l.unlock();
    thread_.join();
    throw runtime::Error(runtime::codes::context, failure_);
  }
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard<std::mutex> l(mutex_);
    stop_ = true;
    ++requests_;
  }
  wake_worker_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RenderWorker::post(std::function<void(Session&, runtime::Renderer&)> change, bool redraw,
                        bool interacting) {
  changes_.push_back(std::move(change));
  if (redraw) request_draw(interacting);
  wake_worker_.notify_one();
}

void RenderWorker::request_draw(bool interacting) {
  draw_wanted_ = true;
  ++requests_;
  if (interacting) adaptive_.interacting(Clock::now());
  wake_worker_.notify_one();
}

std::optional<Picture> RenderWorker::take_picture() {
  if (!picture_ || picture_serial_ == taken_serial_) return std::nullopt;
  taken_serial_ = picture_serial_;
  return std::move(picture_);
}

void RenderWorker::publish(const runtime::Image* image, double scale, bool complete, double progress,
                           double ms, std::unique_lock<std::mutex>& lock) {
  Picture p;
  if (image) {
    p.image = *image;
  } else {
    // Read back without the lock: the renderer's frame is the worker's alone.
    lock.unlock();
    p.image = renderer_->read_back();
    lock.lock();
  }
  p.scale = scale;
  p.complete = complete;
  p.progress = progress;
  p.generation = session_->generation();
  p.shader_version = session_->built_shader_version();  // the text drawn, not the text typed since
  p.ms = ms;
  picture_ = std::move(p);
  ++picture_serial_;
  if (options_.wake) options_.wake();
}

bool RenderWorker::draw_picture(double scale, std::unique_lock<std::mutex>& lock) {
  const int count = renderer_->interface().uses_frame ? options_.refine : 1;
  refined_ = 0;
  refine_count_ = count > 1 ? count : 0;
  drawing_ = true;
  progress_ = 0;
  // A refinement is one picture: anything newer asked for between its frames starts it over.
  const uint64_t asked = requests_;
  refinement_start_ = Clock::now();
  bool drawn = true;
  for (int k = 0; k < count && drawn; ++k) {
    if (k > 0 && (requests_ != asked || stop_ || session_->build_due(Clock::now()))) {
      ++abandoned_;
      drawn = false;
      break;
    }
    drawn = draw_frame(scale, k, count, lock);
  }
  drawing_ = false;
  return drawn;
}

bool RenderWorker::draw_frame(double scale, int index, int count, std::unique_lock<std::mutex>& lock) {
  const int w = std::max(1, static_cast<int>(std::lround(options_.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(options_.height * scale)));
  renderer_->frame() = frame_;
  renderer_->frame().frame_index = index;
  renderer_->frame().frame_count = count;
  // The scene's tracks at the frame's time (scene/animation.h), as `lsrender --time` evaluates them.
  DiagnosticList animated;
  if (!renderer_->set_time(frame_.time, animated) && !animated.all().empty()) {
    const Diagnostic& d = animated.all().front();
    const runtime::Error e(d.code, d.message);
    message_ = std::string("error[") + e.code() + "]: " + e.what();
    session_->report_failure(e);
    if (options_.wake) options_.wake();
    return false;
  }
  const bool refining = count > 1;
  const uint64_t asked = requests_;
  const auto t0 = Clock::now();
  lock.unlock();
  // Bands from the top of the picture down, each about band_ms: the first (a few rows, or the
  // whole frame when the program is cheap) measures the rest.
  const double full_ms = adaptive_.full_frame_ms() * scale * scale;
  int rows = full_ms > 0 ? static_cast<int>(h * options_.band_ms / std::max(full_ms, 1e-3)) : h / 16;
  rows = std::clamp(rows, 1, h);
  int top = h;  // rows above `top` are drawn
  auto last_progress = Clock::now();
  bool abandoned = false;
  try {
    while (top > 0) {
      const int band = std::min(rows, top);
      const auto b0 = Clock::now();
      renderer_->draw_region(w, h, 0, top - band, w, band);
      const double band_ms = ms_since(b0);
      top -= band;
      // The next bands sized from this one's time per row.
      rows = std::clamp(static_cast<int>(band * options_.band_ms / std::max(band_ms, 1e-3)), 1, h);
      lock.lock();
      const bool newer = requests_ != asked || stop_ || session_->build_due(Clock::now());
      const double band_progress = 1.0 - static_cast<double>(top) / h;
      progress_ = (index + band_progress) / count;
      // Bands of a refinement's later frames are not shown: the mean so far is the better picture.
      const bool show = top > 0 && index == 0 && ms_since(last_progress) >= options_.progress_ms;
      if (newer && top > 0) {
        abandoned = true;
        ++abandoned_;
        lock.unlock();
        break;
      }
      if (show) {
        publish(nullptr, scale, false, progress_, ms_since(t0), lock);
        last_progress = Clock::now();
      }
      lock.unlock();
    }
  } catch (const runtime::Error& e) {
    lock.lock();
    message_ = std::string("error[") + e.code() + "]: " + e.what();
    session_->report_failure(e);
    if (options_.wake) options_.wake();
    return false;
  }
  lock.lock();
  if (abandoned) return false;
  last_frame_ms_ = ms_since(t0);
  adaptive_.drawn(scale, last_frame_ms_);
  last_scale_ = scale;
  message_.clear();
  const bool last = index + 1 == count;
  std::optional<runtime::Image> mean;
  if (refining) {
    lock.unlock();
    runtime::Image frame = renderer_->read_back();
    lock.lock();
    if (index == 0) accumulator_.reset(frame.width, frame.height);
    accumulator_.add(frame);
    refined_ = index + 1;
    progress_ = static_cast<double>(refined_) / count;
    // The first frame at once, then the mean as often as a partial frame would be shown.
    if (!(last || index == 0 || ms_since(last_refinement_publish_) >= options_.progress_ms)) return true;
    mean = accumulator_.mean();
    last_refinement_publish_ = Clock::now();
  }
  if (last) ++draws_;
  publish(mean ? &*mean : nullptr, scale, last, refining ? progress_ : 1,
          ms_since(refining ? refinement_start_ : t0), lock);
  if (last && scale >= 1 && !options_.output.empty()) {
    try {
      runtime::write_image(mean ? *mean : renderer_->read_back(), options_.output, options_.depth);
    } catch (const runtime::Error& e) {
      message_ = std::string("error[") + e.code() + "]: " + e.what();
    }
  }
  return true;
}

void RenderWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  try {
    context_ = runtime::create_context(options_.backend, 512, 512, "LightShop", options_.gpu);
    renderer_ = std::make_unique<runtime::Renderer>(*context_);
    renderer_name_ = context_->description();
    session_ = std::make_unique<Session>(*renderer_, options_.session);
  } catch (const std::exception& e) {
    failure_ = e.what();
  }
  started_ = true;
  started_cv_.notify_all();
  if (!failure_.empty()) return;
  while (!stop_) {
    // What the window changed, in order.
    std::vector<std::function<void(Session&, runtime::Renderer&)>> changes;
    changes.swap(changes_);
    for (auto& change : changes) {
      try {
        change(*session_, *renderer_);
      } catch (const runtime::Error& e) {
        message_ = std::string("error[") + e.code() + "]: " + e.what();
      }
    }
    const int generation = session_->generation();
    const int previews = session_->previews();
    if (session_->poll(Clock::now())) {
      draw_wanted_ = true;
      if (options_.wake) options_.wake();
    }
    const bool rebuilt = session_->generation() != generation;
    const bool previewed = session_->previews() != previews;
    // After a preview the build follows at the next poll, before any frame.
    if (previewed && !rebuilt) continue;
    // A program just built is drawn first small, then at once whole: the edit shows a few
    // milliseconds after the driver's compile, however slow the program's full frame.
    if (rebuilt) coarse_first_ = true;
    double scale = adaptive_.scale(Clock::now());
    if (!draw_wanted_ && last_scale_ < 1 && scale >= 1) draw_wanted_ = true;  // idle again: the full frame
    if (draw_wanted_ && session_->ready() && !session_->stale()) {
      draw_wanted_ = false;
      if (coarse_first_) {
        coarse_first_ = false;
        // Small enough to take about kCoarseFirstMs, never under 64 pixels a side (or the output).
        const double side = std::max(options_.width, options_.height);
        const double coarse = std::max(adaptive_.fitting_scale(kCoarseFirstMs), std::min(1.0, 64.0 / side));
        if (coarse < scale) {
          scale = coarse;
          draw_wanted_ = true;  // the whole frame follows
        }
      }
      if (!draw_picture(scale, lock)) {
        // Abandoned for something newer (or failed): whatever asked for it is handled next.
        continue;
      }
      continue;
    }
    if (session_->stale()) draw_wanted_ = false;
    wake_worker_.wait_for(lock, kIdlePoll);
  }
  // The GL objects go with the context they were made in, on this thread.
  session_.reset();
  renderer_.reset();
  context_.reset();
}

}  // namespace lightshop::live
