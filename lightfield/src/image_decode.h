#pragma once
// Internal: decoding one image file into the library's stored forms.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield::detail {

struct ImageProbe {
  int width = 0, height = 0, channels = 0;
  bool eight_bit = false;  // uint8 samples: stored as rgba8; anything else as rgba32f
  std::string quilt_geometry;  // the kQuiltGeometryAttribute text, when the file has one
};

// Reads the header only. Throws Error naming `path` (missing: io; undecodable: data).
ImageProbe probe_image(const std::filesystem::path& path);

// Decodes into the stored form of `encoding` (rgba8: sRGB premultiplied-in-linear; rgba32f:
// linear premultiplied, or raw values when !color). `dst` holds width*height texels.
// Checks the size against expected_w/h first (when nonzero) and names `what` in messages.
void decode_image(const std::filesystem::path& path, Encoding encoding, std::byte* dst,
                  int expected_w, int expected_h, std::optional<bool> premultiplied, bool color,
                  const std::string& what, const std::string& size_source);

// Writes one layer of `lf` (colour: 8-bit straight-alpha sRGB; ray tables: float).
void write_layer_image(const LightField& lf, int layer, const std::filesystem::path& path);
// Writes RGBA8 straight-alpha sRGB pixels, with string attributes (name, value) where the format
// keeps them.
void write_rgba8_image(const std::filesystem::path& path, int w, int h, const std::uint8_t* rgba,
                       const std::vector<std::pair<std::string, std::string>>& attributes = {});

// Decodes `files` (one per layer, in layer order) in parallel into a new light field; all must
// have the size of the first. `source_name` names the origin in limit errors.
LightField load_file_list(const std::vector<std::filesystem::path>& files, const Geometry& g,
                          Content content, std::optional<bool> premultiplied,
                          const LoadOptions& options, const std::string& source_name);

}  // namespace lightshop::lightfield::detail
