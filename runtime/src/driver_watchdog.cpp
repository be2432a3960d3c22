#include "driver_watchdog.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

int64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  int64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<int64_t>(sysconf(_SC_PAGESIZE));
}

int64_t available_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  int64_t value = 0;
  std::string unit;
  while (meminfo >> key >> value >> unit)
    if (key == "MemAvailable:") return value * 1024;
  return 0;
}

double environment_number(const char* name, double fallback) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  char* end = nullptr;
  double v = std::strtod(text, &end);
  return end && *end == '\0' && v >= 0 ? v : fallback;
}

// 120, 0.3: as a user would write the bound.
std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

}  // namespace

DriverLimits driver_limits(bool timed) {
  DriverLimits limits;
  const int64_t half = available_bytes() / 2;
  const double megabytes = environment_number("LIGHTSHOP_DRIVER_MEMORY_MB", 0);
  limits.memory_bytes = megabytes > 0 ? static_cast<int64_t>(megabytes * 1024 * 1024)
                                      : std::max<int64_t>(half, int64_t(512) << 20);
  limits.seconds = timed ? environment_number("LIGHTSHOP_DRIVER_SECONDS", 120) : 0;
  return limits;
}

DriverWatchdog::DriverWatchdog(std::string what, DriverLimits limits)
    : what_(std::move(what)),
      limits_(limits),
      base_bytes_(resident_bytes()),
      start_(std::chrono::steady_clock::now()) {
  thread_ = std::thread([this] { watch(); });
}

DriverWatchdog::~DriverWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void DriverWatchdog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  // The bounds are looked at once at the start, then every 20 ms: a bound already past when the
  // driver starts (a test's LIGHTSHOP_DRIVER_SECONDS=0.000001) stops it whatever the machine's
  // speed.
  for (bool first = true;
       first || !wake_.wait_for(lock, std::chrono::milliseconds(20), [this] { return done_; });
       first = false) {
    const int64_t grown = resident_bytes() - base_bytes_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::string problem;
    if (limits_.memory_bytes > 0 && grown > limits_.memory_bytes)
      problem = "used more than " + std::to_string(limits_.memory_bytes >> 20) + " MiB";
    else if (limits_.seconds > 0 && elapsed > limits_.seconds)
      problem = "took more than " + seconds_text(limits_.seconds) + " s";
    if (problem.empty()) continue;
    // The driver cannot be interrupted: end the process before the machine runs out of memory.
    std::string message = std::string("lsrender: error[") + codes::driver_limit + "]: the GL driver, " +
                          what_ + ", " + problem +
                          "; the program is too large for it (docs/language.md, \"Complexity budget\")\n";
    ssize_t ignored = ::write(2, message.data(), message.size());
    (void)ignored;
    ::_exit(1);
  }
}

}  // namespace lightshop::runtime
