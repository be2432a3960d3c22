#pragma once
// What a light field holds, colours or a ray table, decided in one place for every tool: `lsc`
// and the language server check `LiSampleLF` and `LiWarpRayLookup` against it (E0401), and the
// runtime and the Python module before they load anything. It follows load()'s rules, reading
// only what it must: a packed `.lsf` file's header and metadata, a folder's `lightfield.toml`;
// folders to import (Stanford, HCI, quilts, grids) hold colours.
#include <filesystem>
#include <optional>
#include <string>

#include "lightshop/lightfield/lightfield.h"

namespace lightshop::lightfield {

// nullopt when it cannot be told without loading: a missing, unreadable or malformed light field
// (loading it reports why). `import_format`: the scene's `format` key, if it gave one.
std::optional<Content> probe_content(const std::filesystem::path& path,
                                     const std::string& import_format = {});

}  // namespace lightshop::lightfield
