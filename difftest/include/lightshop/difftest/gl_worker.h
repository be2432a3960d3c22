// llvmpipe in a process of its own. The driver has crashed on programs the language accepts
// (docs/debugging.md, "When the driver crashes"): run in the tester's own process, one such
// program ended a run of thousands. In a worker process it ends the worker only: the program is
// reported (and reduced) as a driver crash, and the next program gets a fresh worker.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>

#include "lightshop/runtime/image.h"

namespace lightshop::difftest {

struct GlOutcome {
  enum Kind {
    Rendered,  // `image` holds the frame
    LoopStop,  // the frame ended with the language's loop-limit error: `message`
    Rejected,  // the program failed to compile, link or render: `message`
    Crashed,   // the worker died on the program: `message` names the signal
    TimedOut,  // the worker did not answer in time and was killed
  } kind = Rendered;
  std::string message;
  runtime::Image image;
};

class GlWorker {
 public:
  // What the worker runs for each program; made by `setup` in the worker, after the fork, so that
  // the GL context and everything the driver starts (its threads) exist there only.
  using Job = std::function<GlOutcome(const std::string& name, const std::string& text)>;

  // The worker is started on the first run() and again after one that crashed or timed out.
  GlWorker(std::function<Job()> setup, int timeout_seconds);
  ~GlWorker();
  GlWorker(const GlWorker&) = delete;
  GlWorker& operator=(const GlWorker&) = delete;

  GlOutcome run(const std::string& name, const std::string& text);

 private:
  void start();
  void stop();  // kills the worker if it is running, and reaps it
  std::function<Job()> setup_;
  int timeout_seconds_;
  pid_t pid_ = -1;
  int to_worker_ = -1, from_worker_ = -1;
};

}  // namespace lightshop::difftest
