#include "lightshop/difftest/gl_worker.h"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace lightshop::difftest {
namespace {

// The messages between the tester and its worker, over one socket: a request is the program's
// name and text; an answer is the outcome's kind, its message and its image.
bool write_all(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = send(fd, p, size, MSG_NOSIGNAL);  // a dead worker is an error here, not SIGPIPE
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Reads `size` bytes, waiting until `deadline` at most (none when it is the epoch).
enum class Read { Ok, Closed, TimedOut };
Read read_all(int fd, void* data, size_t size, std::chrono::steady_clock::time_point deadline) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    if (deadline.time_since_epoch().count() != 0) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return Read::TimedOut;
      pollfd pfd{fd, POLLIN, 0};
      int r = poll(&pfd, 1, static_cast<int>(left.count()));
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) return Read::TimedOut;
      if (r < 0) return Read::Closed;
    }
    ssize_t n = read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Read::Closed;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return Read::Ok;
}

bool write_string(int fd, const std::string& s) {
  const uint32_t n = static_cast<uint32_t>(s.size());
  return write_all(fd, &n, sizeof n) && write_all(fd, s.data(), s.size());
}

Read read_string(int fd, std::string& s, std::chrono::steady_clock::time_point deadline) {
  uint32_t n = 0;
  Read r = read_all(fd, &n, sizeof n, deadline);
  if (r != Read::Ok) return r;
  s.resize(n);
  return read_all(fd, s.data(), n, deadline);
}

// The worker: answers requests until the tester closes its end.
[[noreturn]] void serve(int fd, const std::function<GlWorker::Job()>& setup) {
  GlWorker::Job job;
  std::string setup_error;
  try {
    job = setup();
  } catch (const std::exception& e) {
    setup_error = e.what();
  }
  const std::chrono::steady_clock::time_point no_deadline{};
  for (;;) {
    std::string name, text;
    if (read_string(fd, name, no_deadline) != Read::Ok || read_string(fd, text, no_deadline) != Read::Ok)
      _exit(0);
    GlOutcome out;
    if (!setup_error.empty()) {
      out = {GlOutcome::Rejected, "GL context: " + setup_error, {}};
    } else {
      try {
        out = job(name, text);
      } catch (const std::exception& e) {
        out = {GlOutcome::Rejected, e.what(), {}};
      }
    }
    const uint8_t kind = static_cast<uint8_t>(out.kind);
    const int32_t size[2] = {out.image.width, out.image.height};
    const uint32_t floats = static_cast<uint32_t>(out.image.rgba.size());
    if (!write_all(fd, &kind, 1) || !write_string(fd, out.message) || !write_all(fd, size, sizeof size) ||
        !write_all(fd, &floats, sizeof floats) ||
        !write_all(fd, out.image.rgba.data(), floats * sizeof(float)))
      _exit(0);
  }
}

std::string signal_text(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* name = sigabbrev_np(s);
    return "signal " + std::to_string(s) + (name ? std::string(" (SIG") + name + ")" : std::string());
  }
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "status " + std::to_string(status);
}

}  // namespace

GlWorker::GlWorker(std::function<Job()> setup, int timeout_seconds)
    : setup_(std::move(setup)), timeout_seconds_(timeout_seconds) {}

GlWorker::~GlWorker() {
  stop();
}

void GlWorker::start() {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw std::runtime_error(std::string("cannot start the GL worker: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered is written twice
  pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("cannot start the GL worker: ") + std::strerror(errno));
  }
  if (pid == 0) {
    close(fds[0]);
    serve(fds[1], setup_);
  }
  close(fds[1]);
  pid_ = pid;
  to_worker_ = from_worker_ = fds[0];
}

void GlWorker::stop() {
  if (pid_ < 0) return;
  close(to_worker_);  // the worker exits on end of input; a stuck one is killed
  kill(pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  to_worker_ = from_worker_ = -1;
}

GlOutcome GlWorker::run(const std::string& name, const std::string& text) {
  if (pid_ < 0) start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds_);
  Read r = Read::Closed;
  GlOutcome out;
  uint8_t kind = 0;
  int32_t size[2] = {0, 0};
  uint32_t floats = 0;
  if (write_string(to_worker_, name) && write_string(to_worker_, text)) {
    r = read_all(from_worker_, &kind, 1, deadline);
    if (r == Read::Ok) r = read_string(from_worker_, out.message, deadline);
    if (r == Read::Ok) r = read_all(from_worker_, size, sizeof size, deadline);
    if (r == Read::Ok) r = read_all(from_worker_, &floats, sizeof floats, deadline);
    if (r == Read::Ok && floats != static_cast<uint64_t>(size[0]) * size[1] * 4 && floats != 0)
      r = Read::Closed;
    if (r == Read::Ok) {
      out.image.rgba.resize(floats);
      r = read_all(from_worker_, out.image.rgba.data(), floats * sizeof(float), deadline);
    }
  }
  if (r == Read::Ok) {
    out.kind = static_cast<GlOutcome::Kind>(kind);
    out.image.width = size[0];
    out.image.height = size[1];
    return out;
  }
  if (r == Read::TimedOut) {
    stop();
    return {GlOutcome::TimedOut,
            "no answer in " + std::to_string(timeout_seconds_) + " s: the worker was killed",
            {}};
  }
  // The worker ended without answering: the program ended it.
  close(to_worker_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  to_worker_ = from_worker_ = -1;
  return {GlOutcome::Crashed, "the GL worker died on it: " + signal_text(status), {}};
}

}  // namespace lightshop::difftest
