// The GL worker (gl_worker.h) with jobs that need no GL: an answer comes back whole, a job that
// crashes or hangs costs the worker and not the caller, and the next run gets a fresh worker.
#include "lightshop/difftest/gl_worker.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <stdexcept>
#include <vector>

namespace difftest = lightshop::difftest;
using Outcome = difftest::GlOutcome;

namespace {

// A job answering by name: "crash" raises SIGSEGV, "hang" sleeps, "fail" throws, "pid" returns
// the worker's process id as its message, anything else a 3x2 image whose values encode the text.
difftest::GlWorker::Job job() {
  return [](const std::string& name, const std::string& text) {
    if (name == "crash") {
      signal(SIGSEGV, SIG_DFL);  // as the driver dies, also under a sanitizer that catches SIGSEGV
      raise(SIGSEGV);
    }
    if (name == "hang") sleep(60);
    if (name == "fail") throw std::runtime_error("no such program");
    if (name == "pid") return Outcome{Outcome::Rendered, std::to_string(getpid()), {}};
    Outcome out{Outcome::Rendered, "rendered " + text, {}};
    out.image.width = 3;
    out.image.height = 2;
    for (int i = 0; i < 24; ++i)
      out.image.rgba.push_back(static_cast<float>(i) + 0.25f * static_cast<float>(text.size()));
    return out;
  };
}

}  // namespace

TEST(GlWorker, AnswersComeBackWhole) {
  difftest::GlWorker worker(job, 30);
  for (const std::string& text : std::vector<std::string>{"a", "bb", std::string(100000, 'x')}) {
    Outcome out = worker.run("p", text);
    ASSERT_EQ(out.kind, Outcome::Rendered);
    EXPECT_EQ(out.message, "rendered " + text);
    ASSERT_EQ(out.image.width, 3);
    ASSERT_EQ(out.image.height, 2);
    ASSERT_EQ(out.image.rgba.size(), 24u);
    EXPECT_FLOAT_EQ(out.image.rgba[23], 23.0f + 0.25f * static_cast<float>(text.size()));
  }
}

TEST(GlWorker, OneWorkerServesProgramAfterProgram) {
  difftest::GlWorker worker(job, 30);
  const std::string first = worker.run("pid", "").message;
  EXPECT_EQ(worker.run("pid", "").message, first);
  EXPECT_NE(first, std::to_string(getpid()));  // not the caller's process
}

TEST(GlWorker, ACrashIsTheProgramsOutcomeAndTheNextRunGetsAFreshWorker) {
  difftest::GlWorker worker(job, 30);
  const std::string before = worker.run("pid", "").message;
  Outcome crashed = worker.run("crash", "");
  EXPECT_EQ(crashed.kind, Outcome::Crashed);
  EXPECT_NE(crashed.message.find("SIGSEGV"), std::string::npos) << crashed.message;
  Outcome after = worker.run("pid", "");
  EXPECT_EQ(after.kind, Outcome::Rendered);
  EXPECT_NE(after.message, before);
  EXPECT_EQ(worker.run("p", "a").kind, Outcome::Rendered);
}

TEST(GlWorker, AWorkerThatDoesNotAnswerInTimeIsKilled) {
  difftest::GlWorker worker(job, 1);
  Outcome out = worker.run("hang", "");
  EXPECT_EQ(out.kind, Outcome::TimedOut);
  EXPECT_EQ(worker.run("p", "a").kind, Outcome::Rendered);
}

TEST(GlWorker, AJobsErrorIsARejectionAndTheWorkerLives) {
  difftest::GlWorker worker(job, 30);
  const std::string pid = worker.run("pid", "").message;
  Outcome out = worker.run("fail", "");
  EXPECT_EQ(out.kind, Outcome::Rejected);
  EXPECT_EQ(out.message, "no such program");
  EXPECT_EQ(worker.run("pid", "").message, pid);
}

TEST(GlWorker, ASetupThatFailsRejectsEveryProgramWithItsMessage) {
  difftest::GlWorker worker([]() -> difftest::GlWorker::Job { throw std::runtime_error("no EGL display"); },
                            30);
  for (int i = 0; i < 2; ++i) {
    Outcome out = worker.run("p", "a");
    EXPECT_EQ(out.kind, Outcome::Rejected);
    EXPECT_EQ(out.message, "GL context: no EGL display");
  }
}
