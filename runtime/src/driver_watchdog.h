#pragma once
// Bounds what the GL driver may spend compiling a program (docs/language.md, "Complexity
// budget"). The compile runs inside the driver, in this process, and cannot be interrupted; a
// pathological program could otherwise grow the process until the kernel's OOM killer ends it
// (or something else on the machine). While a DriverWatchdog lives, a thread samples the
// process's resident memory and the elapsed time; past a limit it prints error R0007 naming the
// program and ends the process with exit status 1 (no output has been written by then: images
// are written after rendering, atomically).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace lightshop::runtime {

struct DriverLimits {
  // Growth of the resident set over its size when the watchdog starts. Default: half of
  // MemAvailable then, at least 512 MiB; LIGHTSHOP_DRIVER_MEMORY_MB overrides.
  int64_t memory_bytes = 0;
  // 0: no time limit. Default for a compile: 120 s; LIGHTSHOP_DRIVER_SECONDS overrides.
  double seconds = 0;
};
// The limits for a compile (`timed`) or a first draw, which includes the driver's compile to
// machine code but also the frame's rendering, so it has the memory limit only.
DriverLimits driver_limits(bool timed);

class DriverWatchdog {
 public:
  // `what`: "compiling PROGRAM" for the message.
  DriverWatchdog(std::string what, DriverLimits limits);
  ~DriverWatchdog();
  DriverWatchdog(const DriverWatchdog&) = delete;
  DriverWatchdog& operator=(const DriverWatchdog&) = delete;

 private:
  void watch();

  std::string what_;
  DriverLimits limits_;
  int64_t base_bytes_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace lightshop::runtime
