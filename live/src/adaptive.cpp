#include "lightshop/live/adaptive.h"

namespace lightshop::live {

double AdaptiveResolution::scale(Clock::time_point now) const {
  if (!has_input_ || now - last_input_ >= settle_) return 1.0;
  return fitting_scale();
}

double AdaptiveResolution::fitting_scale(double budget_ms) const {
  if (full_ms_ <= 0) return 1.0;
  if (budget_ms < 0) budget_ms = budget_ms_;
  // Time grows with the pixel count: a scale s costs about s² of a full frame.
  for (double s : {1.0, 0.75, 0.5, 0.375, 0.25})
    if (full_ms_ * s * s <= budget_ms) return s;
  return 0.125;
}

void AdaptiveResolution::drawn(double scale, double ms) {
  if (scale <= 0) return;
  const double full = ms / (scale * scale);
  // A full frame measures itself; a reduced one only updates the estimate when it says more
  // (small frames carry a fixed cost that would make the estimate too low).
  full_ms_ = scale >= 1.0 || full_ms_ <= 0 ? full : 0.5 * (full_ms_ + full);
}

}  // namespace lightshop::live
