// Fuzz target: any bytes as lightfield.toml (and as .lsf metadata, where `images` is optional).
// Every outcome is a parsed manifest or a clean Error; a parsed manifest formats and re-parses.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace lf = lightshop::lightfield;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool require_images : {true, false}) {
    try {
      lf::Manifest m = lf::parse_manifest(text, "fuzz.toml", require_images);
      if (require_images) (void)lf::view_file_name(m, m.geometry.cols - 1, m.geometry.rows - 1, 1);
      // What the library writes, it reads back.
      lf::Manifest again = lf::parse_manifest(lf::format_manifest(m), "formatted.toml", false);
      if (again.geometry.cols != m.geometry.cols || again.geometry.rows != m.geometry.rows) std::abort();
    } catch (const lf::Error&) {
    }
  }
  return 0;
}
