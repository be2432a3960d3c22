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
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lightshop/live/session.h"
#include "lightshop/live/window.h"
#include "lightshop/runtime/accumulate.h"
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
  auto lock = w.lock();
  std::string& text = w.session().document(live::Document::Shader).text;
  lock.unlock();
  std::vector<double> ms, ui_ms, present_ms;
  int presented = 0;
  for (int i = 0; i < frames; ++i) {
    if (typing && text.size() > 3) {
      lock.lock();
      text[3] = i % 2 ? 'T' : 't';
      lock.unlock();
    }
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

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// 4. The window while the refocus renders at 512², as a person types (docs/performance.md, "The
// live window while frames render"). MODE refocus: the README's program (8×8 lens samples);
// refocus256: the same loop with 16×16; progressive: refocus-progressive.lsl, refined over 256
// frames. A copy of the program gets a `* 1.00` factor whose digit the edits toggle, and a comment
// line whose letter changes at every window frame (the editor's text only, as typing between
// builds shows).
int responsiveness(const fs::path& examples, const std::string& mode) {
  const fs::path refocus = examples / "refocus";
  const bool progressive = mode == "progressive";
  const fs::path folder = progressive ? examples / "refocus-progressive" : refocus;
  std::string text = read_text(folder / (progressive ? "refocus-progressive.lsl" : "refocus.lsl"));
  const std::string ret =
      progressive ? "return LiSampleLF(cards, LiGetRay(0, currentPixel, lens));" : "return col / count;";
  const size_t at = text.find(ret);
  if (at == std::string::npos) {
    std::fprintf(stderr, "live_bench: the refocus program has no `%s`\n", ret.c_str());
    return 1;
  }
  text.insert(at + ret.size() - 1, " * 1.00");
  text = "// x\n" + text;
  const fs::path dir = fs::temp_directory_path() / ("live-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "refocus.lsl") << text;
  live::WindowOptions o;
  o.session.scene = folder / "scene.toml";
  o.session.shader = dir / "refocus.lsl";
  if (mode == "refocus256") o.session.sets = {{"stepSizeX", "0.125"}, {"stepSizeY", "0.125"}};
  o.width = o.height = 512;
  o.quiet = true;
  live::Window w(o);
  auto start = Clock::now();
  while ((w.pictures() < 1 || w.shown().scale < 1) && ms_since(start) < 180000) {
    w.frame();
    w.wait(0.005);
  }
  if (w.pictures() < 1) {
    std::fprintf(stderr, "live_bench: no picture in 180 s\n");
    return 1;
  }
  std::printf("%s at 512x512: first picture after %.0f ms (the build, the driver's compile, the frame)\n",
              mode.c_str(), ms_since(start));

  // a) Window frames while frames render: a letter typed before every window frame, and a new
  // frame asked for every 20 window frames (as a parameter dragged would), abandoning the last.
  std::vector<double> frame_ms, cpu_ms;
  int while_busy = 0;
  for (int i = 0; i < 300; ++i) {
    {
      auto lock = w.lock();
      std::string& t = w.session().document(live::Document::Shader).text;
      t[3] = i % 2 ? 'y' : 'x';
    }
    if (i % 20 == 0) w.invalidate();
    const std::clock_t c0 = std::clock();
    const auto t0 = Clock::now();
    w.frame();
    frame_ms.push_back(ms_since(t0));
    cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    while_busy += w.busy() ? 1 : 0;
    w.wait(0.001);
  }
  std::printf(
      "ui_frame_ms while rendering: p50=%.1f p95=%.1f max=%.1f (%d of %zu window frames while the renderer "
      "worked; process CPU per frame p50=%.1f ms, both threads)\n",
      percentile(frame_ms, 0.5), percentile(frame_ms, 0.95),
      *std::max_element(frame_ms.begin(), frame_ms.end()), while_busy, frame_ms.size(),
      percentile(cpu_ms, 0.5));

  // b) Keystrokes that change the program: the time until the view shows the new text (a preview,
  // the first bands or the first refinement frame), and until it shows its exact picture.
  std::vector<double> first_ms, exact_ms;
  for (int i = 0; i < 10; ++i) {
    uint64_t version = 0;
    const auto t0 = Clock::now();
    {
      auto lock = w.lock();
      auto& doc = w.session().document(live::Document::Shader);
      const size_t digit = doc.text.find("* 1.0") + 5;
      doc.text[digit] = doc.text[digit] == '0' ? '1' : '0';
      w.session().edited(live::Document::Shader, t0);
      version = doc.version;
    }
    double first = -1;
    while (ms_since(t0) < 120000) {
      w.frame();
      const live::Window::Shown s = w.shown();
      if (first < 0 && s.shader_version >= version) first = ms_since(t0);
      if (!s.preview && s.complete && s.scale >= 1 && s.shader_version >= version) break;
      w.wait(0.001);
    }
    first_ms.push_back(first);
    exact_ms.push_back(ms_since(t0));
  }
  std::printf("keystroke_to_first_change_ms p50=%.0f p95=%.0f (debounce %lld ms included)\n",
              percentile(first_ms, 0.5), percentile(first_ms, 0.95),
              static_cast<long long>(o.session.debounce.count()));
  std::printf("keystroke_to_exact_image_ms p50=%.0f p95=%.0f\n", percentile(exact_ms, 0.5),
              percentile(exact_ms, 0.95));
  fs::remove_all(dir);
  return 0;
}

// Time to 40 dB of a refinement, headless: the running mean of refocus-progressive.lsl's frames
// against the 16×16 loop's image at 512², and the loop's own frame time.
int refinement(const fs::path& examples) {
  const fs::path refocus = examples / "refocus";
  auto context = runtime::create_context(runtime::Backend::Egl);
  std::printf("renderer: %s\n", context->description().c_str());
  runtime::Renderer renderer(*context);
  DiagnosticList diagnostics;
  if (!renderer.load_scene(refocus / "scene.toml", diagnostics) ||
      !renderer.load_program(refocus / "refocus.lsl", diagnostics) ||
      !renderer.set_text("stepSizeX", "0.125", diagnostics) ||
      !renderer.set_text("stepSizeY", "0.125", diagnostics)) {
    std::fprintf(stderr, "live_bench: the refocus example does not load\n");
    return 1;
  }
  renderer.draw(512, 512);
  auto t0 = Clock::now();
  const runtime::Image loop = renderer.render(512, 512);
  const double loop_ms = ms_since(t0);
  if (!renderer.load_program(examples / "refocus-progressive" / "refocus-progressive.lsl", diagnostics))
    return 1;
  renderer.draw(512, 512);
  runtime::Accumulator sum;
  sum.reset(512, 512);
  double to40 = -1, psnr = 0, drawing = 0;  // drawing: rendering and adding, not the comparison
  int frames40 = 0;
  for (int k = 0; k < runtime::kDefaultFrameCount; ++k) {
    renderer.frame().frame_index = k;
    renderer.frame().frame_count = runtime::kDefaultFrameCount;
    const auto f0 = Clock::now();
    sum.add(renderer.render(512, 512));
    drawing += ms_since(f0);
    const double elapsed = drawing;
    const runtime::Image mean = sum.mean();
    double se = 0;
    for (size_t i = 0; i < mean.rgba.size(); ++i)
      se += double(mean.rgba[i] - loop.rgba[i]) * (mean.rgba[i] - loop.rgba[i]);
    const double mse = se / static_cast<double>(mean.rgba.size());
    psnr = mse > 0 ? 10 * std::log10(1 / mse) : 999;
    if (to40 < 0 && psnr >= 40) {
      to40 = elapsed;
      frames40 = k + 1;
    }
  }
  std::printf(
      "refinement 512x512: 40 dB after %d frames, %.0f ms of drawing; all 256 frames %.1f dB in %.0f ms; the "
      "16x16 loop %.0f ms a frame\n",
      frames40, to40, psnr, drawing, loop_ms);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: live_bench EXAMPLES_DIR [--no-window | --window-only [ui | frame | ui-every | "
                 "frame-every | typing | swap | 512 | 1024 | refocus | refocus256 | progressive]]\n");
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
    std::printf("renderer: %s\n", context->description().c_str());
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

  if (headless) {
    if (int status = refinement(fs::path(argv[1])); status != 0) return status;
  }

  if (window) {
    // One window per process: GLFW does not start again in a process that ended it. MODE picks it.
    const std::string mode = argc > 3 ? argv[3] : "ui";
    if (mode == "refocus" || mode == "refocus256" || mode == "progressive") {
      const int status = responsiveness(fs::path(argv[1]), mode);
      std::printf("load average after: %s\n", load_average().c_str());
      return status;
    }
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
      // A picture is drawn on the renderer's thread: each one asked for as the last is shown.
      auto next_picture = [&w] {
        const int shown = w.pictures();
        w.invalidate();
        const auto t0 = Clock::now();
        while (w.pictures() == shown && ms_since(t0) < 60000) {
          w.frame();
          w.wait(0.001);
        }
        return ms_since(t0);
      };
      for (int i = 0; i < 5; ++i) next_picture();
      const int frames = size <= 512 ? 30 : 15;
      std::vector<double> picture_ms;
      auto t0 = Clock::now();
      for (int i = 0; i < frames; ++i) picture_ms.push_back(next_picture());
      const double seconds = ms_since(t0) / 1000;
      std::printf("window pictures per second %dx%d: %.1f (asked for to shown, median %.1f ms)\n", size, size,
                  frames / seconds, median(picture_ms));
    }
  }
  std::printf("load average after: %s\n", load_average().c_str());
  return 0;
}
