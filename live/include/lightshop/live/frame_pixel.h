#pragma once
// Where the frame lies in the live window's view, and which output pixel a point of the window
// shows: for the program's cursor (LiMouse) and for tracing a clicked pixel (docs/live.md,
// "Tracing a pixel").
#include <optional>
#include <string>
#include <utility>

#include "lightshop/runtime/pixel_trace.h"

namespace lightshop::live {

// A frame_width × frame_height output fitted into a view with its aspect and centred, as
// Renderer::present_into places it: its top-left corner in window coordinates (top-left origin)
// and the window pixels per output pixel.
struct FrameFit {
  double x = 0, y = 0;
  double scale = 1;
};
FrameFit fit_frame(double view_x, double view_y, double view_width, double view_height, int frame_width,
                   int frame_height);

// The output pixel, counted from the lower-left as the program counts it, under window point
// (wx, wy); nullopt outside the frame.
std::optional<std::pair<int, int>> pixel_at(const FrameFit& fit, int frame_width, int frame_height, double wx,
                                            double wy);

// What the window's Trace panel shows: the trace's text (`lsrender --trace`'s, with `…` and `⟳`
// written `...` and `->`, which the window's font can show), or the errors that prevent it
// (`FILE:LINE:COL: error[CODE]: …`, one a line).
std::string trace_report(const runtime::PixelTrace& trace);

}  // namespace lightshop::live
