#include "lightshop/lightfield/contents.h"

#include <system_error>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/manifest.h"

namespace lightshop::lightfield {
namespace fs = std::filesystem;

std::optional<Content> probe_content(const fs::path& path, const std::string& import_format) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return std::nullopt;
  try {
    // The order of load(): a packed file, then a format given, then what a folder holds.
    if (fs::is_regular_file(st) && is_lsf_path(path)) return read_lsf_info(path).manifest.content;
    if (!import_format.empty()) return Content::color;  // every importer makes colours
    if (fs::is_directory(st)) {
      if (fs::exists(fs::symlink_status(path / "lightfield.toml", ec)))
        return read_manifest((path / "lightfield.toml").string()).content;
      if (!detect_format(path).empty()) return Content::color;
      return std::nullopt;
    }
    if (fs::is_regular_file(st)) return read_lsf_info(path).manifest.content;
  } catch (const Error&) {
  }
  return std::nullopt;
}

}  // namespace lightshop::lightfield
