// The live window's panels: the shader and scene editors, parameters, the side panel's tabs
// (cameras, trace) and the HUD.
#include "window_state.h"

namespace lightshop::live {

namespace {

std::string camera_label(const scene::Camera& c) {
  return c.name.empty() ? "#" + std::to_string(c.id) : c.name + " (#" + std::to_string(c.id) + ")";
}

}  // namespace

void Window::State::editor_panel(float width, float height) {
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
            marks.push_back({p.begin, p.end, p.severity == Severity::Error,
                             p.summary + (p.message.find('\n') != std::string::npos
                                              ? p.message.substr(p.message.find('\n'))
                                              : "")});
        ImVec2 size(-1, ImGui::GetContentRegionAvail().y - problems_height);
        ui::EditorState& state = editors[d == Document::Shader ? 0 : 1];
        if (ui::code_editor(d == Document::Shader ? "##shader" : "##scene", doc, d == Document::Shader, marks,
                            state, size)) {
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
  ImGui::Text("%zu error%s, %zu other%s", errors, errors == 1 ? "" : "s", session->problems().size() - errors,
              session->problems().size() - errors == 1 ? "" : "s");
  ImGui::BeginChild("problems", ImVec2(0, 0), false);
  int index = 0;
  for (const Problem& p : session->problems()) {
    ImVec4 c = p.severity == Severity::Error ? ImVec4(1, 0.45f, 0.45f, 1) : ImVec4(0.95f, 0.8f, 0.3f, 1);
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

bool Window::State::parameter(Parameter& p) {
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
  if (ImGui::IsItemActive()) interacting = true;
  ImGui::PopID();
  if (changed) session->parameters().set(p, v);
  return changed;
}

void Window::State::side_panel(float x, float y, float width, float height) {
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
        if (parameter(p))
          change([name = p.info.name](Session& s, runtime::Renderer&) {
            if (Parameter* q = s.parameters().find(name)) s.apply(*q);
          });
      ImGui::Spacing();
      if (ImGui::Button("Save parameters")) {
        change([this](Session& s, runtime::Renderer&) {
          std::string error = s.save_parameters();
          message =
              error.empty() ? "parameters saved to " + options.session.scene.string() + " [uniforms]" : error;
        });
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

void Window::State::camera_tab() {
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
        moving.reset();
        change([id = c.id](Session& s, runtime::Renderer&) { s.choose_camera(id); });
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
    if (ImGui::IsItemActive()) interacting = true;
  };
  number(keys.focus, 1e-3f, 0.005f);
  for (const std::string& k : keys.lens) number(k, 0.0f, 0.002f);
  if (cam->form == scene::Camera::Form::LookAt) number("fov", 1.0f, 0.1f);
  if (ImGui::Button("Reset camera (Alt+Home)")) {
    reset_camera(cam->id);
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

void Window::State::hud() {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(view_x) + 8, static_cast<float>(view_y) + 8));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("HUD", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  int w = std::max(1, static_cast<int>(std::lround(options.width * shown_scale)));
  int h = std::max(1, static_cast<int>(std::lround(options.height * shown_scale)));
  // Frames are presented only when something changed: an idle window has no frame rate.
  const double frame_ms = worker->last_frame_ms();
  if (fps >= 0.5)
    ImGui::Text("frame %.1f ms  %.0f fps", frame_ms, fps);
  else
    ImGui::Text("frame %.1f ms  idle", frame_ms);
  if (worker->drawing() && worker->refine_count() > 0) {
    // A refinement: frames of one sample each, averaged; the estimate from the last frame's time.
    const int left = worker->refine_count() - worker->refined();
    ImGui::TextColored(ImVec4(1, 0.86f, 0.35f, 1), "refining %d/%d frames (about %.1f s to go)",
                       worker->refined(), worker->refine_count(), left * worker->last_frame_ms() / 1000);
  } else if (worker->drawing()) {
    ImGui::TextColored(ImVec4(1, 0.86f, 0.35f, 1), "rendering %.0f%% (about %.1f s a frame)",
                       100 * worker->progress(), worker->full_frame_ms() / 1000);
  } else if (worker->refine_count() > 0 && worker->refined() == worker->refine_count()) {
    ImGui::Text("refined: %d frames averaged", worker->refine_count());
  }
  ImGui::Text("output %dx%d", options.width, options.height);
  if (shown_scale < 1) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "(drawing %dx%d)", w, h);
  }
  ImGui::TextUnformatted(renderer_name.c_str());
  if (showing_preview && session->preview()) {
    const Preview& p = *session->preview();
    ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1),
                       "PREVIEW %dx%d (reference interpreter, %.0f ms): building...", p.image.width,
                       p.image.height, p.ms);
  }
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

}  // namespace lightshop::live
