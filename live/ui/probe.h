#pragma once
// The test hook of the live window (docs/live.md, "Testing"): with LIGHTSHOP_LIVE_PROBE=DIR the
// window looks for DIR/request at every frame; when it is there, the window removes it and, after
// drawing that frame, writes what is on screen to DIR/window.png and its state (the request's text
// echoed as `token`, problems, parameters, widget rectangles, ...) to DIR/state.json, both
// atomically. Tests drive the window with real X input and read its pixels this way.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "lightshop/runtime/gl.h"

namespace lightshop::live::ui {

class Probe {
 public:
  explicit Probe(std::filesystem::path folder) : folder_(std::move(folder)) {}
  bool enabled() const { return !folder_.empty(); }
  // Whether a request is pending (it is taken: the file is removed).
  bool take_request();
  const std::string& token() const { return token_; }
  // Reads the window's back buffer (framebuffer_width × framebuffer_height) and writes the answer.
  void answer(const runtime::Gl& gl, int framebuffer_width, int framebuffer_height, nlohmann::json state);

 private:
  std::filesystem::path folder_;
  std::string token_;
};

}  // namespace lightshop::live::ui
