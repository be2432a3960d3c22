// The live window's front end: Dear ImGui on the GLFW window of a runtime::Context. Everything it
// shows comes from the Session (lightshop_live); this file and its neighbours (window_state.h)
// only lay it out and turn input into session calls. Here: the frame loop, captures and the
// probe's view of the window.
#include <cstdio>
#include <fstream>

#include "lightshop/lightfield/io.h"
#include "window_state.h"

namespace lightshop::live {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s);

}  // namespace

std::string command_text(const std::vector<std::string>& args) {
  std::string text;
  for (const std::string& a : args) text += (text.empty() ? "" : " ") + shell_quote(a);
  return text + " -o OUT.png";
}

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
  return command_text(session->lsrender_arguments(width, height, renderer->frame().time));
}

std::optional<scene::Camera> Window::State::view_camera() const {
  const int id = session->view_camera();
  if (moving && moving->id == id) return moving;
  const auto& cams = session->cameras();
  if (id < 0 || id >= static_cast<int>(cams.size())) return std::nullopt;
  return cams[static_cast<size_t>(id)];
}

void Window::State::change(std::function<void(Session&, runtime::Renderer&)> f, bool redraw) {
  worker->post(std::move(f), redraw, interacting);
}

void Window::State::move(const std::optional<scene::Camera>& moved) {
  if (!moved) return;
  // Shown here at once and applied by the worker in order: a drag over a slow frame loses nothing.
  moving = *moved;
  interacting = true;
  change([camera = *moved](Session& s, runtime::Renderer&) { s.move_camera(camera); });
}

void Window::State::reset_camera(int id) {
  moving.reset();
  change([id](Session& s, runtime::Renderer&) { s.reset_camera(id); });
}

void Window::State::screenshot() {
  if (!session->ready()) {
    message = "no frame yet: nothing to capture";
    return;
  }
  std::error_code ec;
  fs::create_directories(options.captures, ec);
  if (ec) {
    message = "screenshot failed: cannot create " + options.captures.string() + ": " + ec.message();
    return;
  }
  // On the renderer's thread, for the state on screen: the last good build's text (written beside
  // the screenshot when it is not what the files hold) and the cameras as shown.
  change(
      [this](Session& s, runtime::Renderer& r) {
        const fs::path path = next_numbered(options.captures, options.session.shader.stem().string());
        try {
          fs::path shader_copy, scene_copy;
          auto keep = [&](Document d, const fs::path& copy) {
            if (s.built_text(d) == s.document(d).saved && !s.document(d).missing) return fs::path();
            lightfield::write_atomically(copy, [&](const fs::path& tmp) {
              std::ofstream out(tmp, std::ios::binary);
              out << s.built_text(d);
              out.close();
              if (!out) throw runtime::Error(runtime::codes::io, tmp.string() + ": cannot write");
            });
            return copy;
          };
          shader_copy = keep(Document::Shader, fs::path(path).replace_extension(".lsl"));
          // Beside the scene file, whose relative paths (light fields) it keeps.
          const fs::path scene = options.session.scene;
          scene_copy = keep(Document::Scene, scene.parent_path() / (scene.stem().string() + "." +
                                                                    path.stem().string() + ".toml"));
          const std::string text = command_text(
              s.lsrender_arguments(options.width, options.height, r.frame().time, scene_copy, shader_copy));
          write_screenshot(r, options.width, options.height, path, text);
          last_capture = path.string();
          last_capture_command = text;
          message = "screenshot " + path.string();
          if (!options.quiet) std::cerr << "lsrender: wrote " << path.string() << "\n";
        } catch (const std::exception& e) {
          message = std::string("screenshot failed: ") + e.what();
        }
      },
      false);
}

void Window::State::upload(Shown& into, const runtime::Image& image) {
  const runtime::Gl& gl = context->gl();
  if (image.width < 1 || image.height < 1) return;
  if (!into.texture || image.width != into.width || image.height != into.height) {
    // Immutable storage: a new size gets a new texture.
    if (into.texture) gl.DeleteTextures(1, &into.texture);
    if (!into.framebuffer) gl.GenFramebuffers(1, &into.framebuffer);
    gl.GenTextures(1, &into.texture);
    gl.BindTexture(GL_TEXTURE_2D, into.texture);
    gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, image.width, image.height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, into.framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, into.texture, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    into.width = image.width;
    into.height = image.height;
  }
  // The image's top row first; GL's bottom row first.
  std::vector<float> bottom_up(image.rgba.size());
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgba[static_cast<size_t>(image.height - 1 - y) * row], row,
                &bottom_up[static_cast<size_t>(y) * row]);
  gl.BindTexture(GL_TEXTURE_2D, into.texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, bottom_up.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

void Window::State::present(const Shown& shown, int x, int y, int width, int height, unsigned target) {
  if (!shown.framebuffer || width < 1 || height < 1) return;
  const runtime::Gl& gl = context->gl();
  // Fitted with the output's aspect, so that a frame at a lower scale or a preview covers the same
  // pixels as the full frame.
  const double scale =
      std::min(static_cast<double>(width) / options.width, static_cast<double>(height) / options.height);
  const int w = static_cast<int>(options.width * scale), h = static_cast<int>(options.height * scale);
  const int x0 = x + (width - w) / 2, y0 = y + (height - h) / 2;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, shown.framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl.Enable(GL_FRAMEBUFFER_SRGB);  // linear values, encoded by the window's sRGB framebuffer
  gl.BlitFramebuffer(0, 0, shown.width, shown.height, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Window::State::draw_picture(const std::vector<ui::Rect>& dirty, int fb_w, int fb_h, int win_w,
                                 int win_h) {
  const runtime::Gl& gl = context->gl();
  if (!window_framebuffer || picture_w != fb_w || picture_h != fb_h) {
    if (window_texture) gl.DeleteTextures(1, &window_texture);
    if (!window_framebuffer) gl.GenFramebuffers(1, &window_framebuffer);
    gl.GenTextures(1, &window_texture);
    gl.BindTexture(GL_TEXTURE_2D, window_texture);
    // sRGB as the window's framebuffer: the frame's linear values are encoded on the way in.
    gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_SRGB8_ALPHA8, fb_w, fb_h);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, window_framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, window_texture, 0);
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
    gl.BindFramebuffer(GL_FRAMEBUFFER, window_framebuffer);
    gl.Viewport(0, 0, fb_w, fb_h);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(x0, fb_h - y1, x1 - x0, y1 - y0);
    gl.ClearColor(0.08f, 0.08f, 0.09f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    if (r.intersects(view)) {
      const int vx = static_cast<int>(view_x * sx), vy = static_cast<int>((win_h - view_y - view_h) * sy);
      const int vw = static_cast<int>(view_w * sx), vh = static_cast<int>(view_h * sy);
      if (showing_preview)
        present(preview, vx, vy, vw, vh, window_framebuffer);
      else if (has_picture)
        present(picture, vx, vy, vw, vh, window_framebuffer);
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
      gl.BindFramebuffer(GL_FRAMEBUFFER, window_framebuffer);
      ImGui_ImplOpenGL3_RenderDrawData(data);
      size_t i = 0;
      for (int l = 0; l < data->CmdListsCount; ++l)
        for (ImDrawCmd& cmd : data->CmdLists[l]->CmdBuffer) cmd.ClipRect = clips[i++];
    }
  }
  // The whole picture to the window, as it is (no sRGB conversion on a copy between sRGB buffers
  // with GL_FRAMEBUFFER_SRGB off).
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, window_framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.BlitFramebuffer(0, 0, fb_w, fb_h, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Window::State::build_ui(float editor_w, float controls_h, float W, float H) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = std::max(io.DeltaTime, 1e-5f);  // passes in one frame follow each other closely
  ImGui::NewFrame();
  bool input =
      io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 || !io.InputQueueCharacters.empty();
  for (bool down : io.MouseDown) input = input || down;
  if (input) last_activity = Clock::now();
  if (!options.draw_ui) return;
  global_keys();
  playback_keys();
  view_mouse();
  editor_panel(editor_w, H);
  side_panel(editor_w, H - controls_h, W - editor_w, controls_h);
  hud();
  trace_marker();
}

json Window::State::state() const {
  json j;
  j["frames"] = frames;
  j["draws"] = draws;
  j["generation"] = session->generation();
  j["worker_draws"] = worker->draws();
  j["abandoned"] = worker->abandoned();
  j["rendering"] = worker->drawing();
  j["progress"] = worker->drawing() ? worker->progress() : 1.0;
  j["picture_complete"] = picture_complete;
  j["picture_generation"] = picture_generation;
  j["refined"] = worker->refined();
  j["refine_count"] = worker->refine_count();
  j["last_capture_command"] = last_capture_command;
  j["stale"] = session->stale();
  j["ready"] = session->ready();
  j["previews"] = session->previews();
  j["presents"] = presents;
  j["ui_passes"] = ui_passes;
  j["keys_queued"] = keys.size();
  j["showing_preview"] = showing_preview;
  j["scale"] = shown_scale;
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
         {"severity", p.severity == Severity::Error ? "error" : "warning"},
         {"code", p.code},
         {"line", p.line},
         {"column", p.column},
         {"message", p.summary}});
  j["problems"] = problems;
  json params = json::object();
  for (const Parameter& p : session->parameters().list()) params[p.info.name] = p.value;
  j["parameters"] = params;
  json keys = json::array();
  for (uint32_t k : worker->frame_state().keys) keys.push_back(k);
  j["keys"] = keys;
  const runtime::FrameState& input = worker->frame_state();
  j["mouse"] = {input.mouse[0], input.mouse[1], input.mouse[2], input.mouse[3]};
  j["camera"] = session->view_camera();
  j["time"] = input.time;  // of the next frame drawn: LiTime() and the scene's tracks
  j["playing"] = playing;
  j["editor_active"] = editors[0].active || editors[1].active;
  j["last_capture"] = last_capture;
  j["message"] = message;
  j["trace"] = trace_text;
  if (std::optional<scene::Camera> cam = view_camera())
    j["focal_distance"] =
        scene::camera_frame(*cam, static_cast<double>(options.width) / options.height).focal_distance;
  j["focus"] = focused ? json{{"pixel", {focused->x, focused->y}},
                              {"depth", focused->depth},
                              {"distance", focused->distance}}
                       : json();
  j["command"] = command(options.width, options.height);
  j["times"] = {{"ui_ms", times.ui}, {"render_ms", times.render}, {"present_ms", times.present}};
  return j;
}

namespace {
// The keyboard goes through the queue (key_queue.h), not straight into Dear ImGui's key states.
void queue_key(GLFWwindow* window, int key, int, int action, int) {
  auto* s = static_cast<Window::State*>(glfwGetWindowUserPointer(window));
  if (!s) return;
  s->last_activity = Clock::now();
  s->keys.push({action == GLFW_PRESS    ? ui::KeyEvent::Press
                : action == GLFW_REPEAT ? ui::KeyEvent::Repeat
                                        : ui::KeyEvent::Release,
                key, 0});
}
void queue_character(GLFWwindow* window, unsigned int c) {
  auto* s = static_cast<Window::State*>(glfwGetWindowUserPointer(window));
  if (!s) return;
  s->last_activity = Clock::now();
  s->keys.push({ui::KeyEvent::Character, 0, c});
}
// The mouse goes to Dear ImGui as it comes; a Shift+click of the left button (with no other
// modifier) is also queued with its place, for click to focus.
void mouse_button(GLFWwindow* window, int button, int action, int mods) {
  ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);
  auto* s = static_cast<Window::State*>(glfwGetWindowUserPointer(window));
  if (!s) return;
  s->last_activity = Clock::now();
  constexpr int others = GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER;
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && (mods & GLFW_MOD_SHIFT) &&
      !(mods & others)) {
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    s->focus_clicks.emplace_back(x, y);
  }
}
void add_character(void* io, uint32_t c) {
  static_cast<ImGuiIO*>(io)->AddInputCharacter(c);
}
// A burst typed during one slow frame is applied in at most this many passes a window frame; the
// rest waits for the next frame, so that the window keeps drawing.
constexpr int kMaxPassesPerFrame = 64;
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
  WorkerOptions w;
  w.session = s.options.session;
  w.width = s.options.width;
  w.height = s.options.height;
  w.output = s.options.output;
  w.depth = s.options.depth;
  w.refine = s.options.refine;
  w.gpu = s.options.gpu;
  // glfwPostEmptyEvent may be called from any thread: the window's wait ends when a picture comes.
  w.wake = [] { glfwPostEmptyEvent(); };
  s.worker = std::make_unique<RenderWorker>(std::move(w));
  s.session = &s.worker->session();
  s.renderer = &s.worker->renderer();
  s.probe = ui::Probe(s.options.probe);
  s.renderer_name = s.worker->renderer_name();
  s.context->make_current();
  if (!s.options.quiet)
    std::fprintf(stderr, "lsrender: rendering on %s\nlsrender: window on %s\n", s.renderer_name.c_str(),
                 s.context->description().c_str());
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, and nothing is written into the working folder
  ImGui::StyleColorsDark();
  glfwSetWindowUserPointer(s.window, &s);
  glfwSetWindowRefreshCallback(s.window, [](GLFWwindow* window) {
    if (auto* state = static_cast<Window::State*>(glfwGetWindowUserPointer(window)))
      state->must_present = true;
  });
  ImGui_ImplGlfw_InitForOpenGL(s.window, true);
  // After the backend's own callbacks: keys and characters are queued, not applied as they come.
  glfwSetKeyCallback(s.window, queue_key);
  glfwSetCharCallback(s.window, queue_character);
  glfwSetMouseButtonCallback(s.window, mouse_button);
  // Repeats are the window system's (GLFW_REPEAT, queued), never counted from a frame's length.
  io.KeyRepeatDelay = 1e6f;
  ImGui_ImplOpenGL3_Init("#version 330");
}

Window::~Window() {
  glfwSetWindowUserPointer(s_->window, nullptr);
  s_->worker.reset();  // the renderer's thread ends first: posted changes refer to the state
  const runtime::Gl& gl = s_->context->gl();
  for (State::Shown* shown : {&s_->preview, &s_->picture}) {
    if (shown->texture) gl.DeleteTextures(1, &shown->texture);
    if (shown->framebuffer) gl.DeleteFramebuffers(1, &shown->framebuffer);
  }
  if (s_->window_texture) gl.DeleteTextures(1, &s_->window_texture);
  if (s_->window_framebuffer) gl.DeleteFramebuffers(1, &s_->window_framebuffer);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

const FrameTimes& Window::times() const {
  return s_->times;
}
std::unique_lock<std::mutex> Window::lock() {
  return s_->worker->lock();
}
Session& Window::session() {
  return *s_->session;
}
const runtime::Renderer& Window::renderer() const {
  return *s_->renderer;
}
void Window::invalidate() {
  auto lock = s_->worker->lock();
  s_->worker->request_draw();
}
void Window::present_again() {
  s_->present_again = true;
}
int Window::pictures() const {
  return s_->draws;
}
Window::Shown Window::shown() const {
  const State& s = *s_;
  if (s.showing_preview) return {s.preview_shader_version, true, false, 0};
  return {s.picture_shader_version, false, s.picture_complete, s.shown_scale};
}

bool Window::frame() {
  State& s = *s_;
  const runtime::Gl& gl = s.context->gl();
  auto t0 = Clock::now();
  int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
  s.context->window_size(fb_w, fb_h);
  glfwGetWindowSize(s.window, &win_w, &win_h);
  if (fb_w < 1 || fb_h < 1) {
    s.context->present();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return s.context->window_open();
  }
  // The renderer's thread holds the lock only to build (a program's front end) or to start a
  // frame: meanwhile the picture on screen stays, input waits in its queue, and the next frame
  // comes as soon as the lock is free. The window never waits for a frame or the driver.
  std::unique_lock<std::mutex> lock = s.worker->try_lock();
  if (!lock) {
    ++s.frames;
    s.times = FrameTimes{};
    s.times.ui = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return s.context->window_open();
  }
  const bool probing = s.probe.take_request();

  // Layout: the editor on the left, the frame on the right above the controls.
  const float W = static_cast<float>(win_w), H = static_cast<float>(win_h);
  const float editor_w = s.options.draw_ui ? std::floor(W * 0.42f) : 0;
  const float controls_h = s.options.draw_ui ? std::floor(std::min(300.0f, H * 0.38f)) : 0;
  s.view_x = static_cast<int>(editor_w);
  s.view_y = 0;
  s.view_w = std::max(1, static_cast<int>(W - editor_w));
  s.view_h = std::max(1, static_cast<int>(H - controls_h));

  // The UI passes: one for the frame, and one more for each keystroke still queued.
  s.interacting = false;
  for (int passes = 1;; ++passes) {
    ImGuiIO& io = ImGui::GetIO();
    s.keys.apply_next(io.KeysDown, add_character, &io);
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
    s.build_ui(editor_w, controls_h, W, H);
    ++s.ui_passes;
    if (s.keys.empty() || passes >= kMaxPassesPerFrame) break;
    ImGui::EndFrame();
  }

  // What the renderer's thread handed over: the newest picture, or a preview of a newer edit.
  if (std::optional<Picture> p = s.worker->take_picture()) {
    s.upload(s.picture, p->image);
    s.has_picture = true;
    s.picture_complete = p->complete;
    s.picture_generation = p->generation;
    s.picture_progress = p->progress;
    s.shown_scale = p->scale;
    if (p->complete) ++s.draws;
    s.picture_shader_version = p->shader_version;
    // The program's own picture replaces the preview of its text.
    if (p->shader_version >= s.preview_shader_version) s.showing_preview = false;
    s.view_changed = true;
  }
  // A preview of a text newer than the picture shown: the window shows it while the build and the
  // driver's compile at its first frame go on; one the picture has caught up with is not shown.
  if (s.session->previews() != s.shown_previews && s.session->preview() &&
      s.session->preview()->shader_version > s.picture_shader_version) {
    s.shown_previews = s.session->previews();
    s.preview_shader_version = s.session->preview()->shader_version;
    s.upload(s.preview, s.session->preview()->image);
    s.showing_preview = true;
    s.view_changed = true;
  }
  if (s.session->stale() && s.showing_preview) {
    s.showing_preview = false;  // the last good frame, marked stale
    s.view_changed = true;
  }
  if (s.worker->busy()) s.last_activity = Clock::now();
  auto t_ui = Clock::now();

  // The program's input: keys unless the UI has the keyboard, the cursor over the view.
  runtime::FrameState& fs = s.worker->frame_state();
  ImGuiIO& io = ImGui::GetIO();
  float mouse[4] = {0, 0, 0, 0};
  uint32_t keys[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  s.context->input(s.options.width, s.options.height, mouse, keys);
  if (io.WantCaptureKeyboard) std::fill(std::begin(keys), std::end(keys), 0u);
  double mx = 0, my = 0;
  glfwGetCursorPos(s.window, &mx, &my);
  {
    // Fitted in the view as the picture is placed.
    const FrameFit fit = fit_frame(s.view_x, s.view_y, s.view_w, s.view_h, s.options.width, s.options.height);
    mouse[0] = static_cast<float>((mx - fit.x) / fit.scale);
    mouse[1] = static_cast<float>(s.options.height - (my - fit.y) / fit.scale);
    if (io.WantCaptureMouse) mouse[2] = mouse[3] = 0;
  }
  const compiler::ProgramInterface& interface = s.renderer->interface();
  const bool timed = interface.uses_time || !s.renderer->scene().tracks.empty();
  const bool animated = timed || interface.uses_keys || interface.uses_mouse;
  const double time = s.play_time();
  if (animated && s.renderer->has_program()) {
    bool input_changed = !std::equal(std::begin(keys), std::end(keys), std::begin(fs.keys)) ||
                         !std::equal(std::begin(mouse), std::end(mouse), std::begin(fs.mouse));
    // Time moves on while playing: the next frame is wanted when the renderer has finished the
    // last one; paused, only a step of the time (or other input) asks for one.
    const bool moved = timed && (s.playing ? !s.worker->drawing() : time != fs.time);
    if (input_changed || moved) s.worker->request_draw();
  }
  std::copy(std::begin(keys), std::end(keys), std::begin(fs.keys));
  std::copy(std::begin(mouse), std::end(mouse), std::begin(fs.mouse));
  fs.time = time;

  auto t_render_ui = Clock::now();
  ImGui::Render();
  t_ui += Clock::now() - t_render_ui;
  const std::optional<json> probe_state = probing ? std::optional<json>(s.state()) : std::nullopt;
  lock.unlock();

  // Only what changed is drawn again; nothing new to show: the picture on screen stays, and the
  // frame costs the UI's build only.
  std::vector<ui::Rect> marked;
  if (s.view_changed || s.showing_preview != s.presented_preview)
    marked.push_back({s.view_x, s.view_y, s.view_w, s.view_h});
  const bool all =
      s.must_present || s.options.present_every_frame || fb_w != s.picture_w || fb_h != s.picture_h;
  const std::vector<ui::Rect> dirty =
      s.damage.update(s.options.draw_ui ? ImGui::GetDrawData() : nullptr, win_w, win_h, marked, all);
  s.times.render = 0;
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
  if (probe_state) {
    try {
      s.probe.answer(gl, fb_w, fb_h, *probe_state);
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
  // Any input (or a picture from the renderer's thread) ends the wait at once, so an idle window
  // costs next to nothing and stays responsive.
  if (seconds > 0) glfwWaitEventsTimeout(seconds);
}

bool Window::busy() const {
  const State& s = *s_;
  return s.dragging || s.recorder.recording() || !s.keys.empty() ||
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
