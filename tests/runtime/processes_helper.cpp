// Not a test of its own: processes_test.cpp runs this program, which starts processes the way a
// test does (a `sleep`, and Xvfb when LIGHTSHOP_XVFB is set), writes their ids to the file
// $LIGHTSHOP_PIDS, and then leaves as $LIGHTSHOP_HOW says: `fail` (a failed ASSERT), `abort` (a
// crash) or `kill` (SIGKILL, as a time limit or the out-of-memory killer would).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "processes.h"

namespace {

TEST(ProcessesHelper, StartsProcessesThenLeaves) {
  const char* pids = std::getenv("LIGHTSHOP_PIDS");
  const char* how_env = std::getenv("LIGHTSHOP_HOW");
  ASSERT_TRUE(pids && how_env) << "run by processes_test only";
  const std::string how = how_env;
  lightshop::test::ChildProcess sleeper({"sleep", "300"});
  std::unique_ptr<lightshop::test::VirtualDisplay> display;
  if (std::getenv("LIGHTSHOP_XVFB")) {
    display = std::make_unique<lightshop::test::VirtualDisplay>("64x64x24");
    ASSERT_TRUE(display->ok()) << "Xvfb did not start";
  }
  ASSERT_TRUE(sleeper.running());
  const std::string tmp = std::string(pids) + ".tmp";
  {
    std::ofstream out(tmp);
    out << sleeper.pid() << "\n";
    if (display) out << display->server_pid() << "\n";
  }
  ASSERT_EQ(std::rename(tmp.c_str(), pids), 0);
  if (how == "abort") {
    rlimit none{0, 0};
    setrlimit(RLIMIT_CORE, &none);  // no core file left behind
    std::abort();
  }
  if (how == "kill") raise(SIGKILL);
  FAIL() << "failing on purpose, with the processes running";
}

}  // namespace
