#include "lightshop/lightfield/manifest.h"

#include <gtest/gtest.h>

#include <utility>

#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/error.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;

TEST(Color, Srgb8RoundTripsExactly) {
  for (int v = 0; v < 256; ++v)
    EXPECT_EQ(lf::srgb8_from_linear(lf::srgb8_to_linear(static_cast<std::uint8_t>(v))), v) << v;
}

TEST(Color, OpaqueStraightPixelKeepsItsBytes) {
  std::uint8_t in[4] = {12, 128, 250, 255}, out[4];
  lf::encode_premultiplied_srgb8(lf::decode_straight_srgb8(in), out);
  EXPECT_EQ(std::vector<int>(in, in + 4), std::vector<int>(out, out + 4));
}

TEST(Color, PremultipliesInLinearLight) {
  std::uint8_t in[4] = {255, 255, 255, 128};
  lf::Rgba c = lf::decode_straight_srgb8(in);
  EXPECT_NEAR(c.r, 128 / 255.0, 1e-6);
  EXPECT_NEAR(c.a, 128 / 255.0, 1e-6);
}

TEST(Color, HalfRoundTrip) {
  for (float f : {0.0f, 1.0f, -2.5f, 0.1f, 1000.0f})
    EXPECT_NEAR(lf::half_to_float(lf::float_to_half(f)), f, std::abs(f) * 1e-3 + 1e-7);
}

TEST(Manifest, TwoPlaneRoundTrip) {
  lf::Manifest m;
  m.geometry.cols = 17;
  m.geometry.rows = 9;
  m.geometry.two_plane.uv_min = {-0.25, -1.5};
  m.geometry.two_plane.uv_max = {0.75, 1.0 / 3};
  m.geometry.two_plane.uv_z = 0.125;
  m.geometry.two_plane.st_min = {-2, -1};
  m.geometry.two_plane.st_max = {2, 1};
  m.geometry.two_plane.st_z = -3.5;
  m.images = "img \"{row:02}\"_{col:03}.png";
  m.premultiplied = true;
  m.source = {{"format", "stanford"}, {"note", "a \\ b"}};
  lf::Manifest r = lf::parse_manifest(lf::format_manifest(m), "m.toml", true);
  EXPECT_EQ(r.geometry.cols, 17);
  EXPECT_EQ(r.geometry.rows, 9);
  EXPECT_EQ(r.geometry.two_plane.uv_min, m.geometry.two_plane.uv_min);
  EXPECT_EQ(r.geometry.two_plane.uv_max, m.geometry.two_plane.uv_max);  // shortest round-trip text
  EXPECT_EQ(r.geometry.two_plane.uv_z, 0.125);
  EXPECT_EQ(r.geometry.two_plane.st_min, m.geometry.two_plane.st_min);
  EXPECT_EQ(r.geometry.two_plane.st_z, -3.5);
  EXPECT_EQ(r.images, m.images);
  EXPECT_EQ(r.premultiplied, std::optional<bool>(true));
  EXPECT_EQ(r.source, m.source);
  EXPECT_EQ(lf::format_manifest(r), lf::format_manifest(m));
}

TEST(Manifest, SpherePlaneRoundTrip) {
  lf::Manifest m;
  m.geometry.parameterization = lf::Parameterization::sphere_plane;
  m.geometry.cols = 24;
  m.geometry.rows = 5;
  m.geometry.sphere.center = {1, 2, -3};
  m.geometry.sphere.radius = 2.5;
  m.geometry.sphere.longitude = {-180, 180};
  m.geometry.sphere.latitude = {-20, 40};
  m.geometry.sphere.image_extent = {1.5, 1};
  m.images = "cam_{index:04}.png";
  lf::Manifest r = lf::parse_manifest(lf::format_manifest(m), "m.toml", true);
  EXPECT_EQ(r.geometry.parameterization, lf::Parameterization::sphere_plane);
  EXPECT_EQ(r.geometry.sphere.center, m.geometry.sphere.center);
  EXPECT_EQ(r.geometry.sphere.radius, 2.5);
  EXPECT_EQ(r.geometry.sphere.latitude, m.geometry.sphere.latitude);
  EXPECT_EQ(r.geometry.sphere.image_extent, m.geometry.sphere.image_extent);
  EXPECT_EQ(lf::view_file_name(r, 3, 2), "cam_0051.png");
}

TEST(Manifest, DesignExampleParsesWithDefaults) {
  const char* text = R"(parameterization = "two-plane"
views = [17, 17]                        # columns, rows
images = "view_{row:02}_{col:02}.png"   # {row} {col} or {index} (= row*columns + col)
uv_min = [-1.0, -1.0]
uv_max = [1.0, 1.0]
uv_z = 0.0
st_min = [-1.0, -1.0]
st_max = [1.0, 1.0]
st_z = -1.0
premultiplied = false
)";
  lf::Manifest m = lf::parse_manifest(text, "lightfield.toml", true);
  EXPECT_EQ(lf::view_file_name(m, 3, 12), "view_12_03.png");
  lf::Manifest d = lf::parse_manifest(
      "parameterization = \"two-plane\"\nviews = [2, 3]\nimages = \"a{index}.png\"\n", "x", true);
  EXPECT_EQ(d.geometry.two_plane.st_z, -1.0);
  EXPECT_EQ(d.geometry.two_plane.uv_min, (lf::Vec2{-1, -1}));
  EXPECT_EQ(lf::view_file_name(d, 1, 2), "a5.png");
}

namespace {
// Parses and returns the diagnostic text (empty when it parses).
std::string error_of(const std::string& text) {
  try {
    lf::parse_manifest(text, "lf/lightfield.toml", true);
  } catch (const lf::Error& e) {
    EXPECT_EQ(e.exit_code(), 1);
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Manifest, ErrorsNameFileLineAndKey) {
  const std::string head = "parameterization = \"two-plane\"\nimages = \"v{index}.png\"\n";
  // What follows `head`, and the error it gets.
  const std::pair<const char*, const char*> after_head[] = {
      {"views = [0, 3]\n", "3:10: error[LF104]: `views` columns = 0 outside 1..1024"},
      {"views = [4, 3000000000]\n", "3:13: error[LF104]: `views` rows = 3000000000 outside 1..1024"},
      {"views = [1000, 1000]\n",
       "3:9: error[LF104]: `views` 1000x1000: 1000000 views exceed the limit of 65536"},
      // A ray table's view is two layers (pos and dir): the limit counts layers, as pack does.
      {"content = \"ray-table\"\nviews = [200, 200]\n",
       "4:9: error[LF104]: `views` 200x200: 40000 views of a ray table (2 layers each, 80000 in all) exceed "
       "the "
       "limit of 65536 layers: a ray table holds at most 32768 views"},
      {"views = [2, 2]\nst_z = \"far\"\n", "4:8: error[LF103]: `st_z` must be a number"},
      {"views = [2, 2]\nuv_min = [1]\n", "4:10: error[LF103]: `uv_min` must be an array of 2 numbers"},
      {"views = [2, 2]\ncolumns = 3\n", "4:11: error[LF102]: unknown key `columns`"},
  };
  for (const auto& [text, error] : after_head)
    EXPECT_EQ(error_of(head + text), std::string("lf/lightfield.toml:") + error) << text;
  EXPECT_EQ(error_of(head), "lf/lightfield.toml: error[LF102]: missing key `views`");
  EXPECT_EQ(error_of("views = [2, 2]\n"), "lf/lightfield.toml: error[LF102]: missing key `parameterization`");
  EXPECT_NE(error_of(head + "views = [2, 2\n").find("lf/lightfield.toml:3:15: error[LF101]"),
            std::string::npos)
      << error_of(head + "views = [2, 2\n");
  EXPECT_EQ(error_of("parameterization = \"sphere-plane\"\nimages = \"a{index}.png\"\nviews = [2, 2]\n"),
            "lf/lightfield.toml: error[LF102]: missing key `radius`");
  EXPECT_EQ(error_of(head + "views = [2, 2]\nimages2 = 1\n").substr(0, 25), "lf/lightfield.toml:4:11: ");
  EXPECT_EQ(error_of("parameterization = \"two-plane\"\nviews = [2, 2]\nimages = \"v{row}.png\"\n"),
            "lf/lightfield.toml:3:10: error[LF104]: `images` must contain {index}, or {row} and {col}, to "
            "name each view");
  EXPECT_EQ(error_of("parameterization = \"two-plane\"\nviews = [2, 2]\nimages = \"v{view}.png\"\n"),
            "lf/lightfield.toml:3:10: error[LF104]: `images`: unknown placeholder `{view}` (row, col, index, "
            "layer)");
  EXPECT_EQ(error_of("parameterization = \"two-plane\"\nviews = [3, 1]\nimages = \"v{col}.png\"\n"), "");
}

TEST(Manifest, MutatedTextNeverCrashes) {
  lf::Manifest m;
  m.geometry.cols = 4;
  m.geometry.rows = 3;
  m.images = "v_{row:02}_{col:02}.png";
  m.source = {{"format", "grid"}};
  const std::string text = lf::format_manifest(m);
  std::uint32_t state = 99;
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  const char alphabet[] = "[]{}=\"'#,.-+0123456789e\n abc_:";
  for (int i = 0; i < 500; ++i) {
    std::string t = text;
    int edits = 1 + int(next() % 3);
    for (int k = 0; k < edits; ++k) t[next() % t.size()] = alphabet[next() % (sizeof alphabet - 1)];
    try {
      lf::Manifest r = lf::parse_manifest(t, "fuzz.toml", true);
      EXPECT_GE(r.geometry.cols, 1);
      EXPECT_LE(r.geometry.cols * r.geometry.rows, lf::kMaxViews);
    } catch (const lf::Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.toml", 0), 0u) << e.what();
    }
  }
}
