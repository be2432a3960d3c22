#include "lightshop/input/temporaries.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace lightshop::input {
namespace {

// A slot's life: free -> claimed (the path being copied in) -> active -> free. The signal handler
// touches only active slots, and marks one `removing` first, so a thread that ends the
// registration at the same moment leaves the slot to it instead of reusing it.
enum State : int { kFree, kClaimed, kActive, kRemoving };
enum Action : int { kUnlink, kRemoveFolder, kRestore };

struct Slot {
  std::atomic<int> state{kFree};
  int action = kUnlink;
  char path[PATH_MAX] = {};
  char target[PATH_MAX] = {};  // kRestore: where the folder at `path` is renamed back to
};

Slot g_slots[kMaxTemporaries];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Async-signal-safe from here to the handler's end: system calls on fixed buffers only.
void remove_folder_entries(const char* folder) {
  const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buffer[8192];
  for (;;) {
    // getdents64 is a plain system call (readdir allocates, so it is not async-signal-safe).
#ifdef __EMSCRIPTEN__
    // The page's WebAssembly build has no signals to clean up after.
    const long n = 0;
    (void)buffer;
#else
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
#endif
    if (n <= 0) break;
    for (long at = 0; at < n;) {
      struct Entry {
        ino64_t ino;
        off64_t off;
        unsigned short reclen;
        unsigned char type;
        char name[1];
      };
      const auto* e = reinterpret_cast<const Entry*>(buffer + at);
      at += e->reclen;
      if (std::strcmp(e->name, ".") == 0 || std::strcmp(e->name, "..") == 0) continue;
      if (::unlinkat(fd, e->name, 0) != 0 && errno == EISDIR) ::unlinkat(fd, e->name, AT_REMOVEDIR);
    }
  }
  ::close(fd);
}

void remove_folder(const char* folder) {
  // Another thread may still be adding a file as the entries go: a few passes.
  for (int pass = 0; pass < 8; ++pass) {
    remove_folder_entries(folder);
    if (::rmdir(folder) == 0 || errno != ENOTEMPTY) return;
  }
}

void carry_out(Slot& slot) {
  if (slot.action == kUnlink)
    ::unlink(slot.path);
  else if (slot.action == kRemoveFolder)
    remove_folder(slot.path);
  else if (::rename(slot.path, slot.target) != 0)
    remove_folder(slot.path);  // the new one is in place
}

void on_signal(int signal) {
  const int saved = errno;
  for (Slot& slot : g_slots) {
    int expected = kActive;
    if (slot.state.compare_exchange_strong(expected, kRemoving)) carry_out(slot);
  }
  errno = saved;
  // SA_RESETHAND restored the default action; the signal is blocked until this returns, then
  // ends the process as if no handler had been there.
  ::raise(signal);
}

void install_handler() {
  for (int signal : kSignals) {
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL ||
        (current.sa_flags & SA_SIGINFO) != 0)
      continue;  // the program's own handling (or ignoring) stays
    struct sigaction ours {};
    ours.sa_handler = on_signal;
    sigfillset(&ours.sa_mask);  // no other of ours interrupts the removal
    ours.sa_flags = SA_RESETHAND | SA_RESTART;
    ::sigaction(signal, &ours, nullptr);
  }
}

bool copy_path(char (&into)[PATH_MAX], const std::filesystem::path& path) {
  const std::string& s = path.native();
  if (s.size() >= PATH_MAX || s.find('\0') != std::string::npos) return false;
  std::memcpy(into, s.c_str(), s.size() + 1);
  return true;
}

// Registers; -1 when every slot is taken or the path is too long to hold.
int register_slot(const std::filesystem::path& path, Action action,
                  const std::filesystem::path& target = {}) {
  // At every registration, not once: a program that reset a signal to its default action since
  // (a child after fork) gets the handler back; one that handles or ignores it keeps its own.
  install_handler();
  std::error_code ec;
  // Absolute: the handler must find it whatever the working folder is by then.
  const std::filesystem::path where = std::filesystem::absolute(path, ec);
  const std::filesystem::path back = target.empty() ? target : std::filesystem::absolute(target, ec);
  if (ec) return -1;
  for (int i = 0; i < kMaxTemporaries; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    Slot& slot = g_slots[i];
    slot.action = action;
    if (!copy_path(slot.path, where) || !copy_path(slot.target, back)) {
      slot.state.store(kFree);
      return -1;
    }
    slot.state.store(kActive);
    return i;
  }
  return -1;
}

void unregister_slot(int slot) {
  if (slot < 0) return;
  int expected = kActive;
  // A handler already at work on it ends the process: it keeps the slot.
  g_slots[slot].state.compare_exchange_strong(expected, kFree);
}

void remove_now(const std::filesystem::path& path, TemporaryKind kind) {
  std::error_code ec;
  if (kind == TemporaryKind::folder)
    std::filesystem::remove_all(path, ec);
  else
    std::filesystem::remove(path, ec);
}

}  // namespace

Temporary::Temporary(std::filesystem::path path, TemporaryKind kind)
    : path_(std::move(path)),
      kind_(kind),
      slot_(register_slot(path_, kind == TemporaryKind::folder ? kRemoveFolder : kUnlink)) {}

Temporary::~Temporary() {
  if (!released_) remove_now(path_, kind_);
  unregister_slot(slot_);
}

void Temporary::release() {
  released_ = true;
  unregister_slot(slot_);
  slot_ = -1;
}

std::string replace_folder(const std::filesystem::path& temporary, const std::filesystem::path& folder) {
  struct stat st {};
  if (::lstat(folder.c_str(), &st) != 0) {
    if (::rename(temporary.c_str(), folder.c_str()) != 0) return std::strerror(errno);
    return "";
  }
#ifdef __EMSCRIPTEN__
  // No renameat2 in the page's WebAssembly build: the rename-aside path below.
  errno = ENOSYS;
  if (false) {
#else
  // The test hook (temporaries.h): as on a file system that cannot exchange.
  const char* no_exchange = std::getenv("LIGHTSHOP_NO_RENAME_EXCHANGE");
  const bool exchange = !no_exchange || std::strcmp(no_exchange, "1") != 0;
  if (!exchange) errno = EINVAL;
  if (exchange && ::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0) {
#endif
    // The old folder now bears the temporary's name, which is still registered for removal.
    remove_now(temporary, TemporaryKind::folder);
    return "";
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) return std::strerror(errno);
  // The file system cannot exchange: the old folder aside, registered to come back on a signal.
  std::filesystem::path aside = temporary;
  aside += ".old";
  const int slot = register_slot(aside, kRestore, folder);
  if (::rename(folder.c_str(), aside.c_str()) != 0) {
    const int err = errno;
    unregister_slot(slot);
    return std::strerror(err);
  }
  if (::rename(temporary.c_str(), folder.c_str()) != 0) {
    const int err = errno;
    ::rename(aside.c_str(), folder.c_str());
    unregister_slot(slot);
    return std::strerror(err);
  }
  remove_now(aside, TemporaryKind::folder);
  unregister_slot(slot);
  return "";
}

}  // namespace lightshop::input
