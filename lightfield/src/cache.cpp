#include "lightshop/lightfield/cache.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string_view>
#include <system_error>
#include <vector>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/lsf.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace {

// Raised when an importer's output for the same files changes, so that older entries miss.
constexpr int kImporterVersion = 2;  // 2: HCI imports carry the ground truth as depth
// The [source] note of an entry that holds its whole key (the file name is only its hash).
constexpr const char* kKeyNote = "import_cache_key";
// Well below the .lsf metadata limit (1 MiB): about 10 000 source files.
constexpr std::size_t kMaxKeyBytes = 512 * 1024;

bool env_true(const char* name) {
  const char* v = std::getenv(name);
  if (!v) return false;
  std::string s(v);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s == "1" || s == "true" || s == "yes" || s == "on";
}

// "1073741824", "512M", "2G", "64K"; nullopt when it is none of these.
std::optional<std::uint64_t> parse_size(std::string_view text) {
  std::uint64_t value = 0;
  std::size_t i = 0;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
    if (value > (std::uint64_t{1} << 50)) return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(text[i] - '0');
  }
  if (i == 0) return std::nullopt;
  if (i == text.size()) return value;
  if (i + 1 != text.size()) return std::nullopt;
  switch (std::toupper(static_cast<unsigned char>(text[i]))) {
    case 'K':
      return value << 10;
    case 'M':
      return value << 20;
    case 'G':
      return value << 30;
    default:
      return std::nullopt;
  }
}

// FNV-1a, 64 bits: stable across builds and platforms, which std::hash is not.
std::string hash_hex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// One file's part of the key; false when it cannot be stat'ed.
bool describe(const fs::path& file, std::string& key, bool& settled, std::int64_t now_ns) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return false;
  const std::int64_t mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  if (now_ns - mtime_ns < std::int64_t(kCacheSettleSeconds) * 1000000000) settled = false;
  key +=
      file.filename().string() + '\t' + std::to_string(st.st_size) + '\t' + std::to_string(mtime_ns) + '\n';
  return true;
}

void remove_quietly(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

// Removes the least recently used entries until the rest fit in max_bytes, and temporary files
// that a crashed writer left behind an hour or more ago.
void evict(const CacheSettings& settings) {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uint64_t size;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::error_code ec;
  const auto stale = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (fs::directory_iterator it(settings.dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    if (!it->is_regular_file(e2)) continue;
    const std::string name = it->path().filename().string();
    const fs::file_time_type used = it->last_write_time(e2);
    if (e2) continue;
    // A temporary of a writer that died (input::temporary_sibling: `.STEM.tmp.HOST.PID.lsf`).
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos &&
        it->path().extension() == ".lsf") {
      if (used < stale) remove_quietly(it->path());
      continue;
    }
    if (it->path().extension() != ".lsf") continue;
    const std::uint64_t size = it->file_size(e2);
    if (e2) continue;
    entries.push_back({it->path(), used, size});
    total += size;
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& e : entries) {
    if (total <= settings.max_bytes) break;
    remove_quietly(e.path);
    total -= e.size;
  }
}

}  // namespace

CacheSettings cache_settings_from_environment() {
  CacheSettings s;
  if (env_true("LIGHTSHOP_CACHE_DISABLE")) return s;
  if (const char* dir = std::getenv("LIGHTSHOP_CACHE_DIR"); dir && *dir) {
    s.dir = dir;
  } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    s.dir = fs::path(xdg) / "lightshop";
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    s.dir = fs::path(home) / ".cache" / "lightshop";
  }
  if (const char* max = std::getenv("LIGHTSHOP_CACHE_MAX_SIZE"); max && *max) {
    if (std::optional<std::uint64_t> bytes = parse_size(max)) s.max_bytes = *bytes;
  }
  if (s.max_bytes == 0) s.dir.clear();
  return s;
}

std::optional<std::string> import_cache_key(const std::string& format, const fs::path& src, bool& settled) {
  settled = true;
  std::error_code ec;
  fs::path absolute = fs::absolute(src, ec);
  if (ec) return std::nullopt;
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::system_clock::now().time_since_epoch())
                                  .count();
  std::string key = "lightshop import cache " + std::to_string(kImporterVersion) + "\nformat\t" + format +
                    "\nsource\t" + absolute.lexically_normal().string() + "\n";
  fs::file_status st = fs::status(absolute, ec);
  if (ec) return std::nullopt;
  if (fs::is_regular_file(st)) {
    if (!describe(absolute, key, settled, now_ns)) return std::nullopt;
    return key;
  }
  if (!fs::is_directory(st)) return std::nullopt;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(absolute, ec), end; it != end; it.increment(ec)) {
    if (ec) return std::nullopt;
    std::error_code e2;
    if (it->is_regular_file(e2)) files.push_back(it->path());
  }
  if (ec) return std::nullopt;
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files)
    if (!describe(f, key, settled, now_ns)) return std::nullopt;
  return key;
}

fs::path cache_entry_path(const CacheSettings& settings, const std::string& key) {
  return settings.dir / (hash_hex(key) + ".lsf");
}

std::optional<LightField> cache_lookup(const CacheSettings& settings, const std::string& key) {
  if (settings.dir.empty()) return std::nullopt;
  const fs::path entry = cache_entry_path(settings, key);
  std::error_code ec;
  if (!fs::is_regular_file(entry, ec)) return std::nullopt;
  try {
    LsfInfo info = read_lsf_info(entry);
    auto note = info.manifest.source.find(kKeyNote);
    if (note == info.manifest.source.end() || note->second != key) {
      remove_quietly(entry);  // another key with the same hash, or not an entry of ours
      return std::nullopt;
    }
    LightField lf = load_lsf(entry);
    // Recently used: eviction goes by modification time.
    fs::last_write_time(entry, fs::file_time_type::clock::now(), ec);
    return lf;
  } catch (const Error&) {
    remove_quietly(entry);  // truncated or damaged: imported again and replaced
    return std::nullopt;
  }
}

void cache_store(const CacheSettings& settings, const std::string& key, const LightField& lf) {
  if (settings.dir.empty()) return;
  // Entries past the cache's size, or whose key would not fit an .lsf's metadata, are not kept.
  if (lf.payload().size() > settings.max_bytes || key.size() > kMaxKeyBytes) return;
  std::error_code ec;
  fs::create_directories(settings.dir, ec);
  if (ec) return;
  Manifest extra;
  extra.source[kKeyNote] = key;
  try {
    save_lsf(lf, cache_entry_path(settings, key), lf.encoding(), extra);
  } catch (const Error&) {
    return;
  }
  evict(settings);
}

}  // namespace lightshop::lightfield
