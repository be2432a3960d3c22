#include "lightshop/input/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lightshop::input {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

ReadResult failure(ReadStatus status, std::string message) {
  ReadResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

ReadResult open_failure(int err) {
  if (err == ENOENT || err == ENOTDIR) return failure(ReadStatus::missing, "no such file");
  if (err == ELOOP) return failure(ReadStatus::not_regular, "is a symlink loop, not a regular file");
  return failure(ReadStatus::unreadable, std::string("cannot open: ") + std::strerror(err));
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool has_nul(const std::string& path) {
  return path.find('\0') != std::string::npos;
}

std::string regular_file_problem(const std::filesystem::path& path) {
  if (has_nul(path.native())) return "the name contains a NUL byte";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return open_failure(errno).message;
  if (!S_ISREG(st.st_mode)) return kind_of(st.st_mode);
  return "";
}

ReadResult read_regular_file(const std::filesystem::path& path, std::size_t max_bytes) {
  if (has_nul(path.native())) return failure(ReadStatus::missing, "the name contains a NUL byte");
  // O_NONBLOCK: opening a FIFO that has no writer would otherwise wait for ever.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) return open_failure(errno);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    return failure(ReadStatus::unreadable, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    return failure(S_ISDIR(st.st_mode) ? ReadStatus::folder : ReadStatus::not_regular, kind_of(st.st_mode));
  auto too_large = [&](unsigned long long size) {
    return failure(ReadStatus::too_large, "is too large (" + std::to_string(size) + " bytes; the limit is " +
                                              std::to_string(max_bytes >> 20) + " MiB)");
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return too_large(static_cast<unsigned long long>(st.st_size));
  ReadResult r;
  r.text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  for (;;) {
    if (have == r.text.size()) {
      if (have > max_bytes) return too_large(have);
      // The file may have grown since fstat: read on, one block at a time, up to the limit.
      r.text.resize(std::min(max_bytes + 1, have + 65536));
      if (have == r.text.size()) return too_large(have);
    }
    ssize_t n = ::read(f.fd, r.text.data() + have, r.text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failure(ReadStatus::unreadable, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > max_bytes) return too_large(have);
  r.text.resize(have);
  r.status = ReadStatus::ok;
  return r;
}

}  // namespace lightshop::input
