#include "loop_status.h"

#include <string>

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

void check_loop_status(std::span<const int32_t> status, int width, int height,
                       const compiler::ProgramInterface& interface, const SourceManager& sources) {
  // Scanned top row first, as the image is written, so the pixel named is the first one a
  // viewer reads; the count says how widespread the failure is.
  long long failed = 0;
  int32_t first = 0;
  int first_x = 0, first_y = 0;
  for (int y = 0; y < height; ++y) {
    const int32_t* row = &status[static_cast<size_t>(height - 1 - y) * static_cast<size_t>(width)];
    for (int x = 0; x < width; ++x) {
      if (row[x] == 0) continue;
      if (failed++ == 0) {
        first = row[x];
        first_x = x;
        first_y = y;
      }
    }
  }
  if (failed == 0) return;

  auto [loop, why] = compiler::decode_loop_status(first);
  std::string location = "<program>";
  // GLSL handed over as it is (Renderer::set_program_glsl) has an interface but no LightShop
  // source to point at: the error names the program then.
  if (loop >= 0 && loop < static_cast<int>(interface.loops.size()) &&
      static_cast<size_t>(interface.loops[static_cast<size_t>(loop)].file) < sources.size()) {
    const Span span = interface.loops[static_cast<size_t>(loop)];
    const SourceFile& file = sources.file(span.file);
    const LineColumn at = file.position(span.begin);
    location = file.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  }
  std::string where = " (at " + std::to_string(failed) + " of " +
                      std::to_string(static_cast<long long>(width) * height) +
                      " pixels; the first at x=" + std::to_string(first_x) +
                      ", y=" + std::to_string(first_y) + " from the top left); no image was written";
  throw Error(codes::loop_limit, location, compiler::loop_stop_message(why) + where);
}

}  // namespace lightshop::runtime
