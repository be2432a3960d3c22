// Imports of the real datasets in ../shared/data: geometry and pixels. Pixels are compared with
// the files as OpenImageIO decodes them (8-bit opaque views are stored as their sRGB bytes).

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstring>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> read_rgb8(const fs::path& p, int& w, int& h) {
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << p;
  if (!in) return {};
  w = in->spec().width;
  h = in->spec().height;
  int nch = in->spec().nchannels;
  std::vector<std::uint8_t> px(size_t(w) * h * nch);
  in->read_image(0, 0, 0, nch, OIIO::TypeDesc::UINT8, px.data());
  std::vector<std::uint8_t> rgb(size_t(w) * h * 3);
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int k = 0; k < 3; ++k) rgb[i * 3 + k] = px[i * nch + std::min(k, nch - 1)];
  return rgb;
}

// The RGB bytes of view (c, r) compared with `rgb` (file pixels, top row first) at offset.
void expect_view_equals(const lf::LightField& f, int c, int r, const std::vector<std::uint8_t>& rgb,
                        int stride_w, int x0, int y0) {
  auto data = f.rgba8();
  const std::uint8_t* v = data.data() + size_t(f.layer_index(c, r)) * f.layer_bytes();
  size_t bad = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      for (int k = 0; k < 3; ++k)
        bad += v[(size_t(y) * f.width() + x) * 4 + k] != rgb[((size_t(y0 + y)) * stride_w + x0 + x) * 3 + k];
  EXPECT_EQ(bad, 0u) << "view " << c << "," << r;
  EXPECT_EQ(v[3], 255);
}

fs::path stanford_file(const fs::path& dir, int rr, int cc) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "out_%02d_%02d_", rr, cc);
  for (auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) return e.path();
  return {};
}

const lf::Imported& hci_defaults(const fs::path& dir) {
  static lf::Imported imported = lf::import_hci(dir);
  return imported;
}

}  // namespace

TEST(ImportStanford, KnightsGeometryAndPixels) {
  LF_REQUIRE_DATASET(dir, "stanford-lego-knights-17x17-256");
  lf::Imported im = lf::import_stanford(dir);
  const lf::LightField& f = im.lightfield;
  EXPECT_EQ(f.cols(), 17);
  EXPECT_EQ(f.rows(), 17);
  EXPECT_EQ(f.width(), 256);
  EXPECT_EQ(f.height(), 256);
  EXPECT_EQ(f.encoding(), lf::Encoding::rgba8);
  const auto& t = f.geometry().two_plane;
  EXPECT_EQ(t.uv_min.x, -1);
  EXPECT_EQ(t.uv_max.x, 1);
  EXPECT_NEAR(t.uv_max.y, 0.987, 0.01);  // the fitted spacings are 8.65 (x) and 8.54 (y)
  EXPECT_EQ(im.manifest.source.at("columns_mirrored"), "true");
  EXPECT_EQ(im.manifest.source.at("rows_mirrored"), "true");
  EXPECT_LT(std::stod(im.manifest.source.at("position_rms_residual")), 2.0);
  // X falls with the archive's column index and Y with its row index, so both are mirrored:
  // our (col 0, row 0), the top-left camera, is the archive's out_16_16.
  int w, h;
  for (auto [c, r] : {std::pair{0, 0}, {16, 16}, {3, 11}}) {
    auto rgb = read_rgb8(stanford_file(dir, 16 - r, 16 - c), w, h);
    expect_view_equals(f, c, r, rgb, w, 0, 0);
  }
}

TEST(ImportHci, AntinousWithDefaults) {
  LF_REQUIRE_DATASET(dir, "hci-antinous-9x9-512");
  const lf::Imported& im = hci_defaults(dir);
  const lf::LightField& f = im.lightfield;
  EXPECT_EQ(f.cols(), 9);
  EXPECT_EQ(f.rows(), 9);
  EXPECT_EQ(f.width(), 512);
  EXPECT_EQ(im.manifest.source.at("parameters"), "defaults");
  const auto& t = f.geometry().two_plane;
  EXPECT_DOUBLE_EQ(t.uv_max.x, 0.12);  // 4 steps of the 30 mm default baseline, in metres
  EXPECT_DOUBLE_EQ(t.st_z, -10);       // the default focus distance
  EXPECT_DOUBLE_EQ(t.st_max.x, 1.75);  // 10 m * 35 mm / (2 * 100 mm)
  int w, h;
  for (int cam : {0, 40, 71}) {
    char name[32];
    std::snprintf(name, sizeof name, "input_Cam%03d.png", cam);
    auto rgb = read_rgb8(dir / name, w, h);
    expect_view_equals(f, cam % 9, cam / 9, rgb, w, 0, 0);
  }
}

TEST(ImportHci, AntinousWithParametersCfg) {
  LF_REQUIRE_DATASET(dir, "hci-antinous-9x9-512");
  LF_REQUIRE_DATASET(params, "hci-parameters");
  lf::ImportOptions o;
  o.parameters = params / "boxes.cfg";  // baseline 6 mm, focus 1.15 m, f 100 mm, sensor 35 mm
  lf::Imported im = lf::import_hci(dir, o);
  const auto& t = im.lightfield.geometry().two_plane;
  EXPECT_NEAR(t.uv_min.x, -0.024, 1e-12);
  EXPECT_NEAR(t.uv_max.y, 0.024, 1e-12);
  EXPECT_NEAR(t.st_z, -1.149999976158142, 1e-12);
  EXPECT_NEAR(t.st_max.x, 1.149999976158142 * 35 / 200, 1e-12);
  EXPECT_EQ(im.manifest.source.at("baseline_mm"), "6");
  // Same pixels as without parameters.
  const lf::LightField& d = hci_defaults(dir).lightfield;
  EXPECT_EQ(std::memcmp(d.payload().data(), im.lightfield.payload().data(), d.payload().size()), 0);
}

TEST(ImportHci, ParametersThatDisagreeAreAnError) {
  LF_REQUIRE_DATASET(dir, "hci-antinous-9x9-512");
  lftest::TempDir tmp;
  lftest::write_file(tmp / "p.cfg", "[intrinsics]\nfocal_length_mm = 100\nsensor_size_mm = 35\n"
                                     "[extrinsics]\nnum_cams_x = 7\nnum_cams_y = 7\nbaseline_mm = -3\nfocus_distance_m = 2\n");
  lf::ImportOptions o;
  o.parameters = tmp / "p.cfg";
  std::string message;
  try {
    lf::import_hci(dir, o);
  } catch (const lf::Error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, (tmp / "p.cfg").string() + ":7:1: error[LF402]: `extrinsics.baseline_mm` must be a positive number");
}

namespace {
// The Looking Glass example quilt's layout: 4 columns and 8 rows of tiles.
lf::ImportOptions example_quilt_layout() {
  lf::ImportOptions o;
  o.grid_cols = 4;
  o.grid_rows = 8;
  return o;
}
}  // namespace

TEST(ImportQuilt, LookingGlassOrderAndRoundTrip) {
  LF_REQUIRE_DATASET(dir, "lookingglass-quilt-4x8");
  lf::Imported im = lf::import_quilt(dir / "example01.png", example_quilt_layout());
  const lf::LightField& f = im.lightfield;
  EXPECT_EQ(f.cols(), 32);
  EXPECT_EQ(f.rows(), 1);
  EXPECT_EQ(f.width(), 512);
  EXPECT_EQ(f.height(), 256);
  const auto& t = f.geometry().two_plane;
  EXPECT_EQ(t.uv_min.y, t.uv_max.y);  // horizontal parallax only
  EXPECT_NEAR(t.uv_max.x, std::tan(lf::kQuiltViewConeDegrees / 2 * M_PI / 180), 1e-12);
  EXPECT_EQ(t.st_max.x, 2.0);  // tile aspect 512/256
  int w, h;
  auto rgb = read_rgb8(dir / "example01.png", w, h);
  expect_view_equals(f, 0, 0, rgb, w, 0, 2048 - 256);       // view 0: bottom-left
  expect_view_equals(f, 5, 0, rgb, w, 512, 2048 - 512);     // second tile row from the bottom
  expect_view_equals(f, 31, 0, rgb, w, 1536, 0);            // last view: top-right
  // Export and import again: the name carries the layout, the pixels survive.
  lftest::TempDir tmp;
  fs::path written = lf::export_quilt(f, tmp / "q.png");
  EXPECT_EQ(written.filename().string(), "q_qs4x8a2.png");
  lf::Imported again = lf::import_quilt(written);
  ASSERT_EQ(again.lightfield.payload().size(), f.payload().size());
  EXPECT_EQ(std::memcmp(again.lightfield.payload().data(), f.payload().data(), f.payload().size()), 0);
  EXPECT_TRUE(lftest::no_leftovers(tmp.path()));
}

// A quilt's recorded geometry is taken or refused with a clear error: never replaced by the view
// cone's, nor written into a light field whose manifest would then be refused.
TEST(ImportQuilt, ARecordedGeometryThatIsNotFiniteOrDegenerateIsRefused) {
  lftest::TempDir tmp;
  const int w = 8, h = 4;  // 2x1 tiles of 4x4
  std::vector<std::uint8_t> px(static_cast<size_t>(w) * h * 4, 200);
  auto quilt = [&](const std::string& name, const std::string& geometry) {
    lf::codec::WriteSpec spec;
    spec.width = w;
    spec.height = h;
    spec.channels = 4;
    spec.alpha_channel = 3;
    spec.sample = spec.pixels = lf::codec::Sample::u8;
    spec.attributes = {{lf::kQuiltGeometryAttribute, geometry}};
    const fs::path path = tmp / (name + "_qs2x1a1.png");
    EXPECT_EQ(lf::codec::write(path, spec, px.data()).status, lf::codec::Status::ok);
    return path;
  };
  const std::string good = "uv_min=-1,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-2";
  lf::Imported ok = lf::import_quilt(quilt("good", good));
  EXPECT_EQ(ok.lightfield.geometry().two_plane.st_z, -2);
  for (const std::string& bad : {std::string("uv_min=-1,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=nan"),
                                 std::string("uv_min=-1,0 uv_max=1,0 uv_z=0 st_min=1,-1 st_max=1,1 st_z=-2"),
                                 std::string("uv_min=-1,0 uv_max=1,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=0"),
                                 std::string("uv_min=0,0 uv_max=0,0 uv_z=0 st_min=-1,-1 st_max=1,1 st_z=-2"),
                                 std::string("cols=2 rows=1")}) {
    SCOPED_TRACE(bad);
    try {
      lf::import_quilt(quilt("bad", bad));
      ADD_FAILURE() << "accepted";
    } catch (const lf::Error& e) {
      EXPECT_NE(std::string(e.what()).find("the geometry recorded in the image (LightShop:QuiltGeometry)"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("LF104"), std::string::npos) << e.what();
    }
  }
}

TEST(ImportGrid, FolderAndTiledImage) {
  LF_REQUIRE_DATASET(dir, "lookingglass-quilt-4x8");
  lf::ImportOptions o = example_quilt_layout();
  // A tiled image: row-major from the top-left.
  lf::Imported im = lf::import_grid(dir / "example01.png", o);
  int w, h;
  auto rgb = read_rgb8(dir / "example01.png", w, h);
  expect_view_equals(im.lightfield, 1, 0, rgb, w, 512, 0);
  expect_view_equals(im.lightfield, 0, 7, rgb, w, 0, 2048 - 256);
  // A folder of images with a pattern.
  lftest::TempDir tmp;
  lf::save_folder(im.lightfield, tmp / "g");
  fs::remove(tmp / "g" / "lightfield.toml");
  o.pattern = "view_{row:02}_{col:02}.png";
  lf::Imported g = lf::import_grid(tmp / "g", o);
  EXPECT_EQ(std::memcmp(g.lightfield.payload().data(), im.lightfield.payload().data(), im.lightfield.payload().size()), 0);
  // Without a pattern: all images in name order, which is row-major here too.
  o.pattern.clear();
  lf::Imported g2 = lf::import_grid(tmp / "g", o);
  EXPECT_EQ(std::memcmp(g2.lightfield.payload().data(), im.lightfield.payload().data(), im.lightfield.payload().size()), 0);
}

namespace {
lf::LightField subset(const lf::LightField& f, std::vector<std::pair<int, int>> views) {
  lf::Geometry g = f.geometry();
  g.cols = int(views.size());
  g.rows = 1;
  lf::LightField out(g, lf::Content::color, f.encoding(), f.width(), f.height());
  for (size_t i = 0; i < views.size(); ++i)
    std::memcpy(out.mutable_payload().data() + i * f.layer_bytes(),
                f.layer(f.layer_index(views[i].first, views[i].second)).data(), f.layer_bytes());
  return out;
}

void expect_bc_quality(const lf::LightField& f, double bc1_floor, double bc3_floor) {
  lf::LightField bc1 = f.converted(lf::Encoding::bc1), bc3 = f.converted(lf::Encoding::bc3);
  EXPECT_EQ(bc1.payload().size(), f.payload().size() / 8);
  EXPECT_EQ(bc3.payload().size(), f.payload().size() / 4);
  double p1 = lftest::psnr_rgba8(f.rgba8(), bc1.rgba8()), p3 = lftest::psnr_rgba8(f.rgba8(), bc3.rgba8());
  std::printf("BC1 PSNR %.2f dB, BC3 PSNR %.2f dB\n", p1, p3);
  EXPECT_GT(p1, bc1_floor);
  EXPECT_GT(p3, bc3_floor);
  // texel() decodes single blocks; it must agree with the whole-image decode.
  lf::Rgba t = bc3.texel(1, 37, 51);
  lf::LightField back = bc3.converted(lf::Encoding::rgba8);
  EXPECT_EQ(back.texel(1, 37, 51), t);
}
}  // namespace

TEST(BlockCompression, PsnrOnKnights) {
  LF_REQUIRE_DATASET(dir, "stanford-lego-knights-17x17-256");
  lf::Imported im = lf::import_stanford(dir);
  expect_bc_quality(subset(im.lightfield, {{0, 0}, {8, 8}, {16, 3}, {5, 12}}), 30, 30);
}

TEST(BlockCompression, FastRangeFitOnKnights) {
  LF_REQUIRE_DATASET(dir, "stanford-lego-knights-17x17-256");
  lf::LightField s = subset(lf::import_stanford(dir).lightfield, {{0, 0}, {8, 8}, {16, 3}, {5, 12}});
  for (auto e : {lf::Encoding::bc1, lf::Encoding::bc3}) {
    double fast = lftest::psnr_rgba8(s.rgba8(), s.converted(e, {}, true).rgba8());
    std::printf("%s range fit PSNR %.2f dB\n", lf::to_string(e), fast);
    EXPECT_GT(fast, 30);
  }
}

TEST(BlockCompression, PsnrOnAntinous) {
  LF_REQUIRE_DATASET(dir, "hci-antinous-9x9-512");
  expect_bc_quality(subset(hci_defaults(dir).lightfield, {{0, 0}, {4, 4}}), 30, 30);
}

TEST(BlockCompression, PackedBcFileLoadsAndMatches) {
  LF_REQUIRE_DATASET(dir, "stanford-lego-knights-17x17-256");
  lf::Imported im = lf::import_stanford(dir);
  lf::LightField s = subset(im.lightfield, {{2, 2}, {9, 9}});
  lftest::TempDir tmp;
  lf::save_lsf(s, tmp / "k.lsf", lf::Encoding::bc1);
  lf::LightField b = lf::load_lsf(tmp / "k.lsf");
  EXPECT_EQ(b.encoding(), lf::Encoding::bc1);
  lf::LightField direct = s.converted(lf::Encoding::bc1);
  ASSERT_EQ(b.payload().size(), direct.payload().size());
  EXPECT_EQ(std::memcmp(b.payload().data(), direct.payload().data(), direct.payload().size()), 0);
}
