#pragma once
// Imports (docs/language.md, "Imports"): `import "focus.lsl";` at file scope makes the file-scope
// names of another file visible in the importing one. Each file is read and parsed once, its
// spans carry its own FileId, and nothing is pasted. The compiler has no file system: an
// ImportLoader finds and reads the files, and the compiler checks the limits below before it
// asks for any text.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::compiler {

// Limits of a program's files (E0704), each checked before the file past it is read. A program
// of a few hundred files is a library far beyond any real one; 32 imports within imports leave
// any layering room while keeping the loader's recursion shallow; the text of all the files
// together has the limit of one file, which keeps every span in 32 bits.
inline constexpr size_t kMaxProgramFiles = 256;  // the program's own file included
inline constexpr int kMaxImportDepth = 32;       // the program's own imports are at depth 1
inline constexpr size_t kMaxProgramBytes = 16u << 20;

// Where an import leads.
struct ImportFound {
  enum class Status { Found, Missing, Refused };
  Status status = Status::Missing;
  // Found, Refused: the file's name as diagnostics print it and `lsc --deps` lists it.
  std::string path;
  // Found: the file's identity (a canonical path); imports of one key are one file. Empty: `path`.
  std::string key;
  // Refused: why, in words ("is a FIFO, not a regular file").
  std::string message;
  // Missing: the folders looked in, in order, and what could have been meant: the imports that
  // would have found a file (`focus.lsl` for `focuss.lsl`), for "did you mean".
  std::vector<std::string> looked_in;
  std::vector<std::string> nearby;
};

struct ImportText {
  enum class Status { Ok, TooLarge, Unreadable };
  Status status = Status::Unreadable;
  std::string text;
  std::string message;  // Unreadable: why, in words
};

class ImportLoader {
 public:
  virtual ~ImportLoader() = default;
  // Where `spec`, as written in `import "spec";` in the file named `importer`, leads.
  virtual ImportFound find(const std::string& importer, const std::string& spec) = 0;
  // The text of a file find() returned; TooLarge, without reading it, past `max_bytes`.
  virtual ImportText read(const ImportFound& file, size_t max_bytes) = 0;
  // The key (ImportFound::key) of the file named `path`, for the program's own file, so that an
  // import of it is known as a cycle.
  virtual std::string identity(const std::string& path) { return path; }
};

// Files given as text by name (Python's `sources`, the page, tests): `spec` is looked for
// relative to the importer's folder, then relative to each search folder, as names (no file
// system; `..` and `.` are resolved in the name).
class MemoryImportLoader : public ImportLoader {
 public:
  MemoryImportLoader() = default;
  explicit MemoryImportLoader(std::map<std::string, std::string> files, std::vector<std::string> search = {})
      : files_(std::move(files)), search_(std::move(search)) {}
  void add(std::string name, std::string text) { files_[std::move(name)] = std::move(text); }
  ImportFound find(const std::string& importer, const std::string& spec) override;
  ImportText read(const ImportFound& file, size_t max_bytes) override;

 private:
  std::map<std::string, std::string> files_;
  std::vector<std::string> search_;
};

// `folder` joined with `spec`, with `.` and `..` resolved lexically ("a/./b/../c.lsl" is
// "a/c.lsl"); `spec` alone when it is absolute or `folder` is empty.
std::string join_import_path(std::string_view folder, std::string_view spec);
// The folder part of a file name ("lib/focus.lsl" -> "lib", "focus.lsl" -> "").
std::string import_folder(std::string_view path);

}  // namespace lightshop::compiler
