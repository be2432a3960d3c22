#include "lightshop/compiler/import_files.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "lightshop/input/read_file.h"

namespace lightshop::compiler {
namespace fs = std::filesystem;

namespace {

// Names a "did you mean" may offer: at most this many entries of a folder are looked at, so a
// huge folder on the search path costs nothing noticeable.
constexpr size_t kMaxNearbyEntries = 4096;

std::string shown(const fs::path& p) {
  return p.lexically_normal().generic_string();
}

}  // namespace

std::vector<ImportFolder> environment_include_path() {
  std::vector<ImportFolder> out;
  const char* value = std::getenv("LIGHTSHOP_INCLUDE_PATH");
  if (!value) return out;
  std::string all(value);
  size_t at = 0;
  while (at <= all.size()) {
    size_t colon = all.find(':', at);
    if (colon == std::string::npos) colon = all.size();
    if (colon > at) out.push_back(ImportFolder{all.substr(at, colon - at), ""});
    at = colon + 1;
  }
  return out;
}

ImportFolder library_folder() {
  if (const char* dir = std::getenv("LIGHTSHOP_LIBRARY_DIR"); dir && *dir)
    return ImportFolder{dir, "lightshop"};
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path installed = exe.parent_path().parent_path() / "share" / "lightshop" / "lsl";
    if (fs::is_directory(installed, ec)) return ImportFolder{installed, "lightshop"};
  }
  return ImportFolder{LIGHTSHOP_LSL_LIBRARY_DIR, "lightshop"};
}

std::vector<ImportFolder> import_search_path(const std::vector<fs::path>& include_dirs) {
  std::vector<ImportFolder> out;
  for (const fs::path& d : include_dirs) out.push_back(ImportFolder{d, ""});
  for (ImportFolder& f : environment_include_path()) out.push_back(std::move(f));
  out.push_back(library_folder());
  return out;
}

ImportFound FileImportLoader::find(const std::string& importer, const std::string& spec) {
  ImportFound found;
  if (input::has_nul(spec)) {
    found.status = ImportFound::Status::Refused;
    found.path = spec;
    found.message = "contains a NUL byte";
    return found;
  }
  // Beside the importer first, then the search path; an absolute name is looked for as written.
  struct Place {
    fs::path folder;
    fs::path name;  // spec without the folder's prefix
    std::string prefix;
  };
  std::vector<Place> places;
  fs::path written(spec);
  if (written.is_absolute()) {
    places.push_back(Place{"", written, ""});
  } else {
    places.push_back(Place{fs::path(importer).parent_path(), written, ""});
    for (const ImportFolder& f : search_) {
      if (f.prefix.empty()) {
        places.push_back(Place{f.folder, written, ""});
      } else if (spec.size() > f.prefix.size() + 1 && spec.compare(0, f.prefix.size(), f.prefix) == 0 &&
                 spec[f.prefix.size()] == '/') {
        places.push_back(Place{f.folder, fs::path(spec.substr(f.prefix.size() + 1)), f.prefix});
      }
    }
  }
  for (const Place& p : places) {
    fs::path candidate = p.folder.empty() ? p.name : p.folder / p.name;
    found.looked_in.push_back(p.folder.empty() ? "." : shown(p.folder));
    std::error_code ec;
    fs::file_status status = fs::status(candidate, ec);
    if (ec || !fs::exists(status)) continue;
    found.path = shown(candidate);
    if (std::string problem = input::regular_file_problem(candidate); !problem.empty()) {
      found.status = ImportFound::Status::Refused;
      found.message = problem;
      return found;
    }
    found.status = ImportFound::Status::Found;
    found.key = identity(found.path);
    return found;
  }
  // What could have been meant: the .lsl files in the folders the import would look in.
  for (const Place& p : places) {
    fs::path sub = p.name.parent_path();
    fs::path folder = p.folder.empty() ? sub : p.folder / sub;
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end;
    size_t seen = 0;
    for (; !ec && it != end && seen < kMaxNearbyEntries; it.increment(ec), ++seen) {
      if (it->path().extension() != ".lsl") continue;
      fs::path meant = sub / it->path().filename();
      found.nearby.push_back((p.prefix.empty() ? "" : p.prefix + "/") + meant.generic_string());
    }
  }
  std::sort(found.nearby.begin(), found.nearby.end());
  found.nearby.erase(std::unique(found.nearby.begin(), found.nearby.end()), found.nearby.end());
  return found;
}

ImportText FileImportLoader::read(const ImportFound& file, size_t max_bytes) {
  ImportText out;
  input::ReadResult r = input::read_regular_file(file.path, std::min(max_bytes, input::kMaxTextFileBytes));
  if (r.status == input::ReadStatus::ok) {
    out.status = ImportText::Status::Ok;
    out.text = std::move(r.text);
  } else if (r.status == input::ReadStatus::too_large) {
    out.status = ImportText::Status::TooLarge;
  } else {
    out.message = r.message;
  }
  return out;
}

std::string FileImportLoader::identity(const std::string& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  return ec ? shown(fs::absolute(path, ec)) : canonical.generic_string();
}

}  // namespace lightshop::compiler
