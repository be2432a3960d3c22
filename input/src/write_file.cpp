#include "lightshop/input/write_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>

#include "lightshop/input/read_file.h"
#include "lightshop/input/temporaries.h"

namespace lightshop::input {
namespace {

// The longest file name the output's folder takes (255 on the usual file systems; a folder not
// made yet, as a sequence's, is assumed to take that too).
std::size_t longest_name_in(const std::filesystem::path& folder) {
  const std::filesystem::path where = folder.empty() ? std::filesystem::path(".") : folder;
  const long limit = ::pathconf(where.c_str(), _PC_NAME_MAX);
  return limit > 0 ? static_cast<std::size_t>(limit) : NAME_MAX;
}

}  // namespace

std::filesystem::path output_destination(const std::filesystem::path& path) {
  struct stat link {};
  if (has_nul(path.native()) || ::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
  std::error_code ec;
  std::filesystem::path named = std::filesystem::canonical(path, ec);
  return ec ? path : named;  // a link to nothing, or a loop: output_problem says so
}

std::string output_problem(const std::filesystem::path& path) {
  if (has_nul(path.native())) return "the name contains a NUL byte";
  const std::filesystem::path destination = output_destination(path);
  const std::size_t longest = longest_name_in(destination.parent_path());
  const std::size_t length = destination.filename().native().size();
  if (length > longest) return "the name is longer than " + std::to_string(longest) + " bytes";
  // Found now rather than at the rename, after all the work was done.
  const std::size_t added = temporary_sibling(destination).filename().native().size() - length;
  if (length + added > longest)
    return "the name is too long for the temporary file written beside it (at most " +
           std::to_string(longest - added) + " bytes here)";
  struct stat st {};
  if (::lstat(destination.c_str(), &st) != 0) return "";  // nothing there yet
  if (S_ISLNK(st.st_mode))
    return "is a symlink that names no file; an output can only replace a regular file";
  if (S_ISREG(st.st_mode)) return "";
  return regular_file_problem(destination) + "; an output can only replace a regular file";
}

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::string name = ".";
  name.append(path.stem().native())
      .append(".tmp.")
      .append(host)
      .append(".")
      .append(std::to_string(::getpid()))
      .append(path.extension().native());
  std::filesystem::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

std::string write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) return std::strerror(errno);
  std::string failure;
  for (std::size_t done = 0; done < bytes.size() && failure.empty();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      failure = std::strerror(errno);
    else
      done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && failure.empty()) failure = std::strerror(errno);
  return failure;
}

std::string write_file_atomically(const std::filesystem::path& output, std::string_view bytes) {
  if (std::string problem = output_problem(output); !problem.empty()) return problem;
  const std::filesystem::path path = output_destination(output);
  Temporary tmp(temporary_sibling(path), TemporaryKind::file);
  std::string failure = write_bytes(tmp.path(), bytes);
  if (failure.empty() && std::rename(tmp.path().c_str(), path.c_str()) != 0) failure = std::strerror(errno);
  if (failure.empty()) tmp.release();
  return failure.empty() ? "" : "cannot write: " + failure;
}

}  // namespace lightshop::input
