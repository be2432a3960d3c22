// lightfield::probe_content: what a light field holds, told from its header or manifest alone,
// by the same rules as load() (the one answer lsc, the language server and lsrender share).
#include "lightshop/lightfield/contents.h"

#include <gtest/gtest.h>

#include <fstream>

#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/synth.h"
#include "synthetic.h"
#include "test_util.h"

namespace {
namespace lf = lightshop::lightfield;
namespace fs = std::filesystem;

lf::LightField small_colours() {
  return lightshop::test_support::synthetic("toy", 2, 2, 8, 8);
}

lf::LightField small_ray_table() {
  lf::SphereWarpOptions o;
  o.cols = o.rows = 2;
  o.width = o.height = 8;
  return lf::warp_sphere(o);
}

TEST(Contents, PackedFilesAndFoldersSayWhatTheyHoldAsLoadingFinds) {
  lftest::TempDir tmp;
  lf::save_lsf(small_colours().converted(lf::Encoding::rgba8), tmp / "colours.lsf", lf::Encoding::rgba8);
  lf::save_lsf(small_ray_table(), tmp / "rays.lsf", lf::Encoding::rgba16f);
  lf::save_folder(small_colours(), tmp / "colour-folder");
  lf::save_folder(small_ray_table(), tmp / "ray-folder");
  for (const char* name : {"colours.lsf", "rays.lsf", "colour-folder", "ray-folder"}) {
    SCOPED_TRACE(name);
    std::optional<lf::Content> probed = lf::probe_content(tmp / name);
    ASSERT_TRUE(probed);
    EXPECT_EQ(*probed, lf::load(tmp / name).content()) << "the probe and loading agree";
  }
  EXPECT_EQ(lf::probe_content(tmp / "rays.lsf"), lf::Content::ray_table);
  EXPECT_EQ(lf::probe_content(tmp / "ray-folder"), lf::Content::ray_table);
  EXPECT_EQ(lf::probe_content(tmp / "colour-folder"), lf::Content::color);
  // A folder given with an import format holds colours: every importer makes them.
  EXPECT_EQ(lf::probe_content(tmp / "colour-folder", "grid"), lf::Content::color);
}

TEST(Contents, WhatCannotBeToldIsUnknownNotAGuess) {
  lftest::TempDir tmp;
  EXPECT_FALSE(lf::probe_content(tmp / "missing.lsf"));
  std::ofstream(tmp / "junk.lsf") << "not a packed light field";
  EXPECT_FALSE(lf::probe_content(tmp / "junk.lsf"));
  // Keys the manifest format does not have decide nothing: the manifest is invalid, so unknown.
  fs::create_directories(tmp / "odd");
  std::ofstream(tmp / "odd" / "lightfield.toml") << "kind = \"warp\"\n";
  EXPECT_FALSE(lf::probe_content(tmp / "odd"));
  fs::create_directories(tmp / "empty");
  EXPECT_FALSE(lf::probe_content(tmp / "empty"));
}

}  // namespace
