// Looking Glass quilts: export → import gives back the same views and the same geometry, a
// quilt never has spare tiles, and names say the layout.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/synth.h"
#include "synthetic.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;
namespace fs = std::filesystem;

namespace {

void expect_same_two_plane(const lf::TwoPlane& a, const lf::TwoPlane& b) {
  EXPECT_EQ(a.uv_min, b.uv_min);
  EXPECT_EQ(a.uv_max, b.uv_max);
  EXPECT_EQ(a.uv_z, b.uv_z);
  EXPECT_EQ(a.st_min, b.st_min);
  EXPECT_EQ(a.st_max, b.st_max);
  EXPECT_EQ(a.st_z, b.st_z);
}

// Every view of `row` in `source` against view i of the one-row `quilt`, through 8-bit
// straight-alpha sRGB (what the quilt file stores), texel by texel.
void expect_row_survives(const lf::LightField& source, int row, const lf::LightField& quilt) {
  ASSERT_EQ(quilt.cols(), source.cols());
  ASSERT_EQ(quilt.rows(), 1);
  ASSERT_EQ(quilt.width(), source.width());
  ASSERT_EQ(quilt.height(), source.height());
  int worst = 0;
  for (int i = 0; i < source.cols(); ++i)
    for (int y = 0; y < source.height(); ++y)
      for (int x = 0; x < source.width(); ++x) {
        std::uint8_t a[4], b[4];
        lf::encode_straight_srgb8(source.texel(source.layer_index(i, row), x, y), a);
        lf::encode_straight_srgb8(quilt.texel(quilt.layer_index(i, 0), x, y), b);
        for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
      }
  EXPECT_LE(worst, 1) << "largest difference in 8-bit steps";
}

lf::TwoPlane middle_row_geometry(const lf::LightField& f) {
  lf::TwoPlane g = f.geometry().two_plane;
  const int row = f.rows() / 2;
  const double v = f.rows() > 1 ? g.uv_max.y - row * (g.uv_max.y - g.uv_min.y) / (f.rows() - 1)
                                : 0.5 * (g.uv_min.y + g.uv_max.y);
  g.uv_min.y = g.uv_max.y = v;
  return g;
}

TEST(Quilt, APrimeViewCountRoundTripsWithoutSpareTiles) {
  // Five views a row: no layout but 1x5 or 5x1 holds exactly five (1x5 is nearer square for these
  // 3:2 views); before, it was 2x3 with an empty sixth tile that imported as a sixth, transparent
  // view.
  lf::LightField f = lightshop::test_support::synthetic("refocus", 5, 3, 24, 16);
  lftest::TempDir tmp;
  fs::path written = lf::export_quilt(f, tmp / "cards.png");
  EXPECT_EQ(written.filename().string(), "cards_qs1x5a1.5.png");
  lf::Imported back = lf::import_quilt(written);
  EXPECT_EQ(back.lightfield.cols(), 5);
  EXPECT_EQ(back.lightfield.rows(), 1);
  expect_same_two_plane(back.lightfield.geometry().two_plane, middle_row_geometry(f));
  expect_row_survives(f, 1, back.lightfield);
  EXPECT_EQ(back.manifest.source.at("tiles"), "1x5");
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

TEST(Quilt, ExplicitLayoutsMustHoldExactlyTheViews) {
  lf::LightField f = lightshop::test_support::synthetic("plane", 6, 1, 8, 8);
  lftest::TempDir tmp;
  EXPECT_EQ(lf::export_quilt(f, tmp / "q.png").filename().string(), "q_qs3x2a1.png");
  EXPECT_EQ(lf::export_quilt(f, tmp / "r.png", 2, 3).filename().string(), "r_qs2x3a1.png");
  try {
    lf::export_quilt(f, tmp / "s.png", 4, 2);
    ADD_FAILURE() << "8 tiles for 6 views";
  } catch (const lf::Error& e) {
    EXPECT_NE(std::string(e.what()).find("4x2 tiles are 8 views, but the middle row has 6"),
              std::string::npos)
        << e.what();
  }
  // A name that already says a layout must say the one written.
  EXPECT_EQ(lf::export_quilt(f, tmp / "t_qs6x1a1.png", 6, 1).filename().string(), "t_qs6x1a1.png");
  EXPECT_THROW(lf::export_quilt(f, tmp / "u_qs5x9a0.75.png"), lf::Error);
  EXPECT_FALSE(fs::exists(tmp / "s.png"));
  EXPECT_FALSE(fs::exists(tmp / "u_qs5x9a0.75.png"));
}

TEST(Quilt, WithoutRecordedGeometryTheViewConeAndAspectGiveIt) {
  // A quilt from elsewhere (no LightShop attribute): the convention's geometry.
  lf::LightField f = lightshop::test_support::synthetic("plane", 4, 1, 20, 10);
  lftest::TempDir tmp;
  fs::path written = lf::export_quilt(f, tmp / "q.png", 2, 2);
  // Strip the attribute by re-encoding the pixels.
  lf::Imported first = lf::import_quilt(written);
  std::vector<std::uint8_t> px(static_cast<size_t>(40) * 20 * 4);
  for (int i = 0; i < 4; ++i)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 20; ++x)
        lf::encode_straight_srgb8(
            first.lightfield.texel(i, x, y),
            px.data() + 4 * (static_cast<size_t>(20 - (i / 2 + 1) * 10 + y) * 40 + (i % 2) * 20 + x));
  fs::path plain = tmp / "plain_qs2x2a2.png";
  {
    auto out = OIIO::ImageOutput::create(plain.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(40, 20, 4, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(plain.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) &&
                out->close());
  }
  lf::Imported back = lf::import_quilt(plain);
  const lf::TwoPlane& g = back.lightfield.geometry().two_plane;
  EXPECT_NEAR(g.uv_max.x, std::tan(lf::kQuiltViewConeDegrees / 2 * M_PI / 180), 1e-12);
  EXPECT_EQ(g.uv_min.x, -g.uv_max.x);
  EXPECT_EQ(g.st_max.x, 2.0);
  EXPECT_EQ(g.st_max.y, 1.0);
  EXPECT_EQ(back.manifest.source.at("viewcone_degrees"), "35");
  lf::ImportOptions wide;
  wide.viewcone_degrees = 60;
  EXPECT_NEAR(lf::import_quilt(plain, wide).lightfield.geometry().two_plane.uv_max.x, std::tan(M_PI / 6),
              1e-12);
  expect_row_survives(first.lightfield, 0, back.lightfield);
}

TEST(Quilt, RecordedGeometryIsParsedStrictly) {
  lf::TwoPlane g;
  g.uv_min = {-0.25, 0.5};
  g.uv_max = {0.25, 0.5};
  g.st_min = {-1.0 / 3, -2};
  g.st_max = {1.0 / 3, 2};
  g.st_z = -7.125;
  auto back = lf::parse_quilt_geometry(lf::format_quilt_geometry(g));
  ASSERT_TRUE(back);
  expect_same_two_plane(*back, g);
  for (const char* bad :
       {"", "uv_min=0,0", "uv_min=0,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-1 extra=1",
        "uv_min=0,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=0",   // one plane
        "uv_min=2,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-1",  // min > max
        "uv_min=0,0 uv_max=1,0 uv_z=nan st_min=-1,-1 st_max=1,1 st_z=-1",
        "uv_min=0,0 uv_max=1,0 uv_z=inf st_min=-1,-1 st_max=1,1 st_z=-1",
        "uv_min=0, 0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-1",
        "uv_min=0,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-1 "})
    EXPECT_FALSE(lf::parse_quilt_geometry(bad)) << bad;
}

TEST(Quilt, KnightsMiddleRowRoundTrips) {
  LF_REQUIRE_DATASET(dir, "stanford-lego-knights-17x17-256");
  lf::Imported knights = lf::import_stanford(dir);
  lftest::TempDir tmp;
  fs::path written = lf::export_quilt(knights.lightfield, tmp / "knights.png");
  EXPECT_EQ(written.filename().string(), "knights_qs17x1a1.png");
  lf::Imported back = lf::import_quilt(written);
  EXPECT_EQ(back.lightfield.cols(), 17);
  EXPECT_EQ(back.lightfield.rows(), 1);
  expect_same_two_plane(back.lightfield.geometry().two_plane, middle_row_geometry(knights.lightfield));
  expect_row_survives(knights.lightfield, 8, back.lightfield);
  // The rightmost camera sees the knights: its view is opaque.
  EXPECT_EQ(back.lightfield.texel(back.lightfield.layer_index(16, 0), 128, 128).a, 1.0f);
}

}  // namespace
