// The live window's front end: Dear ImGui on the GLFW window of a runtime::Context. Everything it
// shows comes from the Session (lightshop_live); this file and its neighbours (window_state.h)
// only lay it out and turn input into session calls. Here: the frame loop, captures and the
// probe's view of the window.
#include "window_state.h"

namespace lightshop::live {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:") ==
          std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void Window::State::rect(const std::string& name) {
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[name] = {a.x, a.y, b.x, b.y};
}

std::string Window::State::command(int width, int height) const {
  std::string text;
  for (const std::string& a : session->lsrender_arguments(width, height, renderer->frame().time))
    text += (text.empty() ? "" : " ") + shell_quote(a);
  return text + " -o OUT.png";
}

std::optional<scene::Camera> Window::State::view_camera() const {
  const int id = session->view_camera();
  const auto& cams = session->cameras();
  if (id < 0 || id >= static_cast<int>(cams.size())) return std::nullopt;
  return cams[static_cast<size_t>(id)];
}

void Window::State::move(const std::optional<scene::Camera>& moved) {
  if (!moved) return;
  session->move_camera(*moved);
  adaptive.interacting(Clock::now());
  need_draw = true;
}

void Window::State::screenshot() {
  if (!session->ready()) {
    message = "no frame yet: nothing to capture";
    return;
  }
  fs::path path = next_numbered(options.captures, options.session.shader.stem().string());
  try {
    write_screenshot(*renderer, options.width, options.height, path, command(options.width, options.height));
    last_capture = path.string();
    message = "screenshot " + path.string();
    if (!options.quiet) std::cerr << "lsrender: wrote " << path.string() << "\n";
  } catch (const runtime::Error& e) {
    message = std::string("screenshot failed: ") + e.what();
  }
}

void Window::State::show_preview(const Preview& preview) {
  const runtime::Gl& gl = context->gl();
  const runtime::Image& image = preview.image;
  if (image.width < 1 || image.height < 1) return;
  if (!preview_texture || image.width != preview_width || image.height != preview_height) {
    // Immutable storage: a new size gets a new texture.
    if (preview_texture) gl.DeleteTextures(1, &preview_texture);
    if (!preview_framebuffer) gl.GenFramebuffers(1, &preview_framebuffer);
    gl.GenTextures(1, &preview_texture);
    gl.BindTexture(GL_TEXTURE_2D, preview_texture);
    gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, image.width, image.height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, preview_framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, preview_texture, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    preview_width = image.width;
    preview_height = image.height;
  }
  // The image's top row first; GL's bottom row first.
  std::vector<float> bottom_up(image.rgba.size());
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgba[static_cast<size_t>(image.height - 1 - y) * row], row,
                &bottom_up[static_cast<size_t>(y) * row]);
  gl.BindTexture(GL_TEXTURE_2D, preview_texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, bottom_up.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
  showing_preview = true;
}

void Window::State::present_preview(int x, int y, int width, int height, unsigned target) {
  if (!preview_framebuffer || width < 1 || height < 1) return;
  const runtime::Gl& gl = context->gl();
  // Fitted as Renderer::present_into fits the full frame, so the preview covers the same pixels.
  const double scale =
      std::min(static_cast<double>(width) / options.width, static_cast<double>(height) / options.height);
  const int w = static_cast<int>(options.width * scale), h = static_cast<int>(options.height * scale);
  const int x0 = x + (width - w) / 2, y0 = y + (height - h) / 2;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, preview_framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl.Enable(GL_FRAMEBUFFER_SRGB);  // linear values, encoded by the window's sRGB framebuffer
  gl.BlitFramebuffer(0, 0, preview_width, preview_height, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT,
                     GL_LINEAR);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Window::State::draw_picture(const std::vector<ui::Rect>& dirty, int fb_w, int fb_h, int win_w,
                                 int win_h) {
  const runtime::Gl& gl = context->gl();
  if (!picture_framebuffer || picture_w != fb_w || picture_h != fb_h) {
    if (picture_texture) gl.DeleteTextures(1, &picture_texture);
    if (!picture_framebuffer) gl.GenFramebuffers(1, &picture_framebuffer);
    gl.GenTextures(1, &picture_texture);
    gl.BindTexture(GL_TEXTURE_2D, picture_texture);
    // sRGB as the window's framebuffer: the frame's linear values are encoded on the way in.
    gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_SRGB8_ALPHA8, fb_w, fb_h);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, picture_framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, picture_texture, 0);
    picture_w = fb_w;
    picture_h = fb_h;
  }
  // Window coordinates are top-left, framebuffer bottom-left (and may be scaled on HiDPI).
  const double sx = static_cast<double>(fb_w) / std::max(1, win_w),
               sy = static_cast<double>(fb_h) / std::max(1, win_h);
  const ui::Rect view{view_x, view_y, view_w, view_h};
  ImDrawData* data = options.draw_ui ? ImGui::GetDrawData() : nullptr;
  std::vector<ImVec4> clips;
  for (const ui::Rect& r : dirty) {
    const int x0 = static_cast<int>(std::floor(r.x * sx)),
              x1 = static_cast<int>(std::ceil((r.x + r.width) * sx));
    const int y0 = static_cast<int>(std::floor(r.y * sy)),
              y1 = static_cast<int>(std::ceil((r.y + r.height) * sy));
    gl.BindFramebuffer(GL_FRAMEBUFFER, picture_framebuffer);
    gl.Viewport(0, 0, fb_w, fb_h);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(x0, fb_h - y1, x1 - x0, y1 - y0);
    gl.ClearColor(0.08f, 0.08f, 0.09f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    if (r.intersects(view)) {
      const int vx = static_cast<int>(view_x * sx), vy = static_cast<int>((win_h - view_y - view_h) * sy);
      const int vw = static_cast<int>(view_w * sx), vh = static_cast<int>(view_h * sy);
      if (showing_preview)
        present_preview(vx, vy, vw, vh, picture_framebuffer);
      else if (drawn_once)
        renderer->present_into(vx, vy, vw, vh, options.width, options.height, picture_framebuffer);
    }
    gl.Disable(GL_SCISSOR_TEST);
    if (data && data->Valid) {
      // The panels, clipped to the rectangle: commands outside it are skipped by the backend.
      clips.clear();
      const ImVec4 limit(data->DisplayPos.x + r.x, data->DisplayPos.y + r.y,
                         data->DisplayPos.x + r.x + r.width, data->DisplayPos.y + r.y + r.height);
      for (int l = 0; l < data->CmdListsCount; ++l)
        for (ImDrawCmd& cmd : data->CmdLists[l]->CmdBuffer) {
          clips.push_back(cmd.ClipRect);
          cmd.ClipRect = ImVec4(std::max(cmd.ClipRect.x, limit.x), std::max(cmd.ClipRect.y, limit.y),
                                std::min(cmd.ClipRect.z, limit.z), std::min(cmd.ClipRect.w, limit.w));
        }
      gl.BindFramebuffer(GL_FRAMEBUFFER, picture_framebuffer);
      ImGui_ImplOpenGL3_RenderDrawData(data);
      size_t i = 0;
      for (int l = 0; l < data->CmdListsCount; ++l)
        for (ImDrawCmd& cmd : data->CmdLists[l]->CmdBuffer) cmd.ClipRect = clips[i++];
    }
  }
  // The whole picture to the window, as it is (no sRGB conversion on a copy between sRGB buffers
  // with GL_FRAMEBUFFER_SRGB off).
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, picture_framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.BlitFramebuffer(0, 0, fb_w, fb_h, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

json Window::State::state() const {
  json j;
  j["frames"] = frames;
  j["draws"] = draws;
  j["generation"] = session->generation();
  j["stale"] = session->stale();
  j["ready"] = session->ready();
  j["previews"] = session->previews();
  j["presents"] = presents;
  j["showing_preview"] = showing_preview;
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
  s.options.session.output_width = s.options.width;
  s.options.session.output_height = s.options.height;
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
  glfwSetWindowRefreshCallback(s.window, [](GLFWwindow* window) {
    if (auto* state = static_cast<Window::State*>(glfwGetWindowUserPointer(window)))
      state->must_present = true;
  });
  ImGui_ImplGlfw_InitForOpenGL(s.window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

Window::~Window() {
  const runtime::Gl& gl = s_->context->gl();
  if (s_->preview_texture) gl.DeleteTextures(1, &s_->preview_texture);
  if (s_->preview_framebuffer) gl.DeleteFramebuffers(1, &s_->preview_framebuffer);
  if (s_->picture_texture) gl.DeleteTextures(1, &s_->picture_texture);
  if (s_->picture_framebuffer) gl.DeleteFramebuffers(1, &s_->picture_framebuffer);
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
void Window::present_again() {
  s_->present_again = true;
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
  const int previews = s.session->previews();
  if (s.session->poll(now)) {
    if (s.session->previews() != previews && s.session->preview()) {
      // A preview of the edit: shown now; the program is built at the next poll.
      s.show_preview(*s.session->preview());
      s.view_changed = true;
    } else {
      s.need_draw = true;
    }
  }
  if (s.session->stale()) s.showing_preview = false;  // the last good frame, marked stale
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
        s.showing_preview = false;
        s.view_changed = true;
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

  // Only what changed is drawn again; nothing new to show: the picture on screen stays, and the
  // frame costs the UI's build only.
  std::vector<ui::Rect> marked;
  if (s.view_changed || s.showing_preview != s.presented_preview)
    marked.push_back({s.view_x, s.view_y, s.view_w, s.view_h});
  const bool all =
      s.must_present || s.options.present_every_frame || fb_w != s.picture_w || fb_h != s.picture_h;
  const std::vector<ui::Rect> dirty =
      s.damage.update(s.options.draw_ui ? ImGui::GetDrawData() : nullptr, win_w, win_h, marked, all);
  s.times.presented = !dirty.empty() || probing || s.present_again;
  s.present_again = false;
  if (!s.times.presented) {
    ++s.frames;
    // Nothing presented for a second: the HUD says idle rather than an old frame rate.
    if (s.fps > 0 && Clock::now() - s.fps_since > std::chrono::seconds(1)) s.fps = 0;
    s.times.ui = std::chrono::duration<double, std::milli>(t_ui - t0).count();
    s.times.present = 0;
    return s.context->window_open();
  }
  s.must_present = s.view_changed = false;
  s.presented_preview = s.showing_preview;
  ++s.presents;
  auto p0 = Clock::now();
  // Drawing the changed rectangles (the panels' rasterising included) and the swap.
  s.draw_picture(dirty, fb_w, fb_h, win_w, win_h);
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
  s.times.ui = std::chrono::duration<double, std::milli>(t_ui - t0).count();
  s.times.present = std::chrono::duration<double, std::milli>(t1 - p0).count();
  ++s.fps_frames;
  if (t1 - s.fps_since > std::chrono::milliseconds(500)) {
    // Over a second since the last count: the window was idle in between, not slow.
    const double elapsed = std::chrono::duration<double>(t1 - s.fps_since).count();
    s.fps = elapsed < 1.0 ? s.fps_frames / elapsed : 0;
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
