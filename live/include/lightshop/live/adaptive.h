#pragma once
// Adaptive resolution: while the user drags a control or the camera, frames are drawn at a lower
// scale so that one takes about a frame budget; when the input has been idle a moment, one full
// frame follows. Pure arithmetic on measured times: the window feeds it and asks it.
#include <chrono>

namespace lightshop::live {

class AdaptiveResolution {
 public:
  using Clock = std::chrono::steady_clock;
  explicit AdaptiveResolution(double budget_ms = 40.0,
                              std::chrono::milliseconds settle = std::chrono::milliseconds(250))
      : budget_ms_(budget_ms), settle_(settle) {}

  // The user is changing something now (a drag, a key held on the camera).
  void interacting(Clock::time_point now) {
    last_input_ = now;
    has_input_ = true;
  }
  // Scale (a fraction of the output's side, in (0, 1]) of the next frame: 1 when the input has
  // been idle for `settle`, else the largest of 1, 3/4, 1/2, 3/8, 1/4, 1/8 whose estimated time
  // fits the budget.
  double scale(Clock::time_point now) const;
  // The largest of those scales whose estimated time fits `budget_ms` (the frame budget when
  // negative), input or not; 1 before the first frame.
  double fitting_scale(double budget_ms = -1) const;
  // A frame at `scale` took `ms` (draw and finish): the estimate of a full frame follows it.
  void drawn(double scale, double ms);
  // Estimated milliseconds of a full-resolution frame (0 before the first frame).
  double full_frame_ms() const { return full_ms_; }
  // Whether a full frame is slow enough (> 0.5 s) to show progress for.
  bool slow() const { return full_ms_ > 500.0; }

 private:
  double budget_ms_;
  std::chrono::milliseconds settle_;
  Clock::time_point last_input_{};
  bool has_input_ = false;
  double full_ms_ = 0;
};

}  // namespace lightshop::live
