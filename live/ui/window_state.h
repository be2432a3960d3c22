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
#include <iostream>
#include <thread>

#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"
#include "damage.h"
#include "editor.h"
#include "imgui.h"
#include "lightshop/live/adaptive.h"
#include "lightshop/live/capture.h"
#include "lightshop/live/frame_pixel.h"
#include "lightshop/live/navigation.h"
#include "lightshop/live/window.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "probe.h"

namespace lightshop::live {

using nlohmann::json;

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
  // The session's last preview (docs/live.md, "Previews"), in a texture of its own, shown instead
  // of the renderer's frame from its arrival until the GL renderer draws again.
  unsigned preview_texture = 0, preview_framebuffer = 0;
  int preview_width = 0, preview_height = 0;
  int shown_previews = 0;
  bool showing_preview = false;
  // Only what changed is drawn again (damage.h): the window's picture is kept in a framebuffer of
  // its own, whose changed rectangles are redrawn and which is then copied to the window. A frame
  // whose picture would be the one on screen is neither drawn nor presented.
  ui::Damage damage;
  unsigned picture_texture = 0, picture_framebuffer = 0;
  int picture_w = 0, picture_h = 0;
  bool presented_preview = false;
  bool must_present = true;    // exposed or new: draw everything and present
  bool view_changed = false;   // a new frame or preview: draw the view again
  bool present_again = false;  // copy and swap even when nothing changed (Window::present_again)
  int presents = 0;

  // window.cpp
  void rect(const std::string& name);
  std::string command(int width, int height) const;
  std::optional<scene::Camera> view_camera() const;
  void move(const std::optional<scene::Camera>& moved);
  void screenshot();
  void show_preview(const Preview& preview);
  // Blits the frame (`preview`: the preview) fitted into the view rectangle, in framebuffer pixels.
  void present_preview(int x, int y, int width, int height, unsigned target);
  // Draws the rectangles `dirty` (window pixels) of the picture again and copies it to the window.
  void draw_picture(const std::vector<ui::Rect>& dirty, int fb_w, int fb_h, int win_w, int win_h);
  // Keys and the mouse in the view (input.cpp).
  void global_keys();
  void view_mouse();
  void trace_at(double wx, double wy);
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
