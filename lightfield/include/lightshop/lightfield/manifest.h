#pragma once
// The `lightfield.toml` manifest (docs/lightfield-format.md). The same keys, minus
// `images`, are the metadata block of a packed .lsf file.

#include <map>
#include <optional>
#include <string>

#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield {

struct Manifest {
  Geometry geometry;
  Content content = Content::color;
  // File-name pattern with {row} {col} {index} (and {layer} = pos|dir for ray tables); a format
  // spec `:0N` zero-pads. Empty in .lsf metadata.
  std::string images;
  // Optional depth maps, one per view: a pattern like `images` ({row} {col} {index}) naming PFM,
  // float EXR or 16-bit PNG files; each value times `depth_scale` is the depth
  // (docs/lightfield-format.md, "Depth"). Empty in .lsf metadata (the depth plane holds it).
  std::string depth;
  double depth_scale = 1;
  // Absent: straight alpha for 8/16-bit images, premultiplied for float images.
  std::optional<bool> premultiplied;
  // Free-form provenance written by importers ([source] table), kept verbatim as strings.
  std::map<std::string, std::string> source;
};

// Parses manifest text; `file` names it in diagnostics. `require_images`: folders need `images`.
Manifest parse_manifest(const std::string& text, const std::string& file, bool require_images);
Manifest read_manifest(const std::string& path);
std::string format_manifest(const Manifest&);

// The file name of view (col, row) (sublayer 1 = the direction image of a ray table).
std::string view_file_name(const Manifest&, int col, int row, int sublayer = 0);
// The depth map file of view (col, row) (the `depth` pattern).
std::string depth_file_name(const Manifest&, int col, int row);
// A pattern's file name for view (col, row) of a light field `cols` wide.
std::string pattern_file_name(const std::string& pattern, int cols, int col, int row, int sublayer);

}  // namespace lightshop::lightfield
