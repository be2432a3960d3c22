// Hostile light-field input, as a new user could make it by accident or on purpose: deep TOML,
// files that are not regular files, names that leave the folder or hide a NUL, degenerate
// geometry, and images that lie about their size. Each ends in a clean error naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <vector>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/manifest.h"
#include "test_util.h"

namespace fs = std::filesystem;
namespace lf = lightshop::lightfield;
using lftest::quote;

namespace {

// Every run here may meet a FIFO or a device: bounded, so that a regression fails instead of hanging.
lftest::RunResult lsfield(const std::string& args) {
  return lftest::lsfield(args, 60);
}

const std::string kManifest =
    "parameterization = \"two-plane\"\nviews = [2, 2]\nimages = \"v_{row}_{col}.png\"\n";

std::string manifest_error(const std::string& text) {
  try {
    lf::parse_manifest(text, "m.toml", true);
  } catch (const lf::Error& e) {
    return e.what();
  }
  return "accepted";
}

void expect_contains(const std::string& haystack, const std::string& needle) {
  EXPECT_NE(haystack.find(needle), std::string::npos) << "missing `" << needle << "` in:\n" << haystack;
}

fs::path make_folder(const lftest::TempDir& tmp, const std::string& name) {
  auto r = lsfield("synth toy --views 3x2 --size 12x10 --samples 1 -o " + quote((tmp / name).string()));
  EXPECT_EQ(r.rc, 0) << r.output;
  return tmp / name;
}

// A 69-byte PNG whose header claims 8192x8192 RGBA pixels (valid chunks and CRCs).
std::string lying_png() {
  static const unsigned char bytes[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00, 0x20, 0x00, 0x08, 0x06, 0x00, 0x00,
      0x00, 0x72, 0xaa, 0xca, 0x59, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0xa0, 0x0c, 0x00, 0x00, 0x00, 0x40, 0x00, 0x01, 0xb7, 0x34, 0x7c,
      0xef, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return std::string(reinterpret_cast<const char*>(bytes), sizeof bytes);
}

}  // namespace

TEST(Hostile, DeeplyDottedManifestKeysAreALimit) {
  std::string key = "a";
  for (int i = 0; i < 100000; ++i) key += ".a";
  std::string e = manifest_error(key + " = 1\n");
  expect_contains(e, "m.toml:1:128: error[LF502]");
  expect_contains(e, "the limit is 64");
  lftest::TempDir tmp;
  fs::create_directories(tmp / "deep");
  lftest::write_file(tmp / "deep" / "lightfield.toml", "[" + key + "]\n");
  auto r = lsfield("info " + quote((tmp / "deep").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  expect_contains(r.output, "lightfield.toml:1:129: error[LF502]");
}

TEST(Hostile, DegenerateUvSpanIsRefused) {
  std::string e = manifest_error(kManifest + "uv_min = [0, 0]\nuv_max = [0, 0]\n");
  expect_contains(e, "error[LF104]");
  expect_contains(e, "`uv_max` must exceed `uv_min`");
  e = manifest_error(kManifest + "uv_min = [0, 0]\nuv_max = [1, 0]\n");
  expect_contains(e, "`uv_max` must exceed `uv_min`");
  // One view along an axis may sit at a point.
  EXPECT_EQ(manifest_error("parameterization = \"two-plane\"\nviews = [2, 1]\nimages = \"v_{col}.png\"\n"
                           "uv_min = [0, 0]\nuv_max = [1, 0]\n"),
            "accepted");
}

TEST(Hostile, ImagePatternsStayInTheFolder) {
  auto with_images = [](const std::string& pattern) {
    return manifest_error("parameterization = \"two-plane\"\nviews = [2, 2]\nimages = \"" + pattern + "\"\n");
  };
  expect_contains(with_images("/etc/v_{row}_{col}.png"), "not absolute");
  expect_contains(with_images("../v_{row}_{col}.png"), "no `..`");
  expect_contains(with_images("sub/../../v_{row}_{col}.png"), "no `..`");
  expect_contains(with_images("v_{row}_{col}\\u0000.png"), "NUL");
  EXPECT_EQ(with_images("sub/v_{row}_{col}..png"), "accepted");
  EXPECT_EQ(with_images("..v/v_{row}_{col}.png"), "accepted");
}

TEST(Hostile, ManifestsThatAreNotRegularFilesAreRefused) {
  lftest::TempDir tmp;
  for (const char* target : {"/dev/zero", "/dev/urandom"}) {
    fs::remove_all(tmp / "dev");
    fs::create_directories(tmp / "dev");
    fs::create_symlink(target, tmp / "dev" / "lightfield.toml");
    for (const char* cmd : {"info ", "pack "}) {
      auto r = lsfield(cmd + quote((tmp / "dev").string()) +
                       (std::string(cmd) == "pack " ? " -o " + quote((tmp / "o.lsf").string()) : ""));
      EXPECT_EQ(r.rc, 2) << r.output;
      expect_contains(r.output, "cannot read the manifest: is a device, not a regular file");
    }
  }
  fs::create_directories(tmp / "fifo");
  ASSERT_EQ(::mkfifo((tmp / "fifo" / "lightfield.toml").c_str(), 0600), 0);
  auto r = lsfield("info " + quote((tmp / "fifo").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "is a FIFO, not a regular file");
  fs::create_directories(tmp / "loop");
  fs::create_symlink(tmp / "loop" / "lightfield.toml", tmp / "loop" / "lightfield.toml");
  r = lsfield("info " + quote((tmp / "loop").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "symlink loop");
  // A FIFO as the light field itself, and as a .lsf.
  ASSERT_EQ(::mkfifo((tmp / "lf.lsf").c_str(), 0600), 0);
  r = lsfield("info " + quote((tmp / "lf.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  r = lsfield("pack " + quote((tmp / "lf.lsf").string()) + " -o " + quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_FALSE(fs::exists(tmp / "o.lsf"));
}

TEST(Hostile, ViewsThatAreNotRegularFiles) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::remove(f / "view_00_01.png");
  ASSERT_EQ(::mkfifo((f / "view_00_01.png").c_str(), 0600), 0);
  fs::remove(f / "view_01_00.png");
  fs::create_directories(f / "view_01_00.png");
  fs::remove(f / "view_01_02.png");
  fs::create_symlink("/dev/zero", f / "view_01_02.png");
  auto r = lsfield("pack " + quote(f.string()) + " -o " + quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "view (col 1, row 0) is a FIFO, not a regular file");
  EXPECT_FALSE(fs::exists(tmp / "o.lsf"));
  // `info` checks every view, reports each problem, and fails.
  r = lsfield("info " + quote(f.string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output,
                  (f / "view_00_01.png").string() + ": error[LF501]: is a FIFO, not a regular file");
  expect_contains(r.output, (f / "view_01_00.png").string() + ": error[LF501]: is a folder, not a file");
  expect_contains(r.output,
                  (f / "view_01_02.png").string() + ": error[LF501]: is a device, not a regular file");
  expect_contains(r.output, "3 views are missing or bad");
  expect_contains(r.output, "views: [3,2]");
}

TEST(Hostile, InfoChecksEveryView) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  EXPECT_EQ(lsfield("info " + quote(f.string())).rc, 0);
  fs::remove(f / "view_01_02.png");
  auto r = lsfield("info --json " + quote(f.string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, (f / "view_01_02.png").string() + ": error[LF201]");
  lftest::write_file(f / "view_01_02.png", "not an image");
  r = lsfield("info " + quote(f.string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  expect_contains(r.output, (f / "view_01_02.png").string() + ": error[LF202]");
  fs::copy_file(tmp / "f" / "view_00_00.png", f / "view_01_02.png", fs::copy_options::overwrite_existing);
  EXPECT_EQ(lsfield("synth toy --views 1x1 --size 8x8 --samples 1 -o " + quote((tmp / "small").string())).rc,
            0);
  fs::copy_file(tmp / "small" / "view_00_00.png", f / "view_00_01.png", fs::copy_options::overwrite_existing);
  r = lsfield("info " + quote(f.string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  expect_contains(r.output, "view (col 1, row 0) is 8x8, the first view 12x10");
}

// One view-count limit for info and pack (view_count_problem): a ray table of 40 000 views is
// 80 000 layers, past the 65 536 a light field holds. `info` refuses it at its manifest, with the
// code and words pack refuses it with, before looking at any of its 80 000 files.
TEST(Hostile, InfoAndPackRefuseTooManyViewsByOneLimit) {
  lftest::TempDir tmp;
  fs::create_directories(tmp / "rt");
  lftest::write_file(tmp / "rt" / "lightfield.toml",
                     "parameterization = \"two-plane\"\ncontent = \"ray-table\"\nviews = [200, 200]\n"
                     "images = \"{index}_{layer}.exr\"\n");
  const std::string error = (tmp / "rt" / "lightfield.toml").string() +
                            ":3:9: error[LF104]: `views` 200x200: 40000 views of a ray table (2 layers each, "
                            "80000 in all) exceed the limit of 65536 layers";
  auto info = lsfield("info " + quote((tmp / "rt").string()));
  EXPECT_EQ(info.rc, 1) << info.output;
  expect_contains(info.output, error);
  EXPECT_EQ(info.output.find("LF201"), std::string::npos) << "info looked at the views";
  auto pack = lsfield("pack " + quote((tmp / "rt").string()) + " -o " + quote((tmp / "rt.lsf").string()));
  EXPECT_EQ(pack.rc, 1) << pack.output;
  expect_contains(pack.output, error);
  EXPECT_FALSE(fs::exists(tmp / "rt.lsf"));
}

TEST(Hostile, ImagesClaimingHugeSizesAreRefusedBeforeAllocation) {
  lftest::TempDir tmp;
  fs::create_directories(tmp / "liar");
  lftest::write_file(tmp / "liar" / "lightfield.toml", kManifest);
  for (const char* name : {"v_0_0.png", "v_0_1.png", "v_1_0.png", "v_1_1.png"})
    lftest::write_file(tmp / "liar" / name, lying_png());
  auto r = lsfield("pack " + quote((tmp / "liar").string()) + " -o " + quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  expect_contains(r.output, "v_0_0.png: error[LF202]: claims 8192x8192 pixels but has only 69 bytes");
  r = lsfield("info " + quote((tmp / "liar").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_THROW(lf::read_image_header(tmp / "liar" / "v_1_1.png"), lf::Error);
}

TEST(Hostile, PackRefusesToOverwriteItsInput) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  ASSERT_EQ(lsfield("pack " + quote(f.string()) + " -o " + quote((tmp / "a.lsf").string())).rc, 0);
  std::string before = lftest::read_file(tmp / "a.lsf");
  auto r = lsfield("pack " + quote((tmp / "a.lsf").string()) + " -o " + quote((tmp / "a.lsf").string()) +
                   " --encoding bc1");
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "is the input");
  EXPECT_EQ(lftest::read_file(tmp / "a.lsf"), before);
  fs::create_symlink(tmp / "a.lsf", tmp / "link.lsf");
  r = lsfield("pack " + quote((tmp / "a.lsf").string()) + " -o " + quote((tmp / "link.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  r = lsfield("import grid " + quote((tmp / "a.lsf").string()) + " --grid 1x1 -o " +
              quote((tmp / "a.lsf").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
}

TEST(Hostile, OutputsThatAreNotRegularFilesAreRefusedInWords) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::create_directory(tmp / "folder.lsf");
  ASSERT_EQ(::mkfifo((tmp / "fifo.lsf").c_str(), 0600), 0);
  for (const char* name : {"folder.lsf", "fifo.lsf"}) {
    auto r = lsfield("pack " + quote(f.string()) + " -o " + quote((tmp / name).string()));
    EXPECT_EQ(r.rc, 2) << r.output;
    expect_contains(r.output, name + std::string(": error[LF501]: is a"));
    expect_contains(r.output, "an output can only replace a regular file");
  }
  EXPECT_TRUE(fs::is_empty(tmp / "folder.lsf"));
}

// An HCI folder's parameters.cfg (or the file --parameters names) is read like every other input:
// a regular file only, and bounded. A FIFO would hang `info` and `import`, /dev/zero grow without
// end, and a folder would read as a file with no keys ("missing key").
TEST(Hostile, HciParametersThatAreNotRegularFilesAreRefused) {
  lftest::TempDir tmp;
  fs::path views = make_folder(tmp, "views");
  fs::path hci = tmp / "hci";
  fs::create_directory(hci);
  std::vector<fs::path> pngs;
  for (const fs::directory_entry& e : fs::directory_iterator(views))
    if (e.path().extension() == ".png") pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  int camera = 0;
  for (const fs::path& view : pngs) {
    char name[32];
    std::snprintf(name, sizeof name, "input_Cam%03d.png", camera++);
    fs::copy_file(view, hci / name);
  }
  ASSERT_GT(camera, 0);
  const fs::path cfg = hci / "parameters.cfg";
  ASSERT_EQ(::mkfifo(cfg.c_str(), 0600), 0);
  for (const std::string& command :
       {"info " + quote(hci.string()),
        "import hci " + quote(hci.string()) + " -o " + quote((tmp / "out").string())}) {
    auto r = lsfield(command);
    EXPECT_EQ(r.rc, 2) << command << "\n" << r.output;
    expect_contains(r.output, "parameters.cfg: error[LF501]: is a FIFO, not a regular file");
  }
  fs::remove(cfg);
  fs::create_symlink("/dev/zero", cfg);
  auto r = lsfield("import hci " + quote(hci.string()) + " -o " + quote((tmp / "out").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "parameters.cfg: error[LF501]: is a device, not a regular file");
  fs::remove(cfg);
  fs::create_directory(tmp / "settings");
  r = lsfield("import hci " + quote(hci.string()) + " --parameters " + quote((tmp / "settings").string()) +
              " -o " + quote((tmp / "out").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "settings: error[LF501]: is a folder, not a file");
  EXPECT_FALSE(fs::exists(tmp / "out"));
}
