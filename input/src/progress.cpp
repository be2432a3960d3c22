#include "lightshop/input/progress.h"

#include <unistd.h>

#include <cstdio>

namespace lightshop::input {

bool stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

Progress::Progress(std::string tool, std::string what, bool quiet)
    : tool_(std::move(tool)), what_(std::move(what)), active_(!quiet && stderr_is_terminal()) {
  start_ = last_ = std::chrono::steady_clock::now();
}

Progress::~Progress() {
  done();
}

void Progress::update(long done, long total) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  char timing[96] = "";
  if (done > 0) {
    const double each = elapsed / static_cast<double>(done);
    std::snprintf(timing, sizeof timing, ", %.2f s each, %.0f s left", each,
                  each * static_cast<double>(total - done));
  }
  // \033[K clears what a longer earlier line left on the right.
  std::fprintf(stderr, "\r%s: %s %ld/%ld%s\033[K", tool_.c_str(), what_.c_str(), done, total, timing);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::done() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

void report_written(std::string_view tool, const std::filesystem::path& path, bool quiet) {
  if (quiet) return;
  std::fprintf(stderr, "%.*s: wrote %s\n", static_cast<int>(tool.size()), tool.data(), path.c_str());
}

}  // namespace lightshop::input
