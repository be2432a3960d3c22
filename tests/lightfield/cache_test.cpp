// The import cache (lightfield/cache.h): a folder imported through load() is kept as a packed
// .lsf, used while the folder's files are unchanged, imported again when one changes, and a
// damaged entry is replaced. Each test points LIGHTSHOP_CACHE_DIR at its own scratch folder.
#include "lightshop/lightfield/cache.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/synth.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;
namespace fs = std::filesystem;

namespace {

// The environment's cache settings for the test, restored afterwards.
class CacheEnvironment {
 public:
  explicit CacheEnvironment(const fs::path& dir, const char* max_size = nullptr) {
    save("LIGHTSHOP_CACHE_DIR", dir.c_str());
    save("LIGHTSHOP_CACHE_DISABLE", nullptr);
    save("LIGHTSHOP_CACHE_MAX_SIZE", max_size);
  }
  ~CacheEnvironment() {
    for (auto& [name, value] : saved_) {
      if (value)
        setenv(name.c_str(), value->c_str(), 1);
      else
        unsetenv(name.c_str());
    }
  }
  void set(const char* name, const char* value) { value ? setenv(name, value, 1) : unsetenv(name); }

 private:
  void save(const char* name, const char* value) {
    const char* old = std::getenv(name);
    saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
    set(name, value);
  }
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// Sets a file's modification time `seconds` in the past: the cache stores only sources that have
// settled (kCacheSettleSeconds).
void age(const fs::path& file, int seconds) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

// A 2x2 HCI folder (input_Cam000.png … input_Cam003.png) of a synthetic scene, aged.
fs::path make_hci_folder(const fs::path& dir, const std::string& scene) {
  lf::SynthOptions o;
  o.cols = o.rows = 2;
  o.width = o.height = 24;
  o.samples = 1;
  lf::save_folder(lf::synthesize(scene, o), dir / "views");
  fs::path hci = dir / (scene + "-hci");
  fs::create_directories(hci);
  for (int cam = 0; cam < 4; ++cam) {
    char from[32], to[32];
    std::snprintf(from, sizeof from, "view_%02d_%02d.png", cam / 2, cam % 2);
    std::snprintf(to, sizeof to, "input_Cam%03d.png", cam);
    fs::copy_file(dir / "views" / from, hci / to);
    age(hci / to, 60);
  }
  fs::remove_all(dir / "views");
  return hci;
}

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".lsf") out.push_back(it->path());
  return out;
}

bool same_pixels(const lf::LightField& a, const lf::LightField& b) {
  return a.payload().size() == b.payload().size() &&
         std::memcmp(a.payload().data(), b.payload().data(), a.payload().size()) == 0;
}

lf::LightField load_hci(const fs::path& folder) {
  lf::LoadOptions o;
  o.format = "hci";
  return lf::load(folder, o);
}

}  // namespace

TEST(ImportCache, SecondLoadMapsTheEntryAndMatchesTheImport) {
  lftest::TempDir tmp;
  CacheEnvironment env(tmp / "cache");
  fs::path src = make_hci_folder(tmp.path(), "refocus");
  lf::LightField direct = lf::import_hci(src).lightfield;
  lf::LightField first = load_hci(src);
  ASSERT_EQ(entries(tmp / "cache").size(), 1u);
  lf::LightField second = load_hci(src);
  EXPECT_TRUE(same_pixels(direct, first));
  EXPECT_TRUE(same_pixels(direct, second));
  EXPECT_EQ(second.encoding(), direct.encoding());
  EXPECT_EQ(second.cols(), 2);
  EXPECT_EQ(second.width(), 24);
  const lf::TwoPlane& a = direct.geometry().two_plane;
  const lf::TwoPlane& b = second.geometry().two_plane;
  EXPECT_DOUBLE_EQ(a.uv_min.x, b.uv_min.x);
  EXPECT_DOUBLE_EQ(a.st_max.y, b.st_max.y);
  EXPECT_DOUBLE_EQ(a.st_z, b.st_z);

  // The second load read the entry, not the PNG files: a view damaged in place, keeping its size
  // and time, is not seen (without the cache the load would fail on the PNG's checksum).
  const fs::path view = src / "input_Cam001.png";
  struct stat before {};
  ASSERT_EQ(::stat(view.c_str(), &before), 0);
  std::string bytes;
  {
    std::ifstream in(view, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x55);
  lftest::write_file(view, bytes);
  timespec times[2] = {before.st_atim, before.st_mtim};
  ASSERT_EQ(::utimensat(AT_FDCWD, view.c_str(), times, 0), 0);
  EXPECT_TRUE(same_pixels(direct, load_hci(src)));
  EXPECT_THROW(lf::import_hci(src), lf::Error);
}

TEST(ImportCache, AChangedFileIsImportedAgain) {
  lftest::TempDir tmp;
  CacheEnvironment env(tmp / "cache");
  fs::path src = make_hci_folder(tmp.path(), "refocus");
  lf::LightField first = load_hci(src);
  fs::path replacement = make_hci_folder(tmp / "other", "statue");
  fs::copy_file(replacement / "input_Cam002.png", src / "input_Cam002.png",
                fs::copy_options::overwrite_existing);
  age(src / "input_Cam002.png", 30);
  lf::LightField direct = lf::import_hci(src).lightfield;
  ASSERT_FALSE(same_pixels(first, direct));
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
  EXPECT_EQ(entries(tmp / "cache").size(), 2u);  // one per version of the folder
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
}

TEST(ImportCache, ATruncatedOrForeignEntryIsReplaced) {
  lftest::TempDir tmp;
  CacheEnvironment env(tmp / "cache");
  fs::path src = make_hci_folder(tmp.path(), "refocus");
  lf::LightField direct = lf::import_hci(src).lightfield;
  load_hci(src);
  std::vector<fs::path> e = entries(tmp / "cache");
  ASSERT_EQ(e.size(), 1u);
  const auto full = fs::file_size(e[0]);
  fs::resize_file(e[0], full / 2);
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
  EXPECT_EQ(fs::file_size(e[0]), full);  // written again
  lftest::write_file(e[0], "not a light field");
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
  EXPECT_EQ(fs::file_size(e[0]), full);
  // A valid .lsf of another import under this entry's name (a hash collision) is not used.
  fs::path other = make_hci_folder(tmp / "other", "statue");
  lf::save(lf::import_hci(other).lightfield, e[0]);
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
  EXPECT_TRUE(same_pixels(load_hci(src), direct));
}

TEST(ImportCache, DisabledOrUnsettledSourcesWriteNothing) {
  lftest::TempDir tmp;
  CacheEnvironment env(tmp / "cache");
  fs::path src = make_hci_folder(tmp.path(), "refocus");
  env.set("LIGHTSHOP_CACHE_DISABLE", "true");
  load_hci(src);
  EXPECT_FALSE(fs::exists(tmp / "cache"));
  env.set("LIGHTSHOP_CACHE_DISABLE", nullptr);
  lf::LoadOptions off;
  off.format = "hci";
  off.cache = false;
  lf::load(src, off);
  EXPECT_FALSE(fs::exists(tmp / "cache"));
  // A file written just now may be written again within the file system's time resolution.
  fs::last_write_time(src / "input_Cam000.png", fs::file_time_type::clock::now());
  load_hci(src);
  EXPECT_TRUE(entries(tmp / "cache").empty());
}

TEST(ImportCache, StaysWithinItsSizeDroppingTheLeastRecentlyUsed) {
  lftest::TempDir tmp;
  fs::path a = make_hci_folder(tmp / "a", "refocus");
  fs::path b = make_hci_folder(tmp / "b", "statue");
  fs::path c = make_hci_folder(tmp / "c", "flower");
  // Room for two entries of 2x2 views of 24x24 RGBA8 (9 KiB of texels and a 4 KiB header each).
  CacheEnvironment env(tmp / "cache", "30K");
  load_hci(a);
  load_hci(b);
  ASSERT_EQ(entries(tmp / "cache").size(), 2u);
  // a is used again, so b is the least recently used when c arrives.
  for (const fs::path& e : entries(tmp / "cache")) age(e, 100);
  load_hci(a);
  load_hci(c);
  std::vector<fs::path> left = entries(tmp / "cache");
  ASSERT_EQ(left.size(), 2u);
  lf::CacheSettings settings = lf::cache_settings_from_environment();
  bool settled = false;
  auto key_of = [&](const fs::path& src) { return *lf::import_cache_key("hci", src, settled); };
  EXPECT_TRUE(fs::exists(lf::cache_entry_path(settings, key_of(a))));
  EXPECT_FALSE(fs::exists(lf::cache_entry_path(settings, key_of(b))));
  EXPECT_TRUE(fs::exists(lf::cache_entry_path(settings, key_of(c))));
}

TEST(ImportCache, SettingsFromTheEnvironment) {
  lftest::TempDir tmp;
  CacheEnvironment env(tmp / "x");
  EXPECT_EQ(lf::cache_settings_from_environment().dir, tmp / "x");
  EXPECT_EQ(lf::cache_settings_from_environment().max_bytes, lf::kDefaultCacheBytes);
  env.set("LIGHTSHOP_CACHE_MAX_SIZE", "2G");
  EXPECT_EQ(lf::cache_settings_from_environment().max_bytes, std::uint64_t{2} << 30);
  env.set("LIGHTSHOP_CACHE_MAX_SIZE", "12 parsecs");  // not a size: the default
  EXPECT_EQ(lf::cache_settings_from_environment().max_bytes, lf::kDefaultCacheBytes);
  env.set("LIGHTSHOP_CACHE_DIR", nullptr);
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  std::optional<std::string> old_xdg = xdg ? std::optional<std::string>(xdg) : std::nullopt;
  setenv("XDG_CACHE_HOME", (tmp / "xdg").c_str(), 1);
  EXPECT_EQ(lf::cache_settings_from_environment().dir, tmp / "xdg" / "lightshop");
  if (old_xdg)
    setenv("XDG_CACHE_HOME", old_xdg->c_str(), 1);
  else
    unsetenv("XDG_CACHE_HOME");
  env.set("LIGHTSHOP_CACHE_DISABLE", "1");
  EXPECT_TRUE(lf::cache_settings_from_environment().dir.empty());
}
