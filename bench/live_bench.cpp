// The live window's costs (docs/performance.md, "The live window"):
//   1. UI overhead per frame: a window frame with the Dear ImGui panels minus one without them
//      (both idle: the program is not drawn again; the copy of the frame and the swap are in both);
//   2. keystroke to new image for the paper's Figure 2 program on the toy scene, headless (EGL),
//      the path a keystroke takes after the editor's debounce: the preview (the reference
//      interpreter at the window's preview size), then the rebuild (parse, compile, GL link) and the
//      first frame after it;
//   3. frames per second of the toy scene in the window at 512² and 1024² (every frame drawn).
// Needs an X display for 1 and 3 (--window-only runs those, --no-window the rest: GLFW does not start
// after EGL, nor again after it ended, so each window measurement is a process: MODE ui, frame, 512,
// 1024): xvfb-run -a -s "-screen 0 1280x800x24" build/bench/live_bench DIR --window-only
// where DIR holds toy/scene.toml with its data (examples/make-data.sh, or build/tests/runtime/examples).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "lightshop/live/session.h"
#include "lightshop/live/window.h"
#include "lightshop/runtime/context.h"

namespace fs = std::filesystem;
using namespace lightshop;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

live::WindowOptions window_options(const fs::path& toy, int size, bool ui, bool every_frame = false) {
  live::WindowOptions o;
  o.session.scene = toy / "scene.toml";
  o.session.shader = toy / "toy.lsl";
  o.width = o.height = size;
  o.quiet = true;
  o.draw_ui = ui;
  o.present_every_frame = every_frame;
  return o;
}

// Median wall time of an idle window frame, after the first frames (shader compiles, first draw).
// `every_frame`: presented even when nothing changed, the cost of a UI that changes every frame.
// `typing`: a letter of the shader's first line changes before every frame, as a typist's edit
// shows in the editor (the text only: no build follows).
// `swap_only`: nothing changes, but every frame copies its picture to the window and swaps.
double idle_frame_ms(const fs::path& toy, bool ui, bool every_frame, int frames, bool typing = false,
                     bool swap_only = false) {
  live::Window w(window_options(toy, 512, ui, every_frame));
  for (int i = 0; i < 30; ++i) w.frame();
  std::string& text = w.session().document(live::Document::Shader).text;
  std::vector<double> ms, ui_ms, present_ms;
  int presented = 0;
  for (int i = 0; i < frames; ++i) {
    if (typing && text.size() > 3) text[3] = i % 2 ? 'T' : 't';
    if (swap_only) w.present_again();
    auto t0 = Clock::now();
    w.frame();
    ms.push_back(ms_since(t0));
    ui_ms.push_back(w.times().ui);
    present_ms.push_back(w.times().present);
    presented += w.times().presented ? 1 : 0;
  }
  std::printf(
      "  %d of %d frames presented; the window's own split, medians: ui %.2f ms (ImGui build and draw "
      "calls), present %.2f ms (frame copy, rasterising the draws, swap)\n",
      presented, frames, median(ui_ms), median(present_ms));
  return median(ms);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: live_bench EXAMPLES_DIR [--no-window | --window-only [ui | frame | ui-every | "
                 "frame-every | 512 | 1024]]\n");
    return 2;
  }
  const fs::path toy = fs::path(argv[1]) / "toy";
  // GLFW cannot start in a process that made an EGL context current first: each part can run alone.
  const std::string only = argc > 2 ? argv[2] : "";
  const bool window = only != "--no-window", headless = only != "--window-only";
  std::printf("load average before: %s\n", load_average().c_str());

  if (headless) {
    // 2. Keystroke to new image, headless.
    auto context = runtime::create_context(runtime::Backend::Egl);
    runtime::Renderer renderer(*context);
    // The window's preview settings (docs/live.md, "Previews").
    live::SessionOptions o = live::WindowOptions{}.session;
    o.scene = toy / "scene.toml";
    o.shader = toy / "toy.lsl";
    o.output_width = o.output_height = 512;
    live::Session session(renderer, o);
    if (!session.build()) {
      std::fprintf(stderr, "live_bench: the toy scene does not build: %s\n",
                   session.problems().empty() ? "" : session.problems()[0].summary.c_str());
      return 1;
    }
    renderer.draw(512, 512);
    std::vector<double> preview_ms, build_ms, frame_ms, total_ms;
    int preview_w = 0, preview_h = 0;
    const size_t at = session.document(live::Document::Shader).text.find("LtVec4(1, 0.5, 0.5, 1)");
    if (at == std::string::npos) {
      std::fprintf(stderr, "live_bench: toy.lsl has no `LtVec4(1, 0.5, 0.5, 1)` to edit\n");
      return 1;
    }
    for (int i = 0; i < 10; ++i) {
      // A keystroke that changes the program: the tint's default.
      auto& doc = session.document(live::Document::Shader);
      doc.text[at + 12] = i % 2 ? '5' : '6';  // 0.5 <-> 0.6
      // As the window's loop does it: the poll after the debounce draws the preview, the next
      // one builds, and the frame after that is the driver's first draw of the new program.
      auto tp = Clock::now();
      session.edited(live::Document::Shader, tp);
      const int previews = session.previews();
      session.poll(tp + o.debounce);
      if (session.previews() == previews || !session.preview()) {
        std::fprintf(stderr, "live_bench: the edit was not previewed\n");
        return 1;
      }
      preview_ms.push_back(ms_since(tp));
      preview_w = session.preview()->image.width;
      preview_h = session.preview()->image.height;
      auto t0 = Clock::now();
      session.poll(t0 + o.debounce);
      double b = ms_since(t0);
      auto t1 = Clock::now();
      renderer.draw(512, 512);
      double f = ms_since(t1);
      build_ms.push_back(b);
      frame_ms.push_back(f);
      total_ms.push_back(preview_ms.back() + b + f);
    }
    std::printf("keystroke_to_preview_ms median=%.1f (the reference interpreter at %dx%d) + debounce %lld\n",
                median(preview_ms), preview_w, preview_h, static_cast<long long>(o.debounce.count()));
    std::printf(
        "keystroke_to_image_ms median=%.1f (preview, then rebuild median=%.1f, first frame 512x512 "
        "median=%.1f) + "
        "debounce %lld\n",
        median(total_ms), median(build_ms), median(frame_ms), static_cast<long long>(o.debounce.count()));
    renderer.draw(512, 512);
    std::vector<double> steady;
    for (int i = 0; i < 10; ++i) {
      auto t0 = Clock::now();
      renderer.draw(512, 512);
      steady.push_back(ms_since(t0));
    }
    std::printf("steady_frame_512_ms median=%.1f (the same program, headless)\n", median(steady));
  }

  if (window) {
    // One window per process: GLFW does not start again in a process that ended it. MODE picks it.
    const std::string mode = argc > 3 ? argv[3] : "ui";
    // 1. UI overhead at 1280x800: idle frames with the panels and with the frame only, presented
    // when something changed (ui, frame: the window's behaviour) or drawn whole and presented every
    // frame (ui-every, frame-every); frames while a letter changes in the editor (typing); and frames
    // that draw nothing but copy and swap (swap): typing minus swap is what the panels cost.
    if (mode == "swap") {
      const double ms = idle_frame_ms(toy, true, false, 200, false, true);
      std::printf(
          "window 1280x800 frame_ms median with UI, nothing drawn, the picture copied and swapped: %.2f\n",
          ms);
    } else if (mode == "typing") {
      const double ms = idle_frame_ms(toy, true, false, 200, true);
      std::printf("window 1280x800 frame_ms median with UI, a letter typed before every frame: %.2f\n", ms);
    } else if (mode == "ui" || mode == "frame" || mode == "ui-every" || mode == "frame-every") {
      const bool with_ui = mode.starts_with("ui"), every = mode.ends_with("every");
      const double ms = idle_frame_ms(toy, with_ui, every, 200);
      std::printf("window 1280x800 idle frame_ms median, %s, %s: %.2f\n", with_ui ? "with UI" : "frame only",
                  every ? "presented every frame" : "presented when changed", ms);
    } else {
      // 3. Frames per second of the toy scene in the window, every frame drawn.
      const int size = std::atoi(mode.c_str()) > 0 ? std::atoi(mode.c_str()) : 512;
      live::Window w(window_options(toy, size, true));
      for (int i = 0; i < 5; ++i) {
        w.invalidate();
        w.frame();
      }
      const int frames = size <= 512 ? 30 : 15;
      std::vector<double> render;
      auto t0 = Clock::now();
      for (int i = 0; i < frames; ++i) {
        w.invalidate();
        w.frame();
        render.push_back(w.times().render);
      }
      const double seconds = ms_since(t0) / 1000;
      std::printf("window fps %dx%d: %.1f (program draw median %.1f ms)\n", size, size, frames / seconds,
                  median(render));
    }
  }
  std::printf("load average after: %s\n", load_average().c_str());
  return 0;
}
