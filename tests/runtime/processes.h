#pragma once
// Processes a test starts, ended when the test ends — also when it fails (the destructors run on
// every path out of a test, ASSERTs included) and when the test program dies without running
// them (a crash, an abort, a kill: the child asked the kernel to kill it when its parent goes).
// An X server on a free display for window tests.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace lightshop::test {

// A child process: argv[0] is looked up on PATH; `environment` entries are added to ours.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& environment = {},
               const std::string& log = "/dev/null", int keep_fd = -1) {
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ != 0) return;
    setpgid(0, 0);  // its own group, so that what it starts ends with it
    // Killed when the thread that started it ends, however it ends; if it already has, now.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    for (const std::string& e : environment) putenv(const_cast<char*>(e.c_str()));
    int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) {
      dup2(out, 1);
      dup2(out, 2);
    }
    for (int fd = 3; fd < 1024; ++fd)
      if (fd != keep_fd) close(fd);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int pid() const { return pid_; }
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return false;
    }
    return true;
  }
  // SIGTERM to its group, SIGKILL after two seconds.
  void stop() {
    if (pid_ <= 0) return;
    kill(-pid_, SIGTERM);
    kill(pid_, SIGTERM);
    for (int i = 0; i < 200; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(-pid_, SIGKILL);
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  int pid_ = -1;
};

// Xvfb on the first free display (it says which through -displayfd), ended with the object. A
// server that has not named its display within 30 seconds is ended and ok() is false.
class VirtualDisplay {
 public:
  explicit VirtualDisplay(const std::string& screen = "1280x800x24") {
    int fds[2];
    if (pipe(fds) != 0) return;
    server_ =
        std::make_unique<ChildProcess>(std::vector<std::string>{"Xvfb", "-displayfd", std::to_string(fds[1]),
                                                                "-nolisten", "tcp", "-screen", "0", screen},
                                       std::vector<std::string>{}, "/dev/null", fds[1]);
    close(fds[1]);
    std::string number;
    char c = 0;
    pollfd ready{fds[0], POLLIN, 0};
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < end && poll(&ready, 1, 100) >= 0) {
      if (!(ready.revents & (POLLIN | POLLHUP))) continue;
      if (read(fds[0], &c, 1) != 1 || c == '\n') break;
      number += c;
    }
    close(fds[0]);
    if (number.empty() || c != '\n') {
      server_.reset();
      return;
    }
    display_ = ":" + number;
  }
  bool ok() const { return !display_.empty(); }
  const std::string& display() const { return display_; }  // ":3"
  int server_pid() const { return server_ ? server_->pid() : -1; }

 private:
  std::unique_ptr<ChildProcess> server_;
  std::string display_;
};

}  // namespace lightshop::test
