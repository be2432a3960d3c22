#include "lightshop/lightfield/image_codec.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <mutex>

#include "oiio_module.h"
#include "png_codec.h"

namespace lightshop::lightfield::codec {
namespace {

bool is_png(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png";
}

// Where the module is: beside the executable or library holding this code (or in its
// lib/lightshop), else where the build put it.
std::vector<std::filesystem::path> module_candidates() {
  std::vector<std::filesystem::path> paths;
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&module_candidates), &self) && self.dli_fname && *self.dli_fname) {
    std::error_code ec;
    std::filesystem::path here = std::filesystem::canonical(self.dli_fname, ec).parent_path();
    if (!ec) {
      paths.push_back(here / LIGHTSHOP_OIIO_MODULE_NAME);
      paths.push_back(here.parent_path() / "lib" / "lightshop" / LIGHTSHOP_OIIO_MODULE_NAME);
    }
  }
  paths.emplace_back(LIGHTSHOP_OIIO_MODULE_BUILT);
  return paths;
}

// The module's table, loaded once; nullptr, with the reason in `why`, when it cannot be.
const ModuleApi* module(std::string& why) {
  static const ModuleApi* api = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const std::filesystem::path& p : module_candidates()) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec)) {
        tried += (tried.empty() ? "" : ", ") + p.string();
        continue;
      }
      void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* error = dlerror();
        failure = p.string() + ": " + (error ? error : "cannot be loaded");
        return;
      }
      auto entry = reinterpret_cast<const ModuleApi* (*)()>(dlsym(handle, kModuleSymbol));
      const ModuleApi* found = entry ? entry() : nullptr;
      if (!found || found->version != kModuleVersion) {
        failure = p.string() + ": not this version's OpenImageIO module";
        return;
      }
      api = found;  // loaded for the rest of the process
      return;
    }
    failure = "the OpenImageIO module is missing (looked for " + tried + ")";
  });
  if (!api) why = failure;
  return api;
}

}  // namespace

Outcome read(const std::filesystem::path& path, const ChooseTarget& choose) {
  if (is_png(path))
    if (std::optional<Outcome> done = read_png(path, choose)) return *done;
  std::string why;
  const ModuleApi* api = module(why);
  return api ? api->read(path, choose) : Outcome{Status::no_module, why};
}

Outcome write(const std::filesystem::path& path, const WriteSpec& spec, const void* data) {
  if (is_png(path))
    if (std::optional<Outcome> done = write_png(path, spec, data)) return *done;
  std::string why;
  const ModuleApi* api = module(why);
  return api ? api->write(path, spec, data) : Outcome{Status::no_module, why};
}

}  // namespace lightshop::lightfield::codec
