#include "lightshop/live/frame_pixel.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "lightshop/compiler/analysis.h"

namespace lightshop::live {

FrameFit fit_frame(double view_x, double view_y, double view_width, double view_height, int frame_width,
                   int frame_height) {
  FrameFit fit;
  fit.scale = std::min(view_width / frame_width, view_height / frame_height);
  fit.x = view_x + (view_width - frame_width * fit.scale) / 2;
  fit.y = view_y + (view_height - frame_height * fit.scale) / 2;
  return fit;
}

std::optional<std::pair<int, int>> pixel_at(const FrameFit& fit, int frame_width, int frame_height, double wx,
                                            double wy) {
  if (!(fit.scale > 0)) return std::nullopt;
  const double fx = std::floor((wx - fit.x) / fit.scale), fy = std::floor((wy - fit.y) / fit.scale);
  if (fx < 0 || fy < 0 || fx >= frame_width || fy >= frame_height) return std::nullopt;
  // The window counts rows from the top, the program from the bottom.
  return std::pair<int, int>(static_cast<int>(fx), frame_height - 1 - static_cast<int>(fy));
}

namespace {

// The window's font (Dear ImGui's built-in one) has glyphs for Latin-1 only: the two marks the
// trace prints beyond it are written in ASCII, so that the panel shows no `?`.
std::string latin1_marks(std::string text) {
  static constexpr std::pair<std::string_view, std::string_view> kMarks[] = {{"\u2026", "..."},
                                                                             {"\u27f3", "->"}};
  for (const auto& [mark, ascii] : kMarks)
    for (size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + ascii.size()))
      text.replace(at, mark.size(), ascii);
  return text;
}

}  // namespace

std::string trace_report(const runtime::PixelTrace& trace) {
  if (!trace.renderer) return "the pixel cannot be traced\n";  // no request was made
  if (trace.ok) return latin1_marks(trace.text());
  const SourceManager& sources = trace.renderer->sources();
  std::string report;
  for (const Diagnostic& d : trace.diagnostics.all()) {
    if (d.severity != Severity::Error) continue;
    // A failure with no place in a file (a pixel outside the output) has no source line to show.
    if (d.span.file < sources.size())
      report += render_human({d}, sources, 0, false);
    else
      report += "error[" + d.code + "]: " + d.message + "\n";
  }
  return report.empty() ? "the pixel cannot be traced\n" : report;
}

}  // namespace lightshop::live
