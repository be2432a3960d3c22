// Every process a test starts through processes.h ends with the test, however the test ends: a
// failed ASSERT (the destructors run), a crash or a SIGKILL (the kernel kills the children when
// their parent dies). processes_helper starts them and leaves each way; then none may be running.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Whether `pid` is still a running `name` (a zombie has ended; an id reused by another program
// is not ours).
bool running_as(int pid, const std::string& name) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  size_t close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size() || line[close + 2] == 'Z') return false;
  size_t open = line.find('(');
  return line.substr(open + 1, close - open - 1) == name;
}

struct Outcome {
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  std::vector<int> pids;
  std::string log;
};

Outcome run_helper(const std::string& how, bool with_display) {
  fs::path dir = fs::temp_directory_path() / ("lightshop_processes_" + std::to_string(getpid()) + "_" + how);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path pids = dir / "pids", log = dir / "log";
  std::string command = "LIGHTSHOP_HOW=" + how + " LIGHTSHOP_PIDS=" + pids.string() +
                        (with_display ? " LIGHTSHOP_XVFB=1" : "") + " timeout -k 5 60 " +
                        PROCESSES_HELPER_PATH + " > " + log.string() + " 2>&1";
  int status = std::system(command.c_str());
  Outcome o;
  if (WIFSIGNALED(status))
    o.signal = WTERMSIG(status);
  else if (WEXITSTATUS(status) > 128)
    o.signal = WEXITSTATUS(status) - 128;  // the shell reports it
  else
    o.exit_code = WEXITSTATUS(status);
  std::ifstream in(pids);
  for (int pid; in >> pid;) o.pids.push_back(pid);
  std::ifstream l(log);
  std::stringstream text;
  text << l.rdbuf();
  o.log = text.str();
  fs::remove_all(dir);
  return o;
}

// Waits for the orphans to be killed and reaped (a minute at most: only a hang takes that long).
bool ends(int pid, const std::string& name) {
  for (int i = 0; i < 1200 && running_as(pid, name); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return !running_as(pid, name);
}

bool has_xvfb() {
  return std::system("command -v Xvfb >/dev/null 2>&1") == 0;
}

// Each must have ended; one that has not is ended here, so that this test too leaves nothing behind.
void check_ended(const Outcome& o, bool with_display) {
  ASSERT_EQ(o.pids.size(), with_display ? 2u : 1u) << o.log;
  const char* names[] = {"sleep", "Xvfb"};
  for (size_t i = 0; i < o.pids.size(); ++i) {
    if (ends(o.pids[i], names[i])) continue;
    ADD_FAILURE() << names[i] << " (" << o.pids[i] << ") is still running";
    kill(o.pids[i], SIGKILL);
  }
}

TEST(Processes, EndWhenTheTestFails) {
  const bool x = has_xvfb();
  Outcome o = run_helper("fail", x);
  EXPECT_EQ(o.exit_code, 1) << o.log;
  EXPECT_NE(o.log.find("failing on purpose"), std::string::npos) << o.log;
  check_ended(o, x);
}

TEST(Processes, EndWhenTheTestCrashes) {
  const bool x = has_xvfb();
  Outcome o = run_helper("abort", x);
  EXPECT_EQ(o.signal, SIGABRT) << o.log;
  check_ended(o, x);
}

TEST(Processes, EndWhenTheTestIsKilled) {
  const bool x = has_xvfb();
  Outcome o = run_helper("kill", x);
  EXPECT_EQ(o.signal, SIGKILL) << o.log;
  check_ended(o, x);
}

}  // namespace
