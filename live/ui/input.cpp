// Keys and the mouse in the live window's view: camera navigation (orbit, pan, dolly), shortcuts,
// Ctrl+click, which traces a pixel into the Trace tab, and Shift+click, which focuses there.
#include "window_state.h"

namespace lightshop::live {

namespace {

// Radians of orbit per pixel dragged, and per key-press frame.
constexpr double kOrbitPerPixel = 0.006, kOrbitPerKey = 0.03;
constexpr double kPanPerPixel = 0.002, kPanPerKey = 0.02;
constexpr double kDollyPerWheel = 0.9, kDollyPerKey = 0.97;
// A step of the playback time: one frame of `lsrender --fps`'s default.
constexpr double kPlaybackFps = 24.0;

}  // namespace

void Window::State::global_keys() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    std::string error = session->save(tab);
    message = error.empty() ? "saved " + session->document(tab).path.string() : error;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) screenshot();
  // F11 held: a numbered sequence, one frame each time the renderer has drawn the last.
  const bool record = glfwGetKey(window, GLFW_KEY_F11) == GLFW_PRESS && session->ready() && !session->stale();
  if (record && !recorder.recording())
    recorder.start(options.captures, options.session.shader.stem().string() + "-rec");
  if (!record && recorder.recording()) {
    recorder.stop();
    message = "recorded " + std::to_string(recorder.frames()) + " frames";
  }
  if (recorder.recording() && !recording_frame) {
    recording_frame = true;
    change(
        [this](Session& s, runtime::Renderer& r) {
          recording_frame = false;
          if (!recorder.recording() || s.stale()) return;
          try {
            recorder.frame(r, options.width, options.height, command(options.width, options.height));
          } catch (const runtime::Error& e) {
            message = std::string("recording stopped: ") + e.what();
            recorder.stop();
          }
        },
        true);
  }
  // Camera keys: Alt with the arrows (orbit), Alt+Shift+arrows (pan), Alt+PageUp/PageDown (dolly), Alt+Home
  // (reset).
  if (!io.KeyAlt || io.WantCaptureKeyboard) return;
  std::optional<scene::Camera> cam = view_camera();
  if (!cam) return;
  auto down = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
  double h = (down(GLFW_KEY_RIGHT) ? 1 : 0) - (down(GLFW_KEY_LEFT) ? 1 : 0);
  double v = (down(GLFW_KEY_UP) ? 1 : 0) - (down(GLFW_KEY_DOWN) ? 1 : 0);
  if (h != 0 || v != 0)
    move(io.KeyShift ? pan(*cam, -h * kPanPerKey, -v * kPanPerKey)
                     : orbit(*cam, -h * kOrbitPerKey, v * kOrbitPerKey));
  if (down(GLFW_KEY_PAGE_UP)) move(dolly(*cam, kDollyPerKey));
  if (down(GLFW_KEY_PAGE_DOWN)) move(dolly(*cam, 1 / kDollyPerKey));
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) reset_camera(cam->id);
}

void Window::State::set_play_time(double t) {
  if (playing)
    start = Clock::now() -
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t - options.time));
  else
    paused_at = t;
}

// Alt+P plays or pauses the time (LiTime() and the scene's tracks), Alt+, and Alt+. step it a
// frame (1/24 s) back and forth, with Shift a second, and Alt+0 puts it back to --time. Each press
// counts, however fast they come (the key queue gives each its own pass).
void Window::State::playback_keys() {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.KeyAlt || io.WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) {
    const double now = play_time();
    playing = !playing;
    set_play_time(now);
    message = playing ? "playing" : "paused at " + std::to_string(now) + " s";
  }
  const double step = io.KeyShift ? 1.0 : 1.0 / kPlaybackFps;
  double t = play_time();
  bool stepped = false;
  if (ImGui::IsKeyPressed(GLFW_KEY_PERIOD, false)) t += step, stepped = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_COMMA, false)) t -= step, stepped = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_0, false)) t = options.time, stepped = true;
  if (stepped) set_play_time(std::max(std::min(0.0, options.time), t));
}

void Window::State::view_mouse() {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= view_x && m.x < view_x + view_w && m.y >= view_y && m.y < view_y + view_h;
  std::optional<scene::Camera> cam = view_camera();
  if (!cam) return;
  // Right drag orbits, Shift+right or middle drag pans, the wheel dollies; the left button is the program's
  // (LiMouse).
  const bool orbit_button = ImGui::IsMouseDown(ImGuiMouseButton_Right),
             pan_button = ImGui::IsMouseDown(ImGuiMouseButton_Middle);
  if (!dragging && inside && !io.WantCaptureMouse &&
      (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle))) {
    dragging = true;
    drag_last = m;
  }
  if (dragging && !orbit_button && !pan_button) dragging = false;
  if (dragging) {
    const double dx = m.x - drag_last.x, dy = m.y - drag_last.y;
    drag_last = m;
    if (dx != 0 || dy != 0) {
      if (pan_button || io.KeyShift)
        move(pan(*cam, -dx * kPanPerPixel, dy * kPanPerPixel));
      else
        move(orbit(*cam, -dx * kOrbitPerPixel, -dy * kOrbitPerPixel));
    }
    interacting = true;
  }
  if (inside && !io.WantCaptureMouse && io.MouseWheel != 0)
    move(dolly(*cam, std::pow(kDollyPerWheel, io.MouseWheel)));
  if (inside && !io.WantCaptureMouse && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
    trace_at(m.x, m.y);
  // Shift+clicks, each where it was made, in order.
  while (!focus_clicks.empty()) {
    const auto [x, y] = focus_clicks.front();
    focus_clicks.pop_front();
    focus_at(x, y);
  }
}

// Focuses the camera shown at the depth seen through the output pixel under window point (wx, wy),
// as `lsrender --focus-at X,Y` would for the state shown. A point beside the frame does nothing.
void Window::State::focus_at(double wx, double wy) {
  const FrameFit fit = fit_frame(view_x, view_y, view_w, view_h, options.width, options.height);
  std::optional<std::pair<int, int>> pixel = pixel_at(fit, options.width, options.height, wx, wy);
  std::optional<scene::Camera> cam = view_camera();
  if (!pixel || !cam) return;
  const Session::Focus f =
      session->focus_at(*cam, pixel->first, pixel->second, options.width, options.height);
  if (!f.camera) {
    message = f.error;
    return;
  }
  move(f.camera);
  focused = Focused{pixel->first, pixel->second, f.depth, f.distance};
  char text[160];
  std::snprintf(text, sizeof text, "focused at pixel (%d, %d): depth %.6g, focal distance %.6g", pixel->first,
                pixel->second, f.depth, f.distance);
  message = text;
}

// Traces the output pixel under window point (wx, wy), as `lsrender --trace X,Y` would for
// the state shown.
void Window::State::trace_at(double wx, double wy) {
  const FrameFit fit = fit_frame(view_x, view_y, view_w, view_h, options.width, options.height);
  std::optional<std::pair<int, int>> pixel = pixel_at(fit, options.width, options.height, wx, wy);
  if (!pixel) return;
  traced_pixel = pixel;
  trace_text = trace_report(session->trace_pixel(pixel->first, pixel->second, options.width, options.height,
                                                 renderer->frame().time));
  show_trace = true;
  message = "traced pixel (" + std::to_string(pixel->first) + ", " + std::to_string(pixel->second) +
            ") from the lower-left";
}

// A square around the traced pixel (at least 7 window pixels wide).
void Window::State::trace_marker() {
  if (!traced_pixel) return;
  const FrameFit fit = fit_frame(view_x, view_y, view_w, view_h, options.width, options.height);
  const double x = fit.x + traced_pixel->first * fit.scale;
  const double y = fit.y + (options.height - 1 - traced_pixel->second) * fit.scale;
  const double pad = std::max(0.0, (7 - fit.scale) / 2);
  ImGui::GetForegroundDrawList()->AddRect(
      ImVec2(static_cast<float>(x - pad), static_cast<float>(y - pad)),
      ImVec2(static_cast<float>(x + fit.scale + pad), static_cast<float>(y + fit.scale + pad)),
      IM_COL32(255, 220, 90, 255), 0.0f, 0, 2.0f);
}

}  // namespace lightshop::live
