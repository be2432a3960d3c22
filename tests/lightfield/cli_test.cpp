// lsfield as a process: exit codes, messages that name the file, no partial outputs,
// deterministic outputs, and the real datasets end to end.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "lightshop/lightfield/io.h"
#include "test_util.h"

namespace fs = std::filesystem;
using lftest::lsfield;
using lftest::quote;

namespace {
// A small synthetic folder light field to break in various ways.
fs::path make_folder(const lftest::TempDir& tmp, const std::string& name, const std::string& size = "12x10") {
  auto r =
      lsfield("synth toy --views 3x2 --size " + size + " --samples 1 -o " + quote((tmp / name).string()));
  EXPECT_EQ(r.rc, 0) << r.output;
  return tmp / name;
}

void expect_contains(const std::string& haystack, const std::string& needle) {
  EXPECT_NE(haystack.find(needle), std::string::npos) << "missing `" << needle << "` in:\n" << haystack;
}

// `lsfield pack FOLDER -o out.lsf` in `tmp` is refused with exit status `rc`, saying `says`, and
// leaves nothing behind: no out.lsf, no temporary file.
lftest::RunResult expect_pack_refused(const lftest::TempDir& tmp, const fs::path& folder, int rc,
                                      const std::string& says) {
  auto r = lsfield("pack " + quote(folder.string()) + " -o " + quote((tmp / "out.lsf").string()));
  EXPECT_EQ(r.rc, rc) << r.output;
  expect_contains(r.output, says);
  EXPECT_FALSE(fs::exists(tmp / "out.lsf"));
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
  return r;
}
}  // namespace

TEST(Cli, HelpVersionAndUsageErrors) {
  auto r = lsfield("--help");
  EXPECT_EQ(r.rc, 0);
  expect_contains(r.output, "import");
  r = lsfield("--version");
  EXPECT_EQ(r.rc, 0);
  expect_contains(r.output, "lsfield 0.1.0");
  EXPECT_EQ(lsfield("--bogus").rc, 2);
  EXPECT_EQ(lsfield("info").rc, 2);
  EXPECT_EQ(lsfield("frobnicate x").rc, 2);
  EXPECT_EQ(lsfield("import tiff a -o b").rc, 2);
  EXPECT_EQ(lsfield("synth toy -o x --views 3by3").rc, 2);
  EXPECT_EQ(lsfield("synth nosuchscene -o x").rc, 2);
  EXPECT_EQ(lsfield("pack a -o b.png").rc, 2);
  r = lsfield("synth --list");
  EXPECT_EQ(r.rc, 0);
  for (const char* s : {"statue", "flower", "highlight", "toy", "refocus", "plane"})
    expect_contains(r.output, s);
}

TEST(Cli, SynthAndWarpAreDeterministic) {
  lftest::TempDir tmp;
  for (const char* n : {"a", "b"}) {
    EXPECT_EQ(
        lsfield("synth toy --views 3x2 --size 16x12 -o " + quote((tmp / (std::string(n) + ".lsf")).string()))
            .rc,
        0);
    EXPECT_EQ(lsfield("synth refocus --views 2x2 --size 8x8 -o " + quote((tmp / n).string())).rc, 0);
    EXPECT_EQ(lsfield("warp sphere --ior 1.4 --radius 0.5 --center 0,0,-1 --views 2x2 --size 8x8 -o " +
                      quote((tmp / (std::string("w") + n + ".lsf")).string()))
                  .rc,
              0);
  }
  EXPECT_EQ(lftest::read_file(tmp / "a.lsf"), lftest::read_file(tmp / "b.lsf"));
  EXPECT_EQ(lftest::read_file(tmp / "wa.lsf"), lftest::read_file(tmp / "wb.lsf"));
  for (auto& e : fs::directory_iterator(tmp / "a"))
    EXPECT_EQ(lftest::read_file(e.path()), lftest::read_file(tmp / "b" / e.path().filename())) << e.path();
  auto r = lsfield("info --json " + quote((tmp / "wa.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["content"], "ray-table");
  EXPECT_EQ(j["encoding"], "rgba16f");
  EXPECT_EQ(j["st_z"], -1.0);
  EXPECT_EQ(j["uv_z"], 1.0);
}

TEST(Cli, InfoJsonHasTheContractKeys) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  for (const fs::path& p : {f, tmp / "f.lsf"}) {
    if (p.extension() == ".lsf") {
      ASSERT_EQ(lsfield("pack " + quote(f.string()) + " -o " + quote(p.string())).rc, 0);
    }
    auto r = lsfield("info --json " + quote(p.string()));
    ASSERT_EQ(r.rc, 0) << r.output;
    auto j = nlohmann::json::parse(r.output);
    for (const char* k : {"parameterization", "views", "image_size", "uv_min", "uv_max", "uv_z", "st_min",
                          "st_max", "st_z", "encoding", "bytes"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["views"], nlohmann::json::array({3, 2}));
    EXPECT_EQ(j["image_size"], nlohmann::json::array({12, 10}));
    EXPECT_EQ(j["encoding"], "rgba8");
    EXPECT_EQ(j["bytes"], 3 * 2 * 12 * 10 * 4);
  }
  auto r = lsfield("info " + quote((tmp / "f.lsf").string()));
  EXPECT_EQ(r.rc, 0);
  expect_contains(r.output, "parameterization: two-plane");
}

TEST(Cli, MissingViewFile) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::remove(f / "view_01_02.png");
  auto r = expect_pack_refused(tmp, f, 2, (f / "view_01_02.png").string() + ": error[LF201]");
  expect_contains(r.output, "col 2, row 1");
}

TEST(Cli, CorruptImage) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  lftest::write_file(f / "view_00_01.png", "\x89PNG\r\n\x1a\n this is not really a png");
  expect_pack_refused(tmp, f, 1, (f / "view_00_01.png").string() + ": error[LF202]");
  // A truncated image: the header is fine, the data stops.
  std::string png = lftest::read_file(f / "view_01_01.png");
  lftest::write_file(f / "view_00_01.png", png.substr(0, png.size() / 2));
  expect_pack_refused(tmp, f, 1, (f / "view_00_01.png").string() + ": error[LF202]");
}

TEST(Cli, ViewsOfDifferentSizes) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::path g = make_folder(tmp, "g", "13x10");
  fs::copy_file(g / "view_01_00.png", f / "view_01_00.png", fs::copy_options::overwrite_existing);
  auto r = lsfield("import grid " + quote(f.string()) +
                   " --grid 3x2 --pattern 'view_{row:02}_{col:02}.png' -o " + quote((tmp / "out").string()));
  EXPECT_EQ(r.rc, 1);
  expect_contains(r.output, (f / "view_01_00.png").string() +
                                ": error[LF203]: view (col 0, row 1) is 13x10, expected 12x10");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Cli, ManifestWithZeroOrAbsurdViewCounts) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  std::string text = lftest::read_file(f / "lightfield.toml");
  auto with_views = [&](const std::string& v) {
    std::string t = text;
    auto pos = t.find("views = [3, 2]");
    t.replace(pos, 14, "views = " + v);
    lftest::write_file(f / "lightfield.toml", t);
    return lsfield("pack " + quote(f.string()) + " -o " + quote((tmp / "out.lsf").string()));
  };
  auto r = with_views("[0, 2]");
  EXPECT_EQ(r.rc, 1);
  expect_contains(r.output, (f / "lightfield.toml").string() + ":3:10: error[LF104]: `views` columns = 0");
  r = with_views("[1024, 1024]");
  EXPECT_EQ(r.rc, 1);
  expect_contains(r.output, "error[LF104]: `views` 1024x1024: 1048576 views exceed the limit of 65536");
  // Within the limits but naming files that are not there: fails on the first missing one,
  // quickly and without allocating 1000 x 60 views.
  auto t0 = std::chrono::steady_clock::now();
  r = with_views("[1000, 60]");
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, (f / "view_00_03.png").string() + ": error[LF201]");
  std::printf("absurd manifest rejected in %.3f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  r = with_views("[3, 2]\nviews = [3, 2]");
  EXPECT_EQ(r.rc, 1);
  expect_contains(r.output, "error[LF101]");
  EXPECT_FALSE(fs::exists(tmp / "out.lsf"));
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Cli, TruncatedAndJunkLsf) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::path lsf = tmp / "f.lsf";
  ASSERT_EQ(lsfield("pack " + quote(f.string()) + " -o " + quote(lsf.string())).rc, 0);
  std::string bytes = lftest::read_file(lsf);
  lftest::write_file(tmp / "cut.lsf", bytes.substr(0, bytes.size() - 1));
  lftest::write_file(tmp / "junk.lsf", "PK\x03\x04 definitely a zip file");
  for (const char* name : {"cut.lsf", "junk.lsf"}) {
    fs::path p = tmp / name;
    for (const std::string& cmd :
         {"info " + quote(p.string()), "pack " + quote(p.string()) + " -o " + quote((tmp / "o.lsf").string()),
          "export quilt " + quote(p.string()) + " -o " + quote((tmp / "q.png").string())}) {
      auto r = lsfield(cmd);
      EXPECT_EQ(r.rc, 1) << cmd << "\n" << r.output;
      expect_contains(r.output, p.string() + ": error[LF30");
    }
  }
  EXPECT_FALSE(fs::exists(tmp / "o.lsf"));
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Cli, UnreadableOrWrongFolders) {
  lftest::TempDir tmp;
  auto r = lsfield("info " + quote((tmp / "nothing").string()));
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, (tmp / "nothing").string() + ": error[LF501]");
  fs::create_directories(tmp / "plain");
  r = lsfield("pack " + quote((tmp / "plain").string()) + " -o " + quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, "no lightfield.toml here");
  r = lsfield("import stanford " + quote((tmp / "plain").string()) + " -o " +
              quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 1);
  expect_contains(r.output, (tmp / "plain").string() + ": error[LF401]");
  r = lsfield("import stanford " + quote((tmp / "nothing").string()) + " -o " +
              quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2);
  if (::geteuid() != 0) {  // permissions do not stop root
    fs::path f = make_folder(tmp, "locked");
    fs::permissions(f, fs::perms::none);
    r = lsfield("import grid " + quote(f.string()) + " --grid 3x2 -o " + quote((tmp / "o.lsf").string()));
    EXPECT_EQ(r.rc, 2) << r.output;
    expect_contains(r.output, f.string());
    fs::permissions(f, fs::perms::owner_all);
  }
  // Output into a folder that does not exist: an I/O error, nothing left behind.
  fs::path f = make_folder(tmp, "f");
  r = lsfield("pack " + quote(f.string()) + " -o " + quote((tmp / "no" / "such" / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, "o.lsf");
  // An existing folder that is not a light field is never replaced.
  fs::create_directories(tmp / "precious");
  lftest::write_file(tmp / "precious" / "notes.txt", "keep me");
  r = lsfield("synth plane --views 2x2 --size 4x4 -o " + quote((tmp / "precious").string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(lftest::read_file(tmp / "precious" / "notes.txt"), "keep me");
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Cli, StanfordNamesWithAHole) {
  lftest::TempDir tmp;
  fs::path f = make_folder(tmp, "f");
  fs::create_directories(tmp / "s");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      if (r == 1 && c == 1) continue;
      char name[64];
      std::snprintf(name, sizeof name, "out_%02d_%02d_%.3f_%.3f.png", r, c, -10.0 * r, 100 - 10.0 * c);
      char src[32];
      std::snprintf(src, sizeof src, "view_%02d_%02d.png", r, c);
      fs::copy_file(f / src, tmp / "s" / name);
    }
  auto r =
      lsfield("import stanford " + quote((tmp / "s").string()) + " -o " + quote((tmp / "o.lsf").string()));
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, "out_01_01_*: error[LF201]: view (row 1, column 1) is missing from the 3x2 grid");
  EXPECT_FALSE(fs::exists(tmp / "o.lsf"));
}

TEST(Cli, QuiltNeedsALayout) {
  LF_REQUIRE_DATASET(dir, "lookingglass-quilt-4x8");
  lftest::TempDir tmp;
  auto r = lsfield("import quilt " + quote((dir / "example01.png").string()) + " -o " +
                   quote((tmp / "q.lsf").string()));
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, "example01.png: error[LF503]: the quilt layout is unknown");
  r = lsfield("import quilt " + quote((dir / "example01.png").string()) + " --grid 4x8 -o " +
              quote((tmp / "q.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lsfield("export quilt " + quote((tmp / "q.lsf").string()) + " -o " + quote((tmp / "out.png").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  expect_contains(r.output, "out_qs4x8a2.png");
  EXPECT_TRUE(fs::exists(tmp / "out_qs4x8a2.png"));
  // The exported quilt names its own layout.
  r = lsfield("info --json --format quilt " + quote((tmp / "out_qs4x8a2.png").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["views"], nlohmann::json::array({32, 1}));
}

TEST(Cli, RealDatasetsEndToEnd) {
  LF_REQUIRE_DATASET(knights, "stanford-lego-knights-17x17-256");
  lftest::TempDir tmp;
  auto r = lsfield("import stanford " + quote(knights.string()) + " -o " + quote((tmp / "k.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lsfield("info --json " + quote((tmp / "k.lsf").string()));
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["views"], nlohmann::json::array({17, 17}));
  EXPECT_EQ(j["image_size"], nlohmann::json::array({256, 256}));
  EXPECT_EQ(j["bytes"], 17 * 17 * 256 * 256 * 4);
  EXPECT_EQ(j["source"]["format"], "stanford");
  // A Stanford folder is recognised by its names: info and pack need no --format.
  r = lsfield("info --json " + quote(knights.string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["views"], nlohmann::json::array({17, 17}));
  auto hci = lftest::dataset("hci-antinous-9x9-512");
  auto params = lftest::dataset("hci-parameters");
  if (hci && params) {
    r = lsfield("import hci " + quote(hci->string()) + " --parameters " +
                quote((*params / "dino.cfg").string()) + " -o " + quote((tmp / "h.lsf").string()));
    ASSERT_EQ(r.rc, 0) << r.output;
    j = nlohmann::json::parse(lsfield("info --json " + quote((tmp / "h.lsf").string())).output);
    EXPECT_EQ(j["encoding"], "rgba8");
    EXPECT_EQ(j["bytes"], 81 * 512 * 512 * 4);
    EXPECT_EQ(j["st_z"], -6.900000095367432);  // dino.cfg: focus_distance_m
    EXPECT_EQ(j["source"]["format"], "hci");
  }
}

// An output image of a type no writer knows: LF204, exit status 2, nothing left behind.
TEST(Cli, AnOutputImageThatCannotBeWrittenIsRefused) {
  lftest::TempDir tmp;
  fs::path folder = make_folder(tmp, "toy");
  auto r = lsfield("export quilt " + quote(folder.string()) + " -o " + quote((tmp / "q.xyz").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  expect_contains(r.output, "error[LF204]");
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

// The help is laid out as lsc's and lsrender's (usage lines, a sentence, the options, the exit
// statuses), for `lsfield --help` and a subcommand's alike; a misspelt option gets the closest.
TEST(Cli, HelpIsLaidOutAsTheOtherToolsAndUnknownOptionsGetTheClosest) {
  for (const char* args : {"--help", "warp --help", "import --help"}) {
    auto r = lsfield(args);
    EXPECT_EQ(r.rc, 0) << args;
    EXPECT_EQ(r.output.rfind("usage: lsfield info PATH", 0), 0u) << r.output;
    expect_contains(r.output, "\noptions:\n");
    expect_contains(r.output, "  --coverage K ");
    expect_contains(r.output,
                    "\nexit status: 0 success, 1 the light field has errors, 2 usage or I/O error\n");
  }
  auto r = lsfield("warp sphere -o x.lsf --raduis 2");
  EXPECT_EQ(r.rc, 2);
  expect_contains(r.output, "did you mean `--radius`?");
  expect_contains(r.output, "Try 'lsfield --help' for more information.");
}

// An HCI folder without parameters.cfg is imported with the benchmark's usual values, and says so
// with the values it used.
TEST(Cli, HciWithoutParametersSaysWhichDefaultsItUses) {
  lftest::TempDir tmp;
  auto folder = make_folder(tmp, "views", "12x12");
  fs::path hci = tmp / "hci";
  fs::create_directories(hci);
  // make_folder's 3x2 views: four of them make a 2x2 HCI grid.
  int cam = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".png" || cam == 4) continue;
    char name[32];
    std::snprintf(name, sizeof name, "input_Cam%03d.png", cam++);
    fs::copy_file(e.path(), hci / name);
  }
  ASSERT_EQ(cam, 4);
  auto r = lsfield("import hci " + quote(hci.string()) + " -o " + quote((tmp / "out.lsf").string()));
  EXPECT_EQ(r.rc, 0) << r.output;
  expect_contains(r.output, hci.string() +
                                ": warning: no parameters.cfg, so the benchmark's usual values are used: "
                                "focal_length_mm = 100, sensor_size_mm = 35, baseline_mm = 30, "
                                "focus_distance_m = 10, 2x2 cameras");
  EXPECT_TRUE(fs::exists(tmp / "out.lsf"));
}

// --coverage widens the table's planes (st ± K radii, uv ± 1.6 K radii); outside 1..16 it is a
// usage error.
TEST(Cli, WarpCoverageSetsTheTablesPlanes) {
  lftest::TempDir tmp;
  auto r = lsfield("warp sphere --radius 0.5 --views 2x2 --size 8x8 --coverage 3 -o " +
                   quote((tmp / "w.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  r = lsfield("info --json " + quote((tmp / "w.lsf").string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_DOUBLE_EQ(j["st_max"][0].get<double>(), 1.5);  // 3 radii of 0.5
  EXPECT_DOUBLE_EQ(j["uv_max"][0].get<double>(), 2.4);  // 1.6 * 3 * 0.5
  EXPECT_DOUBLE_EQ(j["uv_z"].get<double>(), 2.0);       // 4 radii in front, as by default
  for (const char* k : {"0.5", "17", "nan"}) {
    r = lsfield(std::string("warp sphere --views 2x2 --size 8x8 --coverage ") + k + " -o " +
                quote((tmp / "x.lsf").string()));
    EXPECT_EQ(r.rc, 2) << k << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp / "x.lsf"));
}
