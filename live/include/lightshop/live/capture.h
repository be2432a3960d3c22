#pragma once
// Screenshots and recordings of the live window: the frame drawn again at full resolution and
// written as PNG (atomically: a temporary name, then a rename), numbered so that nothing is
// overwritten. Each PNG carries the `lsrender` command line that renders the same image headless.
#include <filesystem>
#include <string>
#include <vector>

#include "lightshop/runtime/renderer.h"

namespace lightshop::live {

// `folder/STEM-0001.png`, the first number whose file does not exist yet.
std::filesystem::path next_numbered(const std::filesystem::path& folder, const std::string& stem);

// Draws the current program at `width` × `height` and writes it to `path` (8-bit sRGB PNG) with
// the text attribute `lsrender` holding `command` (how to render it headless). Throws
// runtime::Error as write_image does.
void write_screenshot(runtime::Renderer& renderer, int width, int height, const std::filesystem::path& path,
                      const std::string& command);

// A numbered sequence while a key is held: `folder/STEM-0001.png`, `-0002`, … continuing after
// the files already there.
class Recorder {
 public:
  void start(const std::filesystem::path& folder, const std::string& stem);
  void stop() { recording_ = false; }
  bool recording() const { return recording_; }
  // Writes the next frame of the sequence; returns its path.
  std::filesystem::path frame(runtime::Renderer& renderer, int width, int height, const std::string& command);
  int frames() const { return frames_; }

 private:
  bool recording_ = false;
  std::filesystem::path folder_;
  std::string stem_;
  int next_ = 1, frames_ = 0;
};

}  // namespace lightshop::live
