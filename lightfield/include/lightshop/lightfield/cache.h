#pragma once
// The import cache: light fields imported on the fly (a Stanford or HCI folder, a quilt) are kept
// as packed .lsf files, so that the next load of the same unchanged source maps one file instead
// of decoding every view again (docs/lightfield-format.md, "The import cache"). Like Mesa's
// shader cache: keyed by each source file's path, size and modification time, bounded in size,
// entries written under a temporary name and renamed, a damaged entry ignored and replaced.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/manifest.h"

namespace lightshop::lightfield {

// The largest total size of the entries, unless LIGHTSHOP_CACHE_MAX_SIZE says otherwise.
inline constexpr std::uint64_t kDefaultCacheBytes = std::uint64_t{1} << 30;
// Sources modified this recently are not stored: a file written again within the file system's
// timestamp granularity could keep its size and time, and the entry would then be stale.
inline constexpr int kCacheSettleSeconds = 2;

struct CacheSettings {
  std::filesystem::path dir;  // empty: the cache is off
  std::uint64_t max_bytes = kDefaultCacheBytes;
};

// From the environment: LIGHTSHOP_CACHE_DISABLE (true/1/yes: off), LIGHTSHOP_CACHE_DIR (else
// $XDG_CACHE_HOME/lightshop, else $HOME/.cache/lightshop), LIGHTSHOP_CACHE_MAX_SIZE (bytes, or
// with a K, M or G suffix).
CacheSettings cache_settings_from_environment();

// What identifies an import: the format, the importer's version, the source's absolute path and,
// for a folder, every regular file in it (name, size, modification time in nanoseconds).
// nullopt when the source cannot be listed (the import then reports why). `settled` is set to
// false when a file was modified within kCacheSettleSeconds.
std::optional<std::string> import_cache_key(const std::string& format, const std::filesystem::path& src,
                                            bool& settled);

// The entry for `key`, loaded, or nullopt. An entry that is damaged (truncated, not a .lsf, or
// for another key) is removed.
std::optional<LightField> cache_lookup(const CacheSettings& settings, const std::string& key);

// Stores `lf` for `key`, then removes the least recently used entries past max_bytes. Errors
// (a read-only or full disk) are ignored: a cache that cannot be written costs time only.
void cache_store(const CacheSettings& settings, const std::string& key, const LightField& lf);

// The file that holds (or would hold) `key`'s entry.
std::filesystem::path cache_entry_path(const CacheSettings& settings, const std::string& key);

}  // namespace lightshop::lightfield
