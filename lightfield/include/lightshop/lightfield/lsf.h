#pragma once
// Packed light fields: one `.lsf` file (layout in docs/lightfield-format.md). The payload is read
// into page-aligned memory the light field owns, never mapped: a pack truncated or rewritten while
// in use cannot end the process with SIGBUS.

#include <cstdint>
#include <filesystem>
#include <string>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/manifest.h"

namespace lightshop::lightfield {

// Version 2 adds the depth plane (docs/lightfield-format.md, "Depth"); a file without depth is
// written as version 1, which every reader reads. This build reads both.
inline constexpr std::uint32_t kLsfVersion = 2;
inline constexpr std::uint32_t kLsfVersionWithoutDepth = 1;
// Header flag (version 2): the file carries a depth plane.
inline constexpr std::uint32_t kLsfFlagDepth = 1;
inline constexpr std::uint32_t kLsfHeaderSize = 128;
// The payload starts on a page boundary so a mapping hands aligned memory to the GL driver.
inline constexpr std::uint64_t kLsfPayloadAlignment = 4096;

struct LsfInfo {
  std::uint32_t version = 0;
  std::uint64_t file_size = 0;
  std::uint64_t payload_offset = 0;
  std::uint64_t payload_size = 0;
  Encoding encoding = Encoding::rgba8;
  int width = 0, height = 0, layers = 0;
  // The depth plane: float32, one width x height map per view, after the payload.
  bool has_depth = false;
  std::uint64_t depth_offset = 0;
  std::uint64_t depth_size = 0;
  Manifest manifest;
};

// Reads and validates the header and metadata only (every size against the file size).
LsfInfo read_lsf_info(const std::filesystem::path& path);
// Reads the file (LF303 when it is cut short while read); the light field owns the payload. A
// depth plane is read too and checked with check_depth_values.
LightField load_lsf(const std::filesystem::path& path);
// Writes `lf` in `encoding` (converted as needed), atomically.
// `fast_bc`: see LightField::converted.
void save_lsf(const LightField& lf, const std::filesystem::path& path, Encoding encoding,
              const Manifest& extra = {}, const std::function<void(int, int)>& progress = {},
              bool fast_bc = false);

bool is_lsf_path(const std::filesystem::path& path);

}  // namespace lightshop::lightfield
