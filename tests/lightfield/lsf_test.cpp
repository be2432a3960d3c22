#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/synth.h"
#include "synthetic.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;
namespace fs = std::filesystem;

namespace {
lf::LightField small_scene(const char* name = "toy", int views = 3, int size = 24) {
  return lightshop::test_support::synthetic(name, views, views - 1, size, size + 4, 2);
}

std::string lsf_error(const fs::path& p) {
  try {
    lf::load_lsf(p);
  } catch (const lf::Error& e) {
    EXPECT_EQ(e.exit_code(), 1) << e.what();
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Lsf, Rgba8PackUnpackIsLossless) {
  lftest::TempDir tmp;
  lf::LightField a = small_scene().converted(lf::Encoding::rgba8);
  lf::save_lsf(a, tmp / "a.lsf", lf::Encoding::rgba8);
  lf::LightField b = lf::load_lsf(tmp / "a.lsf");
  ASSERT_EQ(b.payload().size(), a.payload().size());
  EXPECT_EQ(std::memcmp(a.payload().data(), b.payload().data(), a.payload().size()), 0);
  EXPECT_EQ(b.cols(), 3);
  EXPECT_EQ(b.rows(), 2);
  EXPECT_EQ(b.width(), 24);
  EXPECT_EQ(b.height(), 28);
  EXPECT_EQ(b.encoding(), lf::Encoding::rgba8);
  // Mapped in place, page-aligned: the renderer uploads this pointer.
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.payload().data()) % 4096, 0u);
  EXPECT_EQ(b.rgba8().data(), reinterpret_cast<const std::uint8_t*>(b.payload().data()));
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Lsf, FolderRoundTripThroughPngIsLosslessForRgba8Opaque) {
  lftest::TempDir tmp;
  lf::LightField a = small_scene("plane").converted(lf::Encoding::rgba8);
  lf::save_folder(a, tmp / "f");
  lf::LightField b = lf::load(tmp / "f");
  ASSERT_EQ(b.payload().size(), a.payload().size());
  EXPECT_EQ(std::memcmp(a.payload().data(), b.payload().data(), a.payload().size()), 0);
}

TEST(Lsf, HalfFloatAndFloatKeepValues) {
  lftest::TempDir tmp;
  lf::LightField a = small_scene();
  lf::save_lsf(a, tmp / "h.lsf", lf::Encoding::rgba16f);
  lf::save_lsf(a, tmp / "f.lsf", lf::Encoding::rgba32f);
  lf::LightField h = lf::load_lsf(tmp / "h.lsf"), f = lf::load_lsf(tmp / "f.lsf");
  EXPECT_EQ(std::memcmp(a.payload().data(), f.payload().data(), a.payload().size()), 0);
  for (int l = 0; l < a.layer_count(); ++l)
    for (int y = 0; y < a.height(); y += 5)
      for (int x = 0; x < a.width(); x += 3) {
        lf::Rgba p = a.texel(l, x, y), q = h.texel(l, x, y);
        EXPECT_NEAR(p.r, q.r, 1e-3);
        EXPECT_NEAR(p.a, q.a, 1e-3);
      }
}

TEST(Lsf, RayTableNeedsFloat) {
  lf::SphereWarpOptions o;
  o.cols = o.rows = 2;
  o.width = o.height = 8;
  lf::LightField t = lf::warp_sphere(o);
  EXPECT_THROW(t.converted(lf::Encoding::bc1), lf::Error);
  lftest::TempDir tmp;
  lf::save_lsf(t, tmp / "t.lsf", lf::Encoding::rgba16f);
  lf::LightField r = lf::load_lsf(tmp / "t.lsf");
  EXPECT_EQ(r.content(), lf::Content::ray_table);
  EXPECT_EQ(r.layer_count(), 8);
}

TEST(Lsf, TruncatedJunkAndAbsurdHeadersFailCleanly) {
  lftest::TempDir tmp;
  lf::LightField a = small_scene().converted(lf::Encoding::rgba8);
  a.clear_depth();  // a version 1 file (tests/lightfield/depth_test.cpp covers version 2)
  fs::path good = tmp / "good.lsf";
  lf::save_lsf(a, good, lf::Encoding::rgba8);
  std::string bytes = lftest::read_file(good);

  lftest::write_file(tmp / "cut.lsf", bytes.substr(0, bytes.size() - 100));
  std::string e = lsf_error(tmp / "cut.lsf");
  EXPECT_NE(e.find((tmp / "cut.lsf").string() + ": error[LF303]"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;

  lftest::write_file(tmp / "head.lsf", bytes.substr(0, 60));
  e = lsf_error(tmp / "head.lsf");
  EXPECT_NE(e.find("error[LF303]"), std::string::npos) << e;

  lftest::write_file(tmp / "junk.lsf", std::string(5000, 'x'));
  e = lsf_error(tmp / "junk.lsf");
  EXPECT_NE(e.find((tmp / "junk.lsf").string() + ": error[LF301]"), std::string::npos) << e;

  lftest::write_file(tmp / "empty.lsf", "");
  EXPECT_NE(lsf_error(tmp / "empty.lsf").find("error[LF301]"), std::string::npos);

  // Absurd counts in an otherwise consistent header: rejected before any allocation.
  auto patch32 = [&](const char* name, std::size_t off, std::uint32_t v) {
    std::string b = bytes;
    std::memcpy(b.data() + off, &v, 4);
    lftest::write_file(tmp / name, b);
    return lsf_error(tmp / name);
  };
  auto patch64 = [&](const char* name, std::size_t off, std::uint64_t v) {
    std::string b = bytes;
    std::memcpy(b.data() + off, &v, 8);
    lftest::write_file(tmp / name, b);
    return lsf_error(tmp / name);
  };
  EXPECT_NE(patch32("layers.lsf", 76, 0xFFFFFFFFu).find("error[LF304]"), std::string::npos);
  EXPECT_NE(patch32("width.lsf", 68, 1u << 30).find("error[LF304]"), std::string::npos);
  EXPECT_NE(patch32("version.lsf", 8, 99).find("error[LF302]"), std::string::npos);
  EXPECT_NE(patch32("encoding.lsf", 64, 17).find("error[LF304]"), std::string::npos);
  EXPECT_NE(patch64("meta.lsf", 32, ~0ull).find("error[LF303]"), std::string::npos);
  EXPECT_NE(patch64("payload.lsf", 48, ~0ull - 4000).find("error[LF303]"), std::string::npos);
  EXPECT_NE(patch64("filesize.lsf", 16, 1ull << 50).find("error[LF303]"), std::string::npos);
  // Layers that disagree with the metadata's view counts.
  std::string e2 = patch32("mismatch.lsf", 76, 5);
  EXPECT_NE(e2.find("error[LF30"), std::string::npos) << e2;
  // Corrupt metadata text: a manifest error inside the file, named.
  {
    std::string b = bytes;
    b[128] = '[';
    lftest::write_file(tmp / "meta2.lsf", b);
    std::string m = lsf_error(tmp / "meta2.lsf");
    EXPECT_NE(m.find("meta2.lsf[metadata]:1:"), std::string::npos) << m;
  }
  EXPECT_THROW(lf::load_lsf(tmp / "missing.lsf"), lf::Error);
  // Version 1 defines no flags and reserves bytes 88..127: a writer that sets them means
  // something this reader would otherwise silently ignore.
  EXPECT_NE(patch32("flags.lsf", 84, 1).find("error[LF304]: unknown flags 1"), std::string::npos);
  for (std::size_t off : {88u, 100u, 127u}) {
    std::string b = bytes;
    b[off] = 1;
    lftest::write_file(tmp / "reserved.lsf", b);
    std::string r = lsf_error(tmp / "reserved.lsf");
    EXPECT_NE(r.find("error[LF304]: reserved header byte " + std::to_string(off)), std::string::npos) << r;
  }
}

TEST(Lsf, MutatedHeadersNeverCrash) {
  // Deterministic mutations of the header and metadata: every outcome is a clean load or an Error.
  lftest::TempDir tmp;
  lf::LightField a = small_scene().converted(lf::Encoding::rgba8);
  lf::save_lsf(a, tmp / "good.lsf", lf::Encoding::rgba8);
  const std::string bytes = lftest::read_file(tmp / "good.lsf");
  std::uint32_t state = 12345;
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  int loaded = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    std::string b = bytes;
    int flips = 1 + int(next() % 4);
    for (int k = 0; k < flips; ++k) b[next() % 400] = char(next() >> 24);
    if (next() % 8 == 0) b.resize(next() % b.size());
    lftest::write_file(tmp / "m.lsf", b);
    try {
      lf::LightField m = lf::load_lsf(tmp / "m.lsf");
      volatile float sink = m.texel(m.layer_count() - 1, m.width() - 1, m.height() - 1).a;
      (void)sink;
      ++loaded;
    } catch (const lf::Error& e) {
      EXPECT_NE(std::string(e.what()).find("m.lsf"), std::string::npos) << e.what();
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
  std::printf("%d mutated files loaded, %d rejected\n", loaded, rejected);
}

// A pack truncated or rewritten while a light field loaded from it is in use: the light field
// keeps the data read at the load (its own memory, not a mapping that SIGBUS would end the
// process through), and a load of what is left is refused with LF303.
TEST(Lsf, APackTruncatedOrRewrittenInUseKeepsTheDataReadAndNeverRaisesASignal) {
  lftest::TempDir tmp;
  const fs::path path = tmp / "in-use.lsf";
  const lf::LightField original = lightshop::test_support::synthetic("toy", 3, 3, 64, 48).converted(lf::Encoding::rgba8);
  lf::save_lsf(original, path, lf::Encoding::rgba8);
  lf::LightField loaded = lf::load_lsf(path);
  fs::resize_file(path, 4096);  // the payload's pages gone
  ASSERT_EQ(loaded.payload().size(), original.payload().size());
  EXPECT_EQ(std::memcmp(loaded.payload().data(), original.payload().data(), original.payload().size()), 0);
  EXPECT_EQ(loaded.texel(8, 63, 47).a, original.texel(8, 63, 47).a);
  try {
    lf::load_lsf(path);
    ADD_FAILURE() << "a truncated pack loaded";
  } catch (const lf::Error& e) {
    EXPECT_EQ(e.code(), "LF303") << e.what();
  }
  // Rewritten in place, same size: the loaded copy does not change under its user.
  lf::save_lsf(original, path, lf::Encoding::rgba8);
  lf::LightField again = lf::load_lsf(path);
  {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, static_cast<long>(fs::file_size(path) - 4096), SEEK_SET);
    const std::vector<unsigned char> zeros(4096, 0);
    std::fwrite(zeros.data(), 1, zeros.size(), f);
    std::fclose(f);
  }
  EXPECT_EQ(std::memcmp(again.payload().data(), original.payload().data(), original.payload().size()), 0);
}

// A geometry no reader takes (NaN, a degenerate plane) is refused by the writers before anything
// is written, with the manifest's own message: nothing writes a file `lsfield info` refuses.
TEST(Lsf, WritersRefuseAGeometryTheReadersRefuse) {
  lftest::TempDir tmp;
  lf::LightField l = small_scene();
  l.geometry().two_plane.uv_z = std::nan("");
  for (const char* name : {"bad.lsf", "bad-folder"}) {
    try {
      lf::save(l, tmp / name);
      ADD_FAILURE() << name << " was written";
    } catch (const lf::Error& e) {
      EXPECT_EQ(e.code(), "LF104") << e.what();
      EXPECT_NE(std::string(e.what()).find("`uv_z` must be finite"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(tmp / name));
  }
  l.geometry().two_plane.uv_z = l.geometry().two_plane.st_z;
  EXPECT_THROW(lf::save_lsf(l, tmp / "flat.lsf", lf::Encoding::rgba8), lf::Error);
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}
