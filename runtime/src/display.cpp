#include "lightshop/runtime/display.h"

#include <chrono>

#include "lightshop/input/read_file.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

namespace lightshop::runtime {
DisplayCalibration load_display_calibration(const std::filesystem::path& path) {
  input::ReadResult read = input::read_regular_file(path, kMaxCalibrationBytes);
  if (!read) throw Error(codes::io, path.string() + ": " + read.message, 2);
  return parse_display_calibration(read.text, path.string());
}

Image render_panel(Renderer& renderer, const DisplayCalibration& calibration, int frames) {
  const int w = calibration.screen_width, h = calibration.screen_height;
  Image panel;
  panel.width = w;
  panel.height = h;
  panel.rgba.assign(static_cast<std::size_t>(w) * h * 4, 1.0f);
  for (int sub = 0; sub < 3; ++sub) {
    renderer.set_display_subpixel(sub);
    Image pass = render_accumulated(renderer, w, h, frames);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
      panel.rgba[i * 4 + sub] = pass.rgba[i * 4 + sub];
  }
  renderer.set_display_subpixel(0);
  return panel;
}

int show_panel(Renderer& renderer, Context& window, const DisplayCalibration& calibration,
               const std::function<bool()>& stop) {
  const Gl& gl = window.gl();
  const int w = calibration.screen_width, h = calibration.screen_height;
  const auto start = std::chrono::steady_clock::now();
  const double time0 = renderer.frame().time;
  int shown = 0;
  while (window.window_open() && !(stop && stop())) {
    {
      // Every frame is drawn afresh: after a swap the back buffer holds nothing to keep.
      renderer.frame().time =
          time0 + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      int ww = 0, wh = 0;
      window.window_size(ww, wh);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      gl.Viewport(0, 0, ww, wh);
      gl.ClearColor(0, 0, 0, 1);
      gl.Clear(GL_COLOR_BUFFER_BIT);
      // The passes drawn into the renderer's frame through colour masks (a blit ignores them on
      // some drivers, a draw never does): the first writes everything, the second green alone,
      // the third blue alone, so the frame is the panel, then copied to the window as any frame.
      for (int sub = 0; sub < 3; ++sub) {
        renderer.set_display_subpixel(sub);
        const bool all = sub == 0;
        gl.ColorMask(all, all || sub == 1, all || sub == 2, all);
        renderer.draw(w, h);
      }
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      if (ww == w && wh == h)
        renderer.present_into(0, 0, w, h, w, h);
      else
        renderer.present_into(0, 0, ww, wh, w, h);
      renderer.set_display_subpixel(0);
    }
    ++shown;
    if (!window.present()) break;
    // Escape ends it too: a fullscreen window has no title bar to close it by.
    float mouse[4] = {0, 0, 0, 0};
    uint32_t keys[8] = {};
    window.input(w, h, mouse, keys);
    if (keys[0] & (1u << 27)) break;
  }
  return shown;
}

}  // namespace lightshop::runtime
