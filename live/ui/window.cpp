// The live window's front end: Dear ImGui on the GLFW window of a runtime::Context. Everything it
// shows comes from the Session (lightshop_live); this file only lays it out and turns input into
// session calls.
#define GLFW_INCLUDE_NONE
#include "lightshop/live/window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"
#include "editor.h"
#include "imgui.h"
#include "lightshop/live/adaptive.h"
#include "lightshop/live/capture.h"
#include "lightshop/live/frame_pixel.h"
#include "lightshop/live/navigation.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "probe.h"

namespace lightshop::live {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Radians of orbit per pixel dragged, and per key-press frame.
constexpr double kOrbitPerPixel = 0.006, kOrbitPerKey = 0.03;
constexpr double kPanPerPixel = 0.002, kPanPerKey = 0.02;
constexpr double kDollyPerWheel = 0.9, kDollyPerKey = 0.97;

std::string shell_quote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:") ==
          std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string camera_label(const scene::Camera& c) {
  return c.name.empty() ? "#" + std::to_string(c.id) : c.name + " (#" + std::to_string(c.id) + ")";
}

}  // namespace

struct Window::State {
  WindowOptions options;
  std::unique_ptr<runtime::Context> context;
  std::unique_ptr<runtime::Renderer> renderer;
  std::unique_ptr<Session> session;
  GLFWwindow* window = nullptr;
  AdaptiveResolution adaptive;
  Recorder recorder;
  ui::Probe probe{""};
  ui::EditorState editors[2];
  Document tab = Document::Shader;
  std::optional<Document> select_tab;
  FrameTimes times;
  Clock::time_point start = Clock::now();
  bool need_draw = true;
  bool drawn_once = false;
  double last_scale = 1.0;
  double last_draw_ms = 0;
  bool announce_slow = false;  // a slow full frame comes next: say so first
  int frames = 0, draws = 0;
  double fps = 0;
  Clock::time_point fps_since = Clock::now();
  int fps_frames = 0;
  std::string message;  // the last action's outcome (saved, screenshot, ...)
  std::string last_capture;
  int view_x = 0, view_y = 0, view_w = 1, view_h = 1;  // window pixels, top-left origin
  std::map<std::string, std::array<float, 4>> rects;   // widget rectangles, for the probe
  bool dragging = false;
  ImVec2 drag_last{0, 0};
  // The pixel debugger: Ctrl+click in the view traces that pixel into the Trace tab.
  std::optional<std::pair<int, int>> traced_pixel;
  std::string trace_text;
  bool show_trace = false;  // select the Trace tab at the next frame
  std::string renderer_name;
  // Dear ImGui 1.86 reads keys as states at each frame: a key pressed and released between two
  // frames (a quick tap on a slow frame) would be missed. Such keys are held down for one frame.
  std::vector<int> pressed_since_frame, tapped, release_next;
  Clock::time_point last_activity = Clock::now();  // the last input event or change

  void rect(const std::string& name) {
    ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    rects[name] = {a.x, a.y, b.x, b.y};
  }
  std::string command(int width, int height) const {
    std::string text;
    for (const std::string& a : session->lsrender_arguments(width, height, renderer->frame().time))
      text += (text.empty() ? "" : " ") + shell_quote(a);
    return text + " -o OUT.png";
  }
  std::optional<scene::Camera> view_camera() const {
    const int id = session->view_camera();
    const auto& cams = session->cameras();
    if (id < 0 || id >= static_cast<int>(cams.size())) return std::nullopt;
    return cams[static_cast<size_t>(id)];
  }
  void move(const std::optional<scene::Camera>& moved) {
    if (!moved) return;
    session->move_camera(*moved);
    adaptive.interacting(Clock::now());
    need_draw = true;
  }

  void screenshot() {
    if (!session->ready()) {
      message = "no frame yet: nothing to capture";
      return;
    }
    fs::path path = next_numbered(options.captures, options.session.shader.stem().string());
    try {
      write_screenshot(*renderer, options.width, options.height, path,
                       command(options.width, options.height));
      last_capture = path.string();
      message = "screenshot " + path.string();
      if (!options.quiet) std::cerr << "lsrender: wrote " << path.string() << "\n";
    } catch (const runtime::Error& e) {
      message = std::string("screenshot failed: ") + e.what();
    }
  }

  void global_keys() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
      std::string error = session->save(tab);
      message = error.empty() ? "saved " + session->document(tab).path.string() : error;
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) screenshot();
    // F11 held: a numbered sequence, one frame per window frame.
    const bool record =
        glfwGetKey(window, GLFW_KEY_F11) == GLFW_PRESS && session->ready() && !session->stale();
    if (record && !recorder.recording())
      recorder.start(options.captures, options.session.shader.stem().string() + "-rec");
    if (!record && recorder.recording()) {
      recorder.stop();
      message = "recorded " + std::to_string(recorder.frames()) + " frames";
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
    if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) {
      session->reset_camera(cam->id);
      need_draw = true;
    }
  }

  void view_mouse() {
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
      adaptive.interacting(Clock::now());
    }
    if (inside && !io.WantCaptureMouse && io.MouseWheel != 0)
      move(dolly(*cam, std::pow(kDollyPerWheel, io.MouseWheel)));
    if (inside && !io.WantCaptureMouse && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
      trace_at(m.x, m.y);
  }

  // Traces the output pixel under window point (wx, wy), as `lsrender --trace X,Y` would for
  // the state shown.
  void trace_at(double wx, double wy) {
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
  void trace_marker() {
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

  void editor_panel(float width, float height) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("Editor", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
    const float problems_height = std::min(170.0f, height * 0.3f);
    if (ImGui::BeginTabBar("documents")) {
      for (Document d : kDocuments) {
        EditorDocument& doc = session->document(d);
        std::string title = doc.path.filename().string() + (doc.modified() ? " *" : "") +
                            (doc.missing ? " (missing)" : "") + "###" +
                            (d == Document::Shader ? "shader" : "scene");
        ImGuiTabItemFlags flags = select_tab == d ? ImGuiTabItemFlags_SetSelected : 0;
        bool open = ImGui::BeginTabItem(title.c_str(), nullptr, flags);
        rect(d == Document::Shader ? "tab:shader" : "tab:scene");
        if (open) {
          tab = d;
          std::vector<ui::EditorMark> marks;
          for (const Problem& p : session->problems())
            if (p.document == d && p.code != "missing" && p.code != "changed")
              marks.push_back({p.begin, p.end, p.severity == compiler::Severity::Error,
                               p.summary + (p.message.find('\n') != std::string::npos
                                                ? p.message.substr(p.message.find('\n'))
                                                : "")});
          ImVec2 size(-1, ImGui::GetContentRegionAvail().y - problems_height);
          ui::EditorState& state = editors[d == Document::Shader ? 0 : 1];
          if (ui::code_editor(d == Document::Shader ? "##shader" : "##scene", doc, d == Document::Shader,
                              marks, state, size)) {
            session->edited(d, Clock::now());
            state.seen_version = doc.version;  // our own change: the widget keeps the keyboard
          }
          rects[d == Document::Shader ? "editor:shader" : "editor:scene"] = {
              state.rect_min.x, state.rect_min.y, state.rect_max.x, state.rect_max.y};
          ImGui::EndTabItem();
        }
      }
      select_tab.reset();
      ImGui::EndTabBar();
    }
    // The problems, clickable: the cursor goes to the place.
    ImGui::Separator();
    size_t errors = session->error_count();
    ImGui::Text("%zu error%s, %zu other%s", errors, errors == 1 ? "" : "s",
                session->problems().size() - errors, session->problems().size() - errors == 1 ? "" : "s");
    ImGui::BeginChild("problems", ImVec2(0, 0), false);
    int index = 0;
    for (const Problem& p : session->problems()) {
      ImVec4 c =
          p.severity == compiler::Severity::Error ? ImVec4(1, 0.45f, 0.45f, 1) : ImVec4(0.95f, 0.8f, 0.3f, 1);
      ImGui::PushStyleColor(ImGuiCol_Text, c);
      std::string label = p.summary + "##problem" + std::to_string(index);
      if (ImGui::Selectable(label.c_str()) && p.document) {
        select_tab = *p.document;
        editors[*p.document == Document::Shader ? 0 : 1].jump = p.begin;
      }
      ImGui::PopStyleColor();
      if (ImGui::IsItemHovered() && p.message.find('\n') != std::string::npos)
        ImGui::SetTooltip("%s", p.message.c_str());
      rect("problem:" + std::to_string(index++));
    }
    ImGui::EndChild();
    ImGui::End();
  }

  bool parameter(Parameter& p) {
    std::vector<double> v = p.value;
    bool changed = false;
    const char* label = p.label.c_str();
    ImGui::PushID(p.info.name.c_str());
    const float item_width = ImGui::CalcItemWidth();  // the control without its label
    const int n = p.info.components;
    auto finish_step = [&] {
      if (p.step > 0 && !p.info.is_integer)
        for (double& x : v)
          x = (p.info.metadata.min ? *p.info.metadata.min : 0.0) +
              std::round((x - (p.info.metadata.min ? *p.info.metadata.min : 0.0)) / p.step) * p.step;
    };
    switch (p.control) {
      case Control::Checkbox: {
        bool b = v[0] != 0;
        if ((changed = ImGui::Checkbox(label, &b))) v[0] = b ? 1 : 0;
        break;
      }
      case Control::Slider: {
        if (p.info.is_integer) {
          int i = static_cast<int>(v[0]);
          if ((changed = ImGui::SliderInt(label, &i, static_cast<int>(p.min), static_cast<int>(p.max))))
            v[0] = i;
        } else {
          float f = static_cast<float>(v[0]);
          if ((changed = ImGui::SliderFloat(label, &f, static_cast<float>(p.min), static_cast<float>(p.max))))
            v[0] = f, finish_step();
        }
        break;
      }
      case Control::Color: {
        float c[4] = {0, 0, 0, 1};
        for (int i = 0; i < n; ++i) c[i] = static_cast<float>(v[static_cast<size_t>(i)]);
        changed = n == 4 ? ImGui::ColorEdit4(label, c, ImGuiColorEditFlags_Float)
                         : ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float);
        if (changed)
          for (int i = 0; i < n; ++i) v[static_cast<size_t>(i)] = c[i];
        break;
      }
      case Control::Drag:
      case Control::Vector:
      case Control::Matrix: {
        const float speed = p.step > 0 ? static_cast<float>(p.step) : 0.01f;
        const float lo = p.info.metadata.min ? static_cast<float>(*p.info.metadata.min) : 0.0f;
        const float hi = p.info.metadata.max ? static_cast<float>(*p.info.metadata.max) : 0.0f;
        if (p.info.is_bool) {
          for (int i = 0; i < n; ++i) {
            bool b = v[static_cast<size_t>(i)] != 0;
            if (i) ImGui::SameLine();
            ImGui::PushID(i);
            if (ImGui::Checkbox(i + 1 == n ? label : "", &b))
              v[static_cast<size_t>(i)] = b ? 1 : 0, changed = true;
            ImGui::PopID();
          }
        } else if (p.info.is_integer) {
          int iv[4] = {0, 0, 0, 0};
          for (int i = 0; i < n && i < 4; ++i) iv[i] = static_cast<int>(v[static_cast<size_t>(i)]);
          changed = ImGui::DragScalarN(label, ImGuiDataType_S32, iv, std::min(n, 4), std::max(speed, 0.2f),
                                       p.info.metadata.min ? &iv[0] : nullptr, nullptr);
          if (changed)
            for (int i = 0; i < n && i < 4; ++i) v[static_cast<size_t>(i)] = iv[i];
        } else {
          const int columns = n <= 4 ? n : (n == 9 ? 3 : n == 4 ? 2 : 4);
          for (int row = 0; row * columns < n; ++row) {
            float f[4] = {0, 0, 0, 0};
            for (int i = 0; i < columns; ++i)
              f[i] = static_cast<float>(v[static_cast<size_t>(row * columns + i)]);
            ImGui::PushID(row);
            bool c = ImGui::DragScalarN(row == 0 ? label : "", ImGuiDataType_Float, f, columns, speed,
                                        p.info.metadata.min ? &lo : nullptr,
                                        p.info.metadata.max ? &hi : nullptr, "%.4g");
            ImGui::PopID();
            if (c) {
              changed = true;
              for (int i = 0; i < columns; ++i) v[static_cast<size_t>(row * columns + i)] = f[i];
            }
          }
          if (changed) finish_step();
        }
        break;
      }
    }
    {
      ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      rects["param:" + p.info.name] = {a.x, a.y, a.x + item_width, b.y};
    }
    if (ImGui::IsItemHovered() && !p.info.metadata.help.empty())
      ImGui::SetTooltip("%s", p.info.metadata.help.c_str());
    if (ImGui::IsItemActive()) adaptive.interacting(Clock::now());
    ImGui::PopID();
    if (changed) session->parameters().set(p, v);
    return changed;
  }

  void side_panel(float x, float y, float width, float height) {
    ImGui::SetNextWindowPos(ImVec2(x, y));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("Controls", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (ImGui::BeginTabBar("controls")) {
      const bool parameters_open = ImGui::BeginTabItem("Parameters");
      rect("tab:parameters");
      if (parameters_open) {
        if (session->parameters().list().empty()) ImGui::TextDisabled("The program declares no uniforms.");
        for (Parameter& p : session->parameters().list())
          if (parameter(p)) {
            session->apply(p);
            need_draw = true;
          }
        ImGui::Spacing();
        if (ImGui::Button("Save parameters")) {
          std::string error = session->save_parameters();
          message =
              error.empty() ? "parameters saved to " + options.session.scene.string() + " [uniforms]" : error;
          need_draw = true;
        }
        rect("button:save-parameters");
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("Write these values into the scene file's [uniforms] (atomically)");
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Camera")) {
        camera_tab();
        ImGui::EndTabItem();
      }
      const bool trace_open =
          ImGui::BeginTabItem("Trace", nullptr, show_trace ? ImGuiTabItemFlags_SetSelected : 0);
      rect("tab:trace");
      if (trace_open) {
        if (trace_text.empty()) {
          ImGui::TextWrapped(
              "Ctrl+click a pixel of the frame to trace it: every statement the program ran for that "
              "pixel, in source order, with its values (what lsrender --trace X,Y prints).");
        } else {
          ImGui::InputTextMultiline("##trace", trace_text.data(), trace_text.size() + 1,
                                    ImVec2(-1, -ImGui::GetFrameHeightWithSpacing()),
                                    ImGuiInputTextFlags_ReadOnly);
          rect("text:trace");
        }
        ImGui::EndTabItem();
      }
      show_trace = false;
      if (ImGui::BeginTabItem("Capture")) {
        if (ImGui::Button("Screenshot (F12)")) screenshot();
        rect("button:screenshot");
        ImGui::TextWrapped(
            "Hold F11 to record a numbered sequence. Files go to %s as %s-NNNN.png (recordings "
            "%s-rec-NNNN.png); "
            "each PNG holds the lsrender command that renders it headless.",
            options.captures.string().c_str(), options.session.shader.stem().string().c_str(),
            options.session.shader.stem().string().c_str());
        if (recorder.recording())
          ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording: %d frames", recorder.frames());
        if (!last_capture.empty()) ImGui::TextWrapped("last: %s", last_capture.c_str());
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
    if (!message.empty()) ImGui::TextWrapped("%s", message.c_str());
    ImGui::End();
  }

  void camera_tab() {
    const auto& cams = session->cameras();
    int current = session->view_camera();
    if (cams.empty()) {
      ImGui::TextDisabled("The scene has no cameras.");
      return;
    }
    std::string preview = current >= 0 && current < static_cast<int>(cams.size())
                              ? camera_label(cams[static_cast<size_t>(current)])
                              : "";
    if (ImGui::BeginCombo("camera", preview.c_str())) {
      for (const scene::Camera& c : cams)
        if (ImGui::Selectable(camera_label(c).c_str(), c.id == current)) {
          session->choose_camera(c.id);
          need_draw = true;
        }
      ImGui::EndCombo();
    }
    rect("combo:camera");
    std::optional<scene::Camera> cam = view_camera();
    if (!cam) return;
    LensKeys keys = lens_keys(*cam);
    auto number = [&](const std::string& key, float lo, float speed) {
      float f = static_cast<float>(attribute(*cam, key));
      if (ImGui::DragFloat(key.c_str(), &f, speed, lo, 1e6f, "%.4g")) {
        scene::Camera changed = *cam;
        if (set_attribute(changed, key, f).empty()) move(changed);
      }
      rect("camera:" + key);
      if (ImGui::IsItemActive()) adaptive.interacting(Clock::now());
    };
    number(keys.focus, 1e-3f, 0.005f);
    for (const std::string& k : keys.lens) number(k, 0.0f, 0.002f);
    if (cam->form == scene::Camera::Form::LookAt) number("fov", 1.0f, 0.1f);
    if (ImGui::Button("Reset camera (Alt+Home)")) {
      session->reset_camera(cam->id);
      need_draw = true;
    }
    rect("button:reset-camera");
    ImGui::TextWrapped(
        "In the view: right drag orbits, Shift+right or middle drag pans, the wheel dollies. Keys: "
        "Alt+arrows orbit, Alt+Shift+arrows pan, Alt+PageUp/PageDown dolly.");
    ImGui::TextDisabled("the same as --set:");
    for (const std::string& a : camera_set_arguments(*cam))
      if (a.find("." + keys.focus + "=") != std::string::npos || a.find(".aperture=") != std::string::npos ||
          a.find(".lens_") != std::string::npos)
        ImGui::TextDisabled("  --set %s", a.c_str());
  }

  void hud() {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(view_x) + 8, static_cast<float>(view_y) + 8));
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("HUD", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    int w = std::max(1, static_cast<int>(std::lround(options.width * last_scale)));
    int h = std::max(1, static_cast<int>(std::lround(options.height * last_scale)));
    ImGui::Text("frame %.1f ms  %.0f fps", last_draw_ms, fps);
    ImGui::Text("output %dx%d", options.width, options.height);
    if (last_scale < 1) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "(drawing %dx%d)", w, h);
    }
    ImGui::TextUnformatted(renderer_name.c_str());
    if (session->stale()) {
      ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "STALE: the last good frame; fix the errors to render");
      // A frame around the stale image, over everything.
      ImGui::GetForegroundDrawList()->AddRect(
          ImVec2(static_cast<float>(view_x) + 1, static_cast<float>(view_y) + 1),
          ImVec2(static_cast<float>(view_x + view_w) - 1, static_cast<float>(view_y + view_h) - 1),
          IM_COL32(255, 80, 60, 255), 0.0f, 0, 3.0f);
    }
    if (!session->ready()) ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "no frame yet");
    ImGui::End();
  }

  json state() const {
    json j;
    j["frames"] = frames;
    j["draws"] = draws;
    j["generation"] = session->generation();
    j["stale"] = session->stale();
    j["ready"] = session->ready();
    j["scale"] = last_scale;
    int wx = 0, wy = 0;
    glfwGetWindowPos(window, &wx, &wy);
    j["window"] = {wx, wy};
    j["view"] = {view_x, view_y, view_x + view_w, view_y + view_h};
    json r = json::object();
    for (const auto& [name, v] : rects) r[name] = {v[0], v[1], v[2], v[3]};
    j["rects"] = r;
    json problems = json::array();
    for (const Problem& p : session->problems())
      problems.push_back(
          {{"document", p.document ? (*p.document == Document::Shader ? "shader" : "scene") : ""},
           {"severity", p.severity == compiler::Severity::Error ? "error" : "warning"},
           {"code", p.code},
           {"line", p.line},
           {"column", p.column},
           {"message", p.summary}});
    j["problems"] = problems;
    json params = json::object();
    for (const Parameter& p : session->parameters().list()) params[p.info.name] = p.value;
    j["parameters"] = params;
    json keys = json::array();
    for (uint32_t k : renderer->frame().keys) keys.push_back(k);
    j["keys"] = keys;
    j["mouse"] = {renderer->frame().mouse[0], renderer->frame().mouse[1], renderer->frame().mouse[2],
                  renderer->frame().mouse[3]};
    j["camera"] = session->view_camera();
    j["editor_active"] = editors[0].active || editors[1].active;
    j["last_capture"] = last_capture;
    j["message"] = message;
    j["trace"] = trace_text;
    j["command"] = command(options.width, options.height);
    j["times"] = {{"ui_ms", times.ui}, {"render_ms", times.render}, {"present_ms", times.present}};
    return j;
  }
};

namespace {
// Installed before ImGui's own callback, which calls it first and then records the key's state.
void remember_taps(GLFWwindow* window, int key, int, int action, int) {
  auto* s = static_cast<Window::State*>(glfwGetWindowUserPointer(window));
  if (!s || key < 0 || key >= 512) return;
  s->last_activity = Clock::now();
  if (action == GLFW_PRESS) s->pressed_since_frame.push_back(key);
  if (action == GLFW_RELEASE && std::find(s->pressed_since_frame.begin(), s->pressed_since_frame.end(),
                                          key) != s->pressed_since_frame.end())
    s->tapped.push_back(key);
}
}  // namespace

Window::Window(WindowOptions options) : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.options = std::move(options);
  s.context =
      runtime::create_context(runtime::Backend::Window, s.options.window_width, s.options.window_height,
                              "LightShop — " + s.options.session.shader.filename().string());
  s.window = static_cast<GLFWwindow*>(s.context->native_window());
  s.renderer = std::make_unique<runtime::Renderer>(*s.context);
  s.session = std::make_unique<Session>(*s.renderer, s.options.session);
  s.probe = ui::Probe(s.options.probe);
  s.renderer_name = s.context->description();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, and nothing is written into the working folder
  ImGui::StyleColorsDark();
  glfwSetWindowUserPointer(s.window, &s);
  glfwSetKeyCallback(s.window, remember_taps);
  ImGui_ImplGlfw_InitForOpenGL(s.window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

const FrameTimes& Window::times() const {
  return s_->times;
}
Session& Window::session() {
  return *s_->session;
}
runtime::Renderer& Window::renderer() {
  return *s_->renderer;
}
void Window::invalidate() {
  s_->need_draw = true;
}

bool Window::frame() {
  State& s = *s_;
  const runtime::Gl& gl = s.context->gl();
  auto t0 = Clock::now();
  const bool probing = s.probe.take_request();
  int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
  s.context->window_size(fb_w, fb_h);
  glfwGetWindowSize(s.window, &win_w, &win_h);
  if (fb_w < 1 || fb_h < 1) {
    s.context->present();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return s.context->window_open();
  }

  // Layout: the editor on the left, the frame on the right above the controls.
  const float W = static_cast<float>(win_w), H = static_cast<float>(win_h);
  const float editor_w = s.options.draw_ui ? std::floor(W * 0.42f) : 0;
  const float controls_h = s.options.draw_ui ? std::floor(std::min(300.0f, H * 0.38f)) : 0;
  s.view_x = static_cast<int>(editor_w);
  s.view_y = 0;
  s.view_w = std::max(1, static_cast<int>(W - editor_w));
  s.view_h = std::max(1, static_cast<int>(H - controls_h));

  {
    ImGuiIO& io = ImGui::GetIO();
    std::vector<int> released = std::move(s.release_next), later;
    s.release_next.clear();
    for (int key : released) io.KeysDown[key] = false;
    for (int key : s.tapped) {
      // A key released this frame needs a frame up before it can be seen pressed again.
      if (std::find(released.begin(), released.end(), key) != released.end()) {
        later.push_back(key);
      } else if (!io.KeysDown[key]) {
        io.KeysDown[key] = true;
        s.release_next.push_back(key);
      }
    }
    s.tapped = std::move(later);
    s.pressed_since_frame.clear();
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  {
    const ImGuiIO& io = ImGui::GetIO();
    bool input = io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 ||
                 !io.InputQueueCharacters.empty();
    for (bool down : io.MouseDown) input = input || down;
    if (input || s.need_draw) s.last_activity = Clock::now();
  }
  const auto now = Clock::now();
  if (s.options.draw_ui) {
    s.global_keys();
    s.view_mouse();
    s.editor_panel(editor_w, H);
    s.side_panel(editor_w, H - controls_h, W - editor_w, controls_h);
    s.hud();
    s.trace_marker();
  }
  if (s.session->poll(now)) s.need_draw = true;
  auto t_ui = Clock::now();

  // The program's input: keys unless the UI has the keyboard, the cursor over the view.
  runtime::FrameState& fs = s.renderer->frame();
  ImGuiIO& io = ImGui::GetIO();
  float mouse[4] = {0, 0, 0, 0};
  uint32_t keys[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  s.context->input(s.options.width, s.options.height, mouse, keys);
  if (io.WantCaptureKeyboard) std::fill(std::begin(keys), std::end(keys), 0u);
  double mx = 0, my = 0;
  glfwGetCursorPos(s.window, &mx, &my);
  {
    // Fitted in the view as present_into() places it.
    const FrameFit fit = fit_frame(s.view_x, s.view_y, s.view_w, s.view_h, s.options.width, s.options.height);
    mouse[0] = static_cast<float>((mx - fit.x) / fit.scale);
    mouse[1] = static_cast<float>(s.options.height - (my - fit.y) / fit.scale);
    if (io.WantCaptureMouse) mouse[2] = mouse[3] = 0;
  }
  const compiler::ProgramInterface& interface = s.renderer->interface();
  const bool animated = interface.uses_time || interface.uses_keys || interface.uses_mouse;
  if (animated && s.renderer->has_program()) {
    bool input_changed = !std::equal(std::begin(keys), std::end(keys), std::begin(fs.keys)) ||
                         !std::equal(std::begin(mouse), std::end(mouse), std::begin(fs.mouse));
    if (interface.uses_time || input_changed) s.need_draw = true;
  }
  std::copy(std::begin(keys), std::end(keys), std::begin(fs.keys));
  std::copy(std::begin(mouse), std::end(mouse), std::begin(fs.mouse));
  fs.time = s.options.time + std::chrono::duration<double>(now - s.start).count();

  double scale = s.adaptive.scale(now);
  if (!s.need_draw && s.last_scale < 1 && scale >= 1) s.need_draw = true;  // idle again: the full frame
  s.times.render = 0;
  const bool draw = s.need_draw && s.session->ready() && !s.session->stale();
  // A slow full frame blocks the window while it draws: a notice is shown (this frame) first.
  const bool announce = draw && scale >= 1 && s.adaptive.slow() && !s.announce_slow;
  if (announce && s.options.draw_ui) {
    char text[96];
    std::snprintf(text, sizeof text, "rendering %dx%d (about %.1f s)...", s.options.width, s.options.height,
                  s.adaptive.full_frame_ms() / 1000);
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(s.view_x + (s.view_w - size.x) / 2, s.view_y + s.view_h / 2.0f - size.y);
    ImDrawList* fg = ImGui::GetForegroundDrawList();
    fg->AddRectFilled(ImVec2(at.x - 10, at.y - 8), ImVec2(at.x + size.x + 10, at.y + size.y + 8),
                      IM_COL32(0, 0, 0, 200), 4);
    fg->AddText(at, IM_COL32(255, 220, 90, 255), text);
  }
  auto t_render_ui = Clock::now();
  ImGui::Render();
  t_ui += Clock::now() - t_render_ui;
  if (draw) {
    if (announce) {
      s.announce_slow = true;  // the slow frame follows in the next window frame
    } else {
      s.announce_slow = false;
      s.need_draw = false;
      const int w = std::max(1, static_cast<int>(std::lround(s.options.width * scale)));
      const int h = std::max(1, static_cast<int>(std::lround(s.options.height * scale)));
      auto r0 = Clock::now();
      try {
        s.renderer->draw(w, h);
        s.drawn_once = true;
        ++s.draws;
        if (scale >= 1 && !s.options.output.empty())
          runtime::write_image(s.renderer->read_back(), s.options.output, s.options.depth);
      } catch (const runtime::Error& e) {
        s.message = std::string("error[") + e.code() + "]: " + e.what();
      }
      s.last_draw_ms = std::chrono::duration<double, std::milli>(Clock::now() - r0).count();
      s.times.render = s.last_draw_ms;
      s.adaptive.drawn(scale, s.last_draw_ms);
      s.last_scale = scale;
    }
  }
  if (s.recorder.recording() && s.session->ready() && !s.session->stale()) {
    try {
      s.recorder.frame(*s.renderer, s.options.width, s.options.height,
                       s.command(s.options.width, s.options.height));
      s.need_draw = true;  // the recorder drew at full resolution: the window's frame is redrawn
    } catch (const runtime::Error& e) {
      s.message = std::string("recording stopped: ") + e.what();
      s.recorder.stop();
    }
  }

  auto p0 = Clock::now();
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Viewport(0, 0, fb_w, fb_h);
  gl.ClearColor(0.08f, 0.08f, 0.09f, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  // Window coordinates are top-left, framebuffer bottom-left (and may be scaled on HiDPI).
  const double sx = static_cast<double>(fb_w) / std::max(1, win_w),
               sy = static_cast<double>(fb_h) / std::max(1, win_h);
  if (s.drawn_once)
    s.renderer->present_into(
        static_cast<int>(s.view_x * sx), static_cast<int>((H - s.view_y - s.view_h) * sy),
        static_cast<int>(s.view_w * sx), static_cast<int>(s.view_h * sy), s.options.width, s.options.height);
  auto t_ui2 = Clock::now();
  if (s.options.draw_ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  auto t_ui3 = Clock::now();
  ++s.frames;
  if (probing) {
    try {
      s.probe.answer(gl, fb_w, fb_h, s.state());
    } catch (const std::exception& e) {
      std::cerr << "lsrender: probe: " << e.what() << "\n";
    }
  }
  bool open = s.context->present();
  auto t1 = Clock::now();
  s.times.ui = std::chrono::duration<double, std::milli>((t_ui - t0) + (t_ui3 - t_ui2)).count();
  s.times.present = std::chrono::duration<double, std::milli>((t_ui2 - p0) + (t1 - t_ui3)).count();
  ++s.fps_frames;
  if (t1 - s.fps_since > std::chrono::milliseconds(500)) {
    s.fps = s.fps_frames / std::chrono::duration<double>(t1 - s.fps_since).count();
    s.fps_frames = 0;
    s.fps_since = t1;
  }
  return open;
}

void Window::wait(double seconds) {
  // Any input ends the wait at once, so an idle window costs next to nothing and stays responsive.
  if (seconds > 0) glfwWaitEventsTimeout(seconds);
}

bool Window::busy() const {
  const State& s = *s_;
  return s.need_draw || s.dragging || s.recorder.recording() || s.announce_slow ||
         Clock::now() - s.last_activity < std::chrono::seconds(1);
}

int run_window(const WindowOptions& options, const volatile std::sig_atomic_t& stop) {
  Window window(options);
  while (!stop) {
    auto t0 = Clock::now();
    if (!window.frame()) break;
    // About 60 frames a second while something happens; when nothing has for a second, a frame
    // every 100 ms (the files are still looked at) or at the next input.
    const double spent = std::chrono::duration<double>(Clock::now() - t0).count();
    window.wait(window.busy() ? 1.0 / 60 - spent : 0.1);
  }
  return 0;
}

}  // namespace lightshop::live
