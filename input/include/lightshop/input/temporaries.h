#pragma once
// Temporaries in progress, and how an output takes their place: the rule behind every tool's
// "no partial output" (docs/cli.md). A temporary file or folder is registered before it is
// created and unregistered once renamed into place or removed; a SIGINT, SIGTERM or SIGHUP that
// arrives meanwhile removes every registered temporary and then ends the process by the same
// signal, so its exit status is the signal's (130 for SIGINT in a shell) and nothing is left.
//
// The handler is installed at each registration, for each of the three signals only where the
// process has the default action then: a program that handles or ignores one itself (the
// Python interpreter's SIGINT becomes KeyboardInterrupt once the call returns; `nohup` ignores
// SIGHUP) keeps its own behaviour. The handler is async-signal-safe: it only unlinks, removes and
// renames paths registered beforehand (and the entries of a registered folder, which are flat).
#include <filesystem>
#include <string>

namespace lightshop::input {

enum class TemporaryKind {
  file,    // removed with unlink
  folder,  // its entries unlinked, then the folder removed (one level: temporaries are flat)
};

// A registered temporary. The destructor removes what is still at the path, unless release()
// said it was renamed into place, and unregisters it. At most kMaxTemporaries at once in a
// process; beyond that one is removed on every ordinary path but not on a signal.
class Temporary {
 public:
  Temporary(std::filesystem::path path, TemporaryKind kind);
  ~Temporary();
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The temporary was renamed onto its output: nothing of it is left to remove.
  void release();

 private:
  std::filesystem::path path_;
  TemporaryKind kind_;
  int slot_ = -1;
  bool released_ = false;
};

inline constexpr int kMaxTemporaries = 64;

// Puts the finished folder `temporary` in place of `folder`, so that an output is never missing:
// with nothing at `folder`, a rename; otherwise the two are exchanged in one step
// (renameat2 RENAME_EXCHANGE), and the old folder, now under the temporary's name, is removed.
// Where the file system refuses the exchange (some network and FUSE file systems), the old folder
// is renamed aside first and the new one renamed in; the name aside is registered to be renamed
// back (or removed, once the new one is in place) on a signal, so a kill between the two renames
// still leaves an output. "" on success, else why not in the system's words; on failure the old
// folder is where it was.
//
// Test hook: with the environment variable LIGHTSHOP_NO_RENAME_EXCHANGE=1, the exchange is not
// tried and the rename-aside path is taken, as on a file system that refuses it, so that the
// tests can show that path never leaves the output missing either.
std::string replace_folder(const std::filesystem::path& temporary, const std::filesystem::path& folder);

}  // namespace lightshop::input
