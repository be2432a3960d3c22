// The image codec (lightshop/lightfield/image_codec.h) against OpenImageIO used directly, as an
// independent implementation: PNG files read through libpng must give OpenImageIO's samples,
// PNG files written through it must be OpenImageIO's bytes, and everything else must still go
// through OpenImageIO (its module, loaded on demand).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "lightshop/lightfield/image_codec.h"
#include "test_util.h"

namespace {

namespace codec = lightshop::lightfield::codec;
using lftest::TempDir;

// Deterministic samples with every byte value and a mix of alpha (0, 255 and between).
template <typename T>
std::vector<T> pattern(int w, int h, int channels, unsigned seed) {
  std::vector<T> v(static_cast<size_t>(w) * h * channels);
  std::uint32_t x = seed * 2654435761u + 1;
  for (size_t i = 0; i < v.size(); ++i) {
    x = x * 1664525u + 1013904223u;
    v[i] = static_cast<T>(x >> (sizeof(T) == 1 ? 24 : 16));
    if (channels % 2 == 0 && i % channels == static_cast<size_t>(channels - 1) && i % 7 == 0) v[i] = 0;
  }
  return v;
}

void write_with_oiio(const std::filesystem::path& path, int w, int h, int channels, OIIO::TypeDesc type,
                     const void* data, const std::vector<std::pair<std::string, std::string>>& attributes,
                     bool straight) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, channels, type);
  if (channels == 4) spec.alpha_channel = 3;
  for (const auto& [name, value] : attributes) spec.attribute(name, value);
  if (straight) spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out->open(path.string(), spec) && out->write_image(type, data) && out->close())
      << out->geterror();
}

TEST(ImageCodec, PngWrittenByteForByteAsOpenImageIoWritesIt) {
  TempDir dir;
  const int w = 37, h = 23;
  for (int channels : {1, 2, 3, 4})
    for (bool sixteen : {false, true}) {
      SCOPED_TRACE("channels " + std::to_string(channels) + (sixteen ? ", 16-bit" : ", 8-bit"));
      auto bytes = pattern<std::uint8_t>(w, h, channels, channels);
      auto words = pattern<std::uint16_t>(w, h, channels, channels + 10);
      const void* data =
          sixteen ? static_cast<const void*>(words.data()) : static_cast<const void*>(bytes.data());
      const std::vector<std::pair<std::string, std::string>> attributes = {
          {"LightShop:QuiltGeometry", "cols=3 rows=2"}, {"oiio:ColorSpace", "sRGB"}, {"lsrender", "a b c"}};
      const bool straight = channels == 2 || channels == 4;
      codec::WriteSpec spec;
      spec.width = w;
      spec.height = h;
      spec.channels = channels;
      spec.sample = spec.pixels = sixteen ? codec::Sample::u16 : codec::Sample::u8;
      if (channels == 4) spec.alpha_channel = 3;
      spec.attributes = attributes;
      if (straight) spec.int_attributes.emplace_back("oiio:UnassociatedAlpha", 1);
      ASSERT_EQ(codec::write(dir / "ours.png", spec, data).status, codec::Status::ok);
      write_with_oiio(dir / "oiio.png", w, h, channels,
                      sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8, data, attributes, straight);
      EXPECT_EQ(lftest::read_file(dir / "ours.png"), lftest::read_file(dir / "oiio.png"));
    }
}

TEST(ImageCodec, PngReadSampleForSampleAsOpenImageIoReadsIt) {
  TempDir dir;
  const int w = 41, h = 19;
  // 8-bit files of 1 to 4 channels take libpng's path; 16-bit ones OpenImageIO's.
  for (int channels : {1, 2, 3, 4})
    for (bool sixteen : {false, true}) {
      SCOPED_TRACE("channels " + std::to_string(channels) + (sixteen ? ", 16-bit" : ", 8-bit"));
      const std::filesystem::path file = dir / "in.png";
      auto bytes = pattern<std::uint8_t>(w, h, channels, 3 + channels);
      auto words = pattern<std::uint16_t>(w, h, channels, 5 + channels);
      write_with_oiio(
          file, w, h, channels, sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8,
          sixteen ? static_cast<const void*>(words.data()) : static_cast<const void*>(bytes.data()),
          {{"LightShop:QuiltGeometry", "cols=9 rows=5"}}, true);
      for (bool as_float : {false, true}) {
        for (int want : {1, 3, 4}) {
          if (want > channels) continue;
          std::vector<float> f(static_cast<size_t>(w) * h * want);
          std::vector<std::uint8_t> u(f.size());
          codec::Header seen;
          codec::Outcome done = codec::read(file, [&](const codec::Header& header) {
            seen = header;
            return codec::Target{want, as_float,
                                 as_float ? static_cast<void*>(f.data()) : static_cast<void*>(u.data())};
          });
          ASSERT_EQ(done.status, codec::Status::ok) << done.message;
          EXPECT_EQ(seen.width, w);
          EXPECT_EQ(seen.height, h);
          EXPECT_EQ(seen.channels, channels);
          EXPECT_EQ(seen.sample, sixteen ? codec::Sample::u16 : codec::Sample::u8);
          EXPECT_EQ(seen.quilt_geometry, "cols=9 rows=5");
          OIIO::ImageSpec config;
          config.attribute("oiio:UnassociatedAlpha", 1);
          auto in = OIIO::ImageInput::open(file.string(), &config);
          ASSERT_TRUE(in);
          std::vector<float> ref_f(f.size());
          std::vector<std::uint8_t> ref_u(u.size());
          ASSERT_TRUE(
              in->read_image(0, 0, 0, want, as_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8,
                             as_float ? static_cast<void*>(ref_f.data()) : static_cast<void*>(ref_u.data())));
          if (as_float)
            EXPECT_EQ(f, ref_f);
          else
            EXPECT_EQ(u, ref_u);
        }
      }
    }
}

TEST(ImageCodec, BrokenPngsAreErrorsNotCrashes) {
  TempDir dir;
  auto bytes = pattern<std::uint8_t>(64, 64, 4, 9);
  write_with_oiio(dir / "good.png", 64, 64, 4, OIIO::TypeDesc::UINT8, bytes.data(), {}, true);
  const std::string good = lftest::read_file(dir / "good.png");
  lftest::write_file(dir / "cut.png", good.substr(0, good.size() / 2));
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x55);
  lftest::write_file(dir / "flipped.png", flipped);
  lftest::write_file(dir / "header.png", good.substr(0, 20));
  for (const char* name : {"cut.png", "flipped.png", "header.png"}) {
    SCOPED_TRACE(name);
    std::vector<std::uint8_t> px(64 * 64 * 4);
    codec::Outcome done = codec::read(dir / name, [&](const codec::Header&) {
      return codec::Target{4, false, px.data()};
    });
    EXPECT_NE(done.status, codec::Status::ok);
  }
}

TEST(ImageCodec, OtherFormatsGoThroughOpenImageIo) {
  TempDir dir;
  std::vector<float> px = {0.25f, 0.5f, 1.5f, 1.0f, 0.0f, 0.125f, 0.75f, 0.5f};
  codec::WriteSpec spec;
  spec.width = 2;
  spec.height = 1;
  spec.channels = 4;
  spec.sample = spec.pixels = codec::Sample::f32;
  spec.attributes = {{"compression", "zip"}};
  ASSERT_EQ(codec::write(dir / "a.exr", spec, px.data()).status, codec::Status::ok);
  std::vector<float> back(px.size());
  codec::Header seen;
  codec::Outcome done = codec::read(dir / "a.exr", [&](const codec::Header& h) {
    seen = h;
    return codec::Target{4, true, back.data()};
  });
  ASSERT_EQ(done.status, codec::Status::ok) << done.message;
  EXPECT_EQ(seen.sample, codec::Sample::f32);
  EXPECT_EQ(back, px);
  EXPECT_EQ(codec::write(dir / "a.unknown-format", spec, px.data()).status, codec::Status::no_writer);
}

// The point of the split: reading and writing only PNG and .lsf files never loads OpenImageIO.
TEST(ImageCodec, PngOnlyRunsDoNotLoadOpenImageIo) {
  TempDir dir;
  const std::string views = (dir / "views").string();
  for (const std::string& args :
       {"synth statue --views 3x2 --size 16x16 --samples 1 -o " + lftest::quote(views),
        "info " + lftest::quote(views)}) {
    SCOPED_TRACE(args);
    lftest::RunResult r;
    std::string cmd = "LD_DEBUG=libs " + lftest::quote(LSFIELD_EXE) + " " + args;
    r.rc = lightshop::test_support::run_command(cmd, &r.output);
    ASSERT_EQ(r.rc, 0) << r.output;
    EXPECT_NE(r.output.find("libpng16"), std::string::npos) << "LD_DEBUG=libs lists no libraries";
    EXPECT_EQ(r.output.find("libOpenImageIO"), std::string::npos);
  }
}

}  // namespace
