#pragma once
// What a long job is doing, for the person watching it: one line on stderr rewritten in place
// (`lsrender: encoding out.mp4 12/96, 0.41 s each, 34 s left`), only when stderr is a terminal
// and the run is not quiet (-q), so logs, pipes and tests stay clean; and the `TOOL: wrote FILE`
// line every tool ends an output with. One reporter for lsrender's quilts, sequences and videos
// and lsfield's imports and packs.
#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>

namespace lightshop::input {

// True when stderr is a terminal: where progress lines go.
bool stderr_is_terminal();

class Progress {
 public:
  // `tool`: the line's prefix ("lsrender"); `what`: the job ("encoding out.mp4"). Silent when
  // `quiet` or when stderr is not a terminal.
  Progress(std::string tool, std::string what, bool quiet);
  ~Progress();  // ends the line, as done() does
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` of `total` steps finished. Redrawn at most ten times a second (and always at the
  // last step); the time left is the mean time per step so far times the steps left.
  void update(long done, long total);
  // Clears the line, so that what is printed next starts on a clean line.
  void done();
  bool active() const { return active_; }

 private:
  std::string tool_, what_;
  bool active_ = false, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// `TOOL: wrote PATH` on stderr unless `quiet`, whether or not stderr is a terminal (it is a
// result, not progress: logs keep it).
void report_written(std::string_view tool, const std::filesystem::path& path, bool quiet);

}  // namespace lightshop::input
