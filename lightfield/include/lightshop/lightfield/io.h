#pragma once
// Loading and saving light fields: folders with a manifest, packed .lsf files, and folders that
// need importing, all through one entry point.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/manifest.h"

namespace lightshop::lightfield {

// Called with (done, total) while views are decoded or encoded; from worker threads, serialised.
using Progress = std::function<void(int done, int total)>;

struct LoadOptions {
  // For paths that need importing: "stanford", "hci", "quilt" or "grid" (import.h).
  std::string format;
  Progress progress;
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  // Sources that need importing go through the import cache (cache.h) unless this is false or
  // the environment turns it off.
  bool cache = true;
};

// A folder with lightfield.toml, a .lsf file, or (with options.format) a source to import.
LightField load(const std::filesystem::path& path, const LoadOptions& options = {});
// A folder with a lightfield.toml manifest. Views decode in parallel.
LightField load_folder(const std::filesystem::path& folder, const LoadOptions& options = {});
// Views named by `manifest` in `folder` (the importers use this with manifests they build).
LightField load_views(const std::filesystem::path& folder, const Manifest& manifest,
                      const LoadOptions& options = {});

// Writes a folder: lightfield.toml and one image per layer (colour: 8-bit sRGB straight-alpha
// PNG; ray tables: float EXR). Built in a temporary sibling folder, then renamed into place.
// An existing folder is replaced only when it holds a lightfield.toml (never an unrelated one).
void save_folder(const LightField&, const std::filesystem::path& folder, Manifest manifest = {},
                 const Progress& progress = {});

// Saves as a folder, or as .lsf (keeping the encoding) when the path ends in ".lsf".
void save(const LightField&, const std::filesystem::path& path, const Manifest& manifest = {},
          const Progress& progress = {});

// The manifest that describes `lf` (geometry, content; images pattern for its layers).
Manifest manifest_for(const LightField& lf);

// Decodes one image into linear premultiplied float RGBA (rows top first). `premultiplied`
// absent: straight alpha unless the file holds float data. Throws Error naming `path`.
std::vector<float> read_image_rgba(const std::filesystem::path& path, int& width, int& height,
                                   std::optional<bool> premultiplied, bool color = true);

// An image file's header: size, channels, whether its samples are 8-bit. Nothing is decoded.
struct ImageHeader {
  int width = 0, height = 0, channels = 0;
  bool eight_bit = false;
};
ImageHeader read_image_header(const std::filesystem::path& path);

// LF104 when `lf`'s geometry is one no reader takes (geometry_problem): the writers
// (save_folder, save_lsf) check it before anything is written.
void check_writable_geometry(const LightField& lf, const std::filesystem::path& path);

// Writes a file atomically: `write` gets a temporary path beside `path`, which is renamed onto
// `path` when `write` returns, and removed when it throws.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace lightshop::lightfield
