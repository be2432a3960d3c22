#pragma once
// The light-field data model (docs/lightfield-format.md).
//
// A LightField is geometry plus one contiguous payload of layers. Layer `row * cols + col` holds
// the view of camera column `col`, row `row` (row 0 the top row of cameras); ray tables hold two
// layers per view (`2 * view` the position image, `2 * view + 1` the direction image). Inside a
// layer, image row 0 is the top row. Layers are tightly packed, so the whole payload is exactly
// what glTexImage3D / glCompressedTexImage3D takes for a 2D array texture, with no copy.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lightshop/lightfield/types.h"
#include "lightshop/modes/modes.h"

namespace lightshop::lightfield {

enum class Parameterization { two_plane, sphere_plane };
using Content = modes::Content;  // modes/modes.def: "color" or "ray-table"

// How texels are stored. Colour is always premultiplied in linear light:
// rgba8/bc1/bc3 hold sRGB-encoded values of the linear premultiplied colour (what an
// GL_SRGB8_ALPHA8 / GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT* texture decodes to linear before
// filtering); rgba16f/rgba32f hold linear premultiplied values (or raw ray-table values).
enum class Encoding { rgba8, bc1, bc3, rgba16f, rgba32f };

const char* to_string(Parameterization);
const char* to_string(Content);
const char* to_string(Encoding);
bool parse_encoding(const std::string& text, Encoding& out);

// Limits checked before any memory is spent. The reasons: 1024 views a side is beyond any
// published capture (the Stanford gantry is 17x17); 16384 pixels is the GL texture limit
// measured on llvmpipe (docs/platform.md); 2048 is its array-layer limit, so larger light fields
// could not be uploaded as one texture anyway, but the data tools accept up to 65536 views.
inline constexpr int kMaxViewsPerSide = 1024;
// Counted in layers: a view of colour is one, a ray table's view two (pos and dir), so a ray
// table holds at most half as many views (view_count_problem).
inline constexpr int kMaxViews = 65536;
inline constexpr int kMaxImageSide = 16384;
// An image file may not claim more pixels than this per byte of file: no format LightShop reads
// compresses that far (deflate, behind PNG and EXR's zip, stops at 1032:1; GIF's LZW near 2730),
// so a tiny file that claims 8192x8192 pixels is refused before its pixels are allocated.
inline constexpr std::uint64_t kMaxPixelsPerFileByte = 4096;

// Two-plane geometry in the light field's local frame (docs/lightfield-format.md).
struct TwoPlane {
  Vec2 uv_min{-1, -1};
  Vec2 uv_max{1, 1};
  double uv_z = 0;
  Vec2 st_min{-1, -1};
  Vec2 st_max{1, 1};
  double st_z = -1;
};

// Sphere-plane geometry (docs/lightfield-format.md, "Sphere-plane"): cameras on a sphere of
// `radius` around `center`, on a longitude/latitude grid; each camera looks at the centre and its
// image plane passes through the centre, perpendicular to the camera's axis, `image_extent` wide
// and high.
struct SpherePlane {
  Vec3 center{0, 0, 0};
  double radius = 1;
  Vec2 longitude{-180, 180};  // degrees, column 0 at .x; a span of 360 closes the circle
  Vec2 latitude{-60, 60};     // degrees, row 0 (the top row) at .y
  Vec2 image_extent{1, 1};    // width, height of every camera's image rectangle
};

struct Geometry {
  Parameterization parameterization = Parameterization::two_plane;
  int cols = 1;
  int rows = 1;
  TwoPlane two_plane;
  SpherePlane sphere;

  int view_count() const { return cols * rows; }
};

// Why `g` is no geometry a light field can have, if it is not: the manifest key at fault and the
// reason (a value not finite; st_max not above st_min; uv_max below uv_min, or not above it
// along an axis of several views; uv_z equal to st_z; a sphere of no radius, a longitude span
// outside 0..360, a latitude outside -90..90, an image extent not positive). The manifest reader
// and the Python package both ask it, so nothing builds or writes a light field a reader refuses.
struct GeometryProblem {
  std::string key;
  std::string message;
};
std::optional<GeometryProblem> geometry_problem(const Geometry& g);

// Why `cols` x `rows` views of `layers_per_view` layers each (1 colour, 2 a ray table) is beyond
// kMaxViewsPerSide or kMaxViews, or "" when it is within: the one rule the manifest reader (so
// `lsfield info`), the loaders and pack, and the writers apply (check_limits).
std::string view_count_problem(long long cols, long long rows, int layers_per_view);

// Camera frame of sphere-plane camera (col, row): position, unit right/up image-plane axes and
// the unit forward axis (toward the centre).
struct SphereCamera {
  Vec3 position, right, up, forward;
};
SphereCamera sphere_camera(const SpherePlane&, int cols, int rows, int col, int row);
// Whether the longitude range closes the circle (its span is 360 degrees).
bool sphere_wraps_longitude(const SpherePlane&);

// Byte size of one layer of `w` x `h` texels in `encoding`.
std::size_t layer_bytes(Encoding encoding, int w, int h);
// Throws Error (codes::limit) when the counts or sizes exceed the limits above; `what` names the
// source of the numbers in the message.
void check_limits(const std::string& file, int cols, int rows, int w, int h, int layers_per_view);

class LightField {
 public:
  LightField() = default;
  // A zero-filled light field (rgba8 or rgba32f are typical for building one).
  LightField(const Geometry& g, Content content, Encoding encoding, int width, int height);
  // One that borrows `bytes` (e.g. a .lsf payload, or an array of the caller) and keeps `owner` alive.
  LightField(const Geometry& g, Content content, Encoding encoding, int width, int height,
             std::shared_ptr<const void> owner, std::span<const std::byte> bytes);

  const Geometry& geometry() const { return geometry_; }
  Geometry& geometry() { return geometry_; }
  Content content() const { return content_; }
  Encoding encoding() const { return encoding_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int cols() const { return geometry_.cols; }
  int rows() const { return geometry_.rows; }
  int layers_per_view() const { return content_ == Content::ray_table ? 2 : 1; }
  int layer_count() const { return geometry_.view_count() * layers_per_view(); }
  int layer_index(int col, int row, int sublayer = 0) const {
    return (row * geometry_.cols + col) * layers_per_view() + sublayer;
  }
  bool empty() const { return bytes_.empty(); }

  std::size_t layer_bytes() const;
  // All layers, tightly packed in layer order.
  std::span<const std::byte> payload() const { return bytes_; }
  std::span<const std::byte> layer(int index) const;
  // Writable payload; only for light fields that own their (zero-filled) storage.
  std::span<std::byte> mutable_payload();

  // Texel (x, y) of a layer, y = 0 the top row: linear premultiplied colour (or the raw
  // ray-table value) as float, whatever the encoding. The CPU sampler's one access path.
  Rgba texel(int layer, int x, int y) const;

  // The whole payload as RGBA8, sRGB-encoded premultiplied-in-linear colour, for
  // GL_SRGB8_ALPHA8: the payload itself when the encoding is rgba8, else decoded once and cached.
  // Colour only.
  std::span<const std::uint8_t> rgba8() const;
  // The whole payload as linear premultiplied float RGBA (4 floats a texel): the payload itself
  // for rgba32f, else converted once and cached. Ray tables: the raw position/direction values.
  std::span<const float> rgba32f() const;

  // The same light field re-encoded (a copy). BC encodings compress with libsquish's cluster
  // fit, or with its range fit when `fast_bc` (about 8x faster, about 2.6 dB lower PSNR).
  LightField converted(Encoding encoding, const std::function<void(int, int)>& progress = {},
                       bool fast_bc = false) const;

  // Optional depth per view (docs/lightfield-format.md, "Depth"): for each view in view order,
  // width x height float32 values, image row 0 the top row, each the distance along that
  // camera's axis to what the pixel sees. NaN: unknown; +infinity: the pixel sees nothing.
  // Colour light fields only. Shared between copies, like the payload; kept by `converted`.
  bool has_depth() const { return depth_ != nullptr; }
  std::span<const float> depth() const;
  std::span<const float> view_depth(int view) const;
  // Throws Error (codes::depth_value) when `values` is not view_count x width x height values
  // accepted by check_depth_values (depth.h), or the light field is a ray table.
  void set_depth(std::vector<float> values, const std::string& source = "depth");
  void clear_depth() { depth_.reset(); }

 private:
  struct Cache;
  Geometry geometry_;
  Content content_ = Content::color;
  Encoding encoding_ = Encoding::rgba8;
  int width_ = 0, height_ = 0;
  std::shared_ptr<const void> owner_;
  std::span<const std::byte> bytes_;
  std::byte* writable_ = nullptr;
  std::shared_ptr<Cache> cache_;
  std::shared_ptr<const std::vector<float>> depth_;
};

}  // namespace lightshop::lightfield
