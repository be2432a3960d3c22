#pragma once
// Reading a whole input file without trusting it: only regular files (following symlinks) are
// read, never a FIFO, a device such as /dev/zero, a folder or a socket, and never more than a
// stated number of bytes. Opening never blocks (a FIFO without a writer would).
#include <cstddef>
#include <filesystem>
#include <string>

namespace lightshop::input {

enum class ReadStatus {
  ok,
  missing,      // no such file (or a dangling symlink)
  folder,       // a folder, not a file
  not_regular,  // a FIFO, device, socket, or a symlink loop
  too_large,    // larger than the limit
  unreadable,   // permission or I/O error
};

struct ReadResult {
  ReadStatus status = ReadStatus::unreadable;
  std::string text;     // the whole file when status == ok
  std::string message;  // why not, in words ("is a FIFO, not a regular file"), otherwise
  explicit operator bool() const { return status == ReadStatus::ok; }
};

// Reads `path` if it is a regular file of at most `max_bytes` bytes. The size is checked with
// fstat on the opened file before anything is read, and the read itself stops at max_bytes + 1
// (a file growing while it is read is refused too).
ReadResult read_regular_file(const std::filesystem::path& path, std::size_t max_bytes);

// Checks that `path` names a regular file (following symlinks) without opening it: "" if so,
// otherwise the reason in the same words as read_regular_file. Never throws.
std::string regular_file_problem(const std::filesystem::path& path);

// True when `path` contains a NUL byte: the operating system would see a shorter name.
bool has_nul(const std::string& path);

// The limit for each kind of text input (the reasons are in the docs of each format).
inline constexpr std::size_t kMaxTextFileBytes = 16u << 20;  // programs, scenes, manifests

}  // namespace lightshop::input
