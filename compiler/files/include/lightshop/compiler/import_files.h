#pragma once
// Imports read from files (docs/language.md, "Imports"). An import is looked for beside the file
// that imports it, then in each folder of the search path in order: the tools' `--include-dir`
// folders, a scene file's `include_dirs`, the folders of LIGHTSHOP_INCLUDE_PATH, and last the
// library shipped with LightShop under the name `lightshop/` (`import "lightshop/focus.lsl";`).
// Files are read with lightshop_input's guards: regular files only, bounded before reading.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lightshop/compiler/imports.h"

namespace lightshop::compiler {

// One folder of the search path. With a `prefix`, it serves only imports that start with
// `prefix/`, looked for without it (`lightshop/focus.lsl` is `focus.lsl` in the library folder).
struct ImportFolder {
  std::filesystem::path folder;
  std::string prefix;
};

// The folders of LIGHTSHOP_INCLUDE_PATH (separated by `:`; empty entries skipped), in order.
std::vector<ImportFolder> environment_include_path();
// The shipped library: LIGHTSHOP_LIBRARY_DIR when set; else `share/lightshop/lsl` beside the
// running executable's folder (an installed LightShop), when it exists; else the build tree's.
ImportFolder library_folder();
// The whole search path of a tool: `include_dirs` (the command line's, then the scene's), then
// the environment's, then the library.
std::vector<ImportFolder> import_search_path(const std::vector<std::filesystem::path>& include_dirs);

class FileImportLoader : public ImportLoader {
 public:
  explicit FileImportLoader(std::vector<ImportFolder> search) : search_(std::move(search)) {}
  ImportFound find(const std::string& importer, const std::string& spec) override;
  ImportText read(const ImportFound& file, size_t max_bytes) override;
  std::string identity(const std::string& path) override;
  const std::vector<ImportFolder>& search() const { return search_; }

 private:
  std::vector<ImportFolder> search_;
};

}  // namespace lightshop::compiler
