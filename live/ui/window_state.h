#pragma once
// The live window's state, shared by window.cpp (the frame loop, captures, the probe's JSON),
// input.cpp (keys and the mouse in the view) and panels.cpp (the editor, the side panel's tabs,
// the HUD). Everything it shows comes from the Session (lightshop_live).
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <thread>

#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"
#include "damage.h"
#include "editor.h"
#include "imgui.h"
#include "key_queue.h"
#include "lightshop/live/adaptive.h"
#include "lightshop/live/capture.h"
#include "lightshop/live/frame_pixel.h"
#include "lightshop/live/navigation.h"
#include "lightshop/live/render_worker.h"
#include "lightshop/live/window.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "probe.h"

namespace lightshop::live {

using nlohmann::json;

// The shell command of lsrender's arguments, quoted, with ` -o OUT.png`.
std::string command_text(const std::vector<std::string>& args);

struct Window::State {
  WindowOptions options;
  std::unique_ptr<runtime::Context> context;  // the window's, for the panels and the picture only
  // The renderer and the session, on a thread of their own (render_worker.h): `session` and
  // `renderer` are the worker's, used under its lock, which each frame holds for its UI passes.
  std::unique_ptr<RenderWorker> worker;
  Session* session = nullptr;
  const runtime::Renderer* renderer = nullptr;
  GLFWwindow* window = nullptr;
  Recorder recorder;             // used on the worker's thread, under the lock
  bool recording_frame = false;  // a recorded frame is posted and not drawn yet
  bool interacting = false;      // a drag or a held control this frame: frames at a lower scale
  // The camera as moved in this window, ahead of the worker (which applies the moves in order).
  std::optional<scene::Camera> moving;
  ui::Probe probe{""};
  ui::EditorState editors[2];
  Document tab = Document::Shader;
  std::optional<Document> select_tab;
  FrameTimes times;
  Clock::time_point start = Clock::now();
  // Playback (docs/live.md, "Animation"): LiTime() and the scene's tracks run from --time while
  // playing; paused, the time stays at `paused_at` and Alt+, / Alt+. step it.
  bool playing = true;
  double paused_at = 0;
  double play_time() const {
    return playing ? options.time + std::chrono::duration<double>(Clock::now() - start).count() : paused_at;
  }
  void set_play_time(double t);
  double shown_scale = 1.0;   // of the picture shown
  int frames = 0, draws = 0;  // window frames; pictures of the renderer shown whole
  double fps = 0;
  Clock::time_point fps_since = Clock::now();
  int fps_frames = 0;
  std::string message;  // the last action's outcome (saved, screenshot, ...)
  std::string last_capture, last_capture_command;
  int view_x = 0, view_y = 0, view_w = 1, view_h = 1;  // window pixels, top-left origin
  std::map<std::string, std::array<float, 4>> rects;   // widget rectangles, for the probe
  bool dragging = false;
  ImVec2 drag_last{0, 0};
  // The pixel debugger: Ctrl+click in the view traces that pixel into the Trace tab.
  std::optional<std::pair<int, int>> traced_pixel;
  std::string trace_text;
  bool show_trace = false;  // select the Trace tab at the next frame
  // Click to focus: Shift+clicks (window points) in the order they came, each read with the
  // modifiers of its own event, so that a burst faster than the frames loses none; and the last
  // focus made (pixel from the lower-left, depth along the ray, focal distance).
  std::deque<std::pair<double, double>> focus_clicks;
  struct Focused {
    int x = 0, y = 0;
    double depth = 0, distance = 0;
  };
  std::optional<Focused> focused;
  std::string renderer_name;
  // Keys and characters in the order they came, applied one keystroke a UI pass (key_queue.h).
  ui::KeyQueue keys;
  int ui_passes = 0;                               // UI passes run, for the probe
  Clock::time_point last_activity = Clock::now();  // the last input event or change
  // The renderer's last picture, and the session's last preview (docs/live.md, "Previews"), each in
  // a texture of its own; the preview is shown from its arrival until a picture of a later build.
  struct Shown {
    unsigned texture = 0, framebuffer = 0;
    int width = 0, height = 0;
  };
  Shown picture, preview;
  bool has_picture = false, picture_complete = false;
  int picture_generation = 0;  // the build the picture shows
  double picture_progress = 0;
  int shown_previews = 0;
  // The shader text (Document::version) the picture and the preview show.
  uint64_t picture_shader_version = 0, preview_shader_version = 0;
  bool showing_preview = false;
  // Only what changed is drawn again (damage.h): the window's picture is kept in a framebuffer of
  // its own, whose changed rectangles are redrawn and which is then copied to the window. A frame
  // whose picture would be the one on screen is neither drawn nor presented.
  ui::Damage damage;
  unsigned window_texture = 0, window_framebuffer = 0;
  int picture_w = 0, picture_h = 0;
  bool presented_preview = false;
  bool must_present = true;    // exposed or new: draw everything and present
  bool view_changed = false;   // a new frame or preview: draw the view again
  bool present_again = false;  // copy and swap even when nothing changed (Window::present_again)
  int presents = 0;

  // window.cpp
  // One pass of the panels over Dear ImGui's frame (input applied first, nothing rendered).
  void build_ui(float editor_w, float controls_h, float W, float H);
  void rect(const std::string& name);
  std::string command(int width, int height) const;
  std::optional<scene::Camera> view_camera() const;
  void move(const std::optional<scene::Camera>& moved);
  void reset_camera(int id);
  // Runs `f` on the renderer's thread before its next frame (render_worker.h).
  void change(std::function<void(Session&, runtime::Renderer&)> f, bool redraw = true);
  void screenshot();
  // Puts `image` (linear premultiplied, top row first) into `into`'s texture.
  void upload(Shown& into, const runtime::Image& image);
  // Blits `shown` fitted into the view rectangle, in framebuffer pixels.
  void present(const Shown& shown, int x, int y, int width, int height, unsigned target);
  // Draws the rectangles `dirty` (window pixels) of the picture again and copies it to the window.
  void draw_picture(const std::vector<ui::Rect>& dirty, int fb_w, int fb_h, int win_w, int win_h);
  // Keys and the mouse in the view (input.cpp).
  void global_keys();
  void playback_keys();
  void view_mouse();
  void trace_at(double wx, double wy);
  void focus_at(double wx, double wy);
  void trace_marker();
  // The panels (panels.cpp).
  void editor_panel(float width, float height);
  bool parameter(Parameter& p);
  void side_panel(float x, float y, float width, float height);
  void camera_tab();
  void hud();
  // What the window shows, as JSON, for the probe (window.cpp).
  json state() const;
};

}  // namespace lightshop::live
