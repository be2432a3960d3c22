#include "lightshop/lightfield/lightfield.h"

#include <squish.h>

#include <cmath>
#include <cstring>
#include <mutex>

#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "parallel.h"

namespace lightshop::lightfield {

const char* to_string(Parameterization p) {
  return p == Parameterization::two_plane ? "two-plane" : "sphere-plane";
}
const char* to_string(Content c) {
  return modes::name(c).data();  // the table's texts are string literals
}
const char* to_string(Encoding e) {
  switch (e) {
    case Encoding::rgba8:
      return "rgba8";
    case Encoding::bc1:
      return "bc1";
    case Encoding::bc3:
      return "bc3";
    case Encoding::rgba16f:
      return "rgba16f";
    case Encoding::rgba32f:
      return "rgba32f";
  }
  return "?";
}
bool parse_encoding(const std::string& text, Encoding& out) {
  for (Encoding e : {Encoding::rgba8, Encoding::bc1, Encoding::bc3, Encoding::rgba16f, Encoding::rgba32f}) {
    if (text == to_string(e)) {
      out = e;
      return true;
    }
  }
  return false;
}

std::size_t layer_bytes(Encoding e, int w, int h) {
  auto W = static_cast<std::size_t>(w), H = static_cast<std::size_t>(h);
  switch (e) {
    case Encoding::rgba8:
      return W * H * 4;
    case Encoding::bc1:
      return ((W + 3) / 4) * ((H + 3) / 4) * 8;
    case Encoding::bc3:
      return ((W + 3) / 4) * ((H + 3) / 4) * 16;
    case Encoding::rgba16f:
      return W * H * 8;
    case Encoding::rgba32f:
      return W * H * 16;
  }
  return 0;
}

void check_limits(const std::string& file, int cols, int rows, int w, int h, int layers_per_view) {
  auto fail = [&](const std::string& m) { throw Error(ErrorKind::data, codes::limit, file, m); };
  if (std::string problem = view_count_problem(cols, rows, layers_per_view); !problem.empty()) fail(problem);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    fail("image size " + std::to_string(w) + "x" + std::to_string(h) + " outside 1.." +
         std::to_string(kMaxImageSide));
}

bool sphere_wraps_longitude(const SpherePlane& s) {
  return std::abs(std::abs(s.longitude.y - s.longitude.x) - 360.0) < 1e-9;
}

SphereCamera sphere_camera(const SpherePlane& s, int cols, int rows, int col, int row) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  double lon_step = sphere_wraps_longitude(s) ? (s.longitude.y - s.longitude.x) / cols
                    : cols > 1                ? (s.longitude.y - s.longitude.x) / (cols - 1)
                                              : 0;
  double lat_step = rows > 1 ? (s.latitude.y - s.latitude.x) / (rows - 1) : 0;
  double lon = (s.longitude.x + col * lon_step) * kDeg;
  double lat = (rows > 1 ? s.latitude.y - row * lat_step : 0.5 * (s.latitude.x + s.latitude.y)) * kDeg;
  Vec3 n{std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)};
  SphereCamera c;
  c.position = {s.center.x + s.radius * n.x, s.center.y + s.radius * n.y, s.center.z + s.radius * n.z};
  c.forward = {-n.x, -n.y, -n.z};
  // The longitude tangent is defined at the poles too, unlike cross(forward, y).
  c.right = {std::cos(lon), 0, -std::sin(lon)};
  // up = right x forward
  c.up = {c.right.y * c.forward.z - c.right.z * c.forward.y,
          c.right.z * c.forward.x - c.right.x * c.forward.z,
          c.right.x * c.forward.y - c.right.y * c.forward.x};
  return c;
}

struct LightField::Cache {
  std::once_flag rgba8_once, float_once;
  std::vector<std::uint8_t> rgba8;
  std::vector<float> rgba32f;
};

LightField::LightField(const Geometry& g, Content content, Encoding encoding, int width, int height)
    : geometry_(g), content_(content), encoding_(encoding), width_(width), height_(height) {
  std::size_t total =
      lightfield::layer_bytes(encoding, width, height) * static_cast<std::size_t>(layer_count());
  auto storage = std::shared_ptr<std::byte[]>(new std::byte[total]());
  writable_ = storage.get();
  bytes_ = {storage.get(), total};
  owner_ = storage;
  cache_ = std::make_shared<Cache>();
}

LightField::LightField(const Geometry& g, Content content, Encoding encoding, int width, int height,
                       std::shared_ptr<const void> owner, std::span<const std::byte> bytes)
    : geometry_(g),
      content_(content),
      encoding_(encoding),
      width_(width),
      height_(height),
      owner_(std::move(owner)),
      bytes_(bytes),
      cache_(std::make_shared<Cache>()) {}

std::size_t LightField::layer_bytes() const {
  return lightfield::layer_bytes(encoding_, width_, height_);
}

std::span<const std::byte> LightField::layer(int index) const {
  std::size_t n = layer_bytes();
  return bytes_.subspan(static_cast<std::size_t>(index) * n, n);
}

std::span<std::byte> LightField::mutable_payload() {
  if (!writable_) throw std::logic_error("light field payload is read-only");
  return {writable_, bytes_.size()};
}

namespace {
std::uint16_t load_u16(const std::byte* p) {
  std::uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

Rgba bc_texel(const std::byte* layer, int w, int x, int y, bool bc1) {
  int bw = (w + 3) / 4;
  std::size_t block = static_cast<std::size_t>(y / 4) * bw + static_cast<std::size_t>(x / 4);
  const std::byte* b = layer + block * (bc1 ? 8 : 16);
  std::uint8_t rgba[64];
  squish::Decompress(rgba, b, bc1 ? squish::kDxt1 : squish::kDxt5);
  return decode_premultiplied_srgb8(rgba + 4 * ((y % 4) * 4 + (x % 4)));
}
}  // namespace

Rgba LightField::texel(int layer_index, int x, int y) const {
  const std::byte* base = bytes_.data() + static_cast<std::size_t>(layer_index) * layer_bytes();
  std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  switch (encoding_) {
    case Encoding::rgba8:
      return decode_premultiplied_srgb8(reinterpret_cast<const std::uint8_t*>(base + 4 * i));
    case Encoding::bc1:
      return bc_texel(base, width_, x, y, true);
    case Encoding::bc3:
      return bc_texel(base, width_, x, y, false);
    case Encoding::rgba16f: {
      const std::byte* p = base + 8 * i;
      return {half_to_float(load_u16(p)), half_to_float(load_u16(p + 2)), half_to_float(load_u16(p + 4)),
              half_to_float(load_u16(p + 6))};
    }
    case Encoding::rgba32f: {
      Rgba c;
      std::memcpy(&c, base + 16 * i, 16);
      return c;
    }
  }
  return {};
}

std::span<const std::uint8_t> LightField::rgba8() const {
  if (encoding_ == Encoding::rgba8)
    return {reinterpret_cast<const std::uint8_t*>(bytes_.data()), bytes_.size()};
  if (content_ != Content::color) throw std::logic_error("rgba8() of a ray table");
  std::call_once(cache_->rgba8_once, [&] {
    LightField c = converted(Encoding::rgba8);
    auto p = c.payload();
    cache_->rgba8.assign(reinterpret_cast<const std::uint8_t*>(p.data()),
                         reinterpret_cast<const std::uint8_t*>(p.data()) + p.size());
  });
  return cache_->rgba8;
}

std::span<const float> LightField::rgba32f() const {
  if (encoding_ == Encoding::rgba32f)
    return {reinterpret_cast<const float*>(bytes_.data()), bytes_.size() / sizeof(float)};
  std::call_once(cache_->float_once, [&] {
    LightField c = converted(Encoding::rgba32f);
    auto p = c.payload();
    cache_->rgba32f.resize(p.size() / sizeof(float));
    std::memcpy(cache_->rgba32f.data(), p.data(), p.size());
  });
  return cache_->rgba32f;
}

LightField LightField::converted(Encoding target, const std::function<void(int, int)>& progress,
                                 bool fast_bc) const {
  if (content_ == Content::ray_table && !(target == Encoding::rgba16f || target == Encoding::rgba32f))
    throw Error(
        ErrorKind::data, codes::usage, "",
        std::string("ray tables need a float encoding (rgba16f or rgba32f), not ") + to_string(target));
  LightField out(geometry_, content_, target, width_, height_);
  out.depth_ = depth_;
  if (target == encoding_) {
    std::memcpy(out.writable_, bytes_.data(), bytes_.size());
    return out;
  }
  const int w = width_, h = height_;
  const std::size_t out_layer = out.layer_bytes();
  const int fit = fast_bc ? squish::kColourRangeFit : squish::kColourClusterFit;
  detail::parallel_for(
      layer_count(), 0,
      [&](int l) {
        std::byte* dst = out.writable_ + static_cast<std::size_t>(l) * out_layer;
        // Fast paths that need no float round trip.
        if (encoding_ == Encoding::rgba8 && (target == Encoding::bc1 || target == Encoding::bc3)) {
          squish::CompressImage(reinterpret_cast<const squish::u8*>(layer(l).data()), w, h, dst,
                                (target == Encoding::bc1 ? squish::kDxt1 : squish::kDxt5) | fit);
          return;
        }
        if ((encoding_ == Encoding::bc1 || encoding_ == Encoding::bc3) && target == Encoding::rgba8) {
          squish::DecompressImage(reinterpret_cast<squish::u8*>(dst), w, h, layer(l).data(),
                                  encoding_ == Encoding::bc1 ? squish::kDxt1 : squish::kDxt5);
          return;
        }
        std::vector<std::uint8_t> rgba8_scratch;
        if (target == Encoding::bc1 || target == Encoding::bc3)
          rgba8_scratch.resize(static_cast<std::size_t>(w) * h * 4);
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            Rgba c = texel(l, x, y);
            std::size_t i = static_cast<std::size_t>(y) * w + x;
            switch (target) {
              case Encoding::rgba8:
                encode_premultiplied_srgb8(c, reinterpret_cast<std::uint8_t*>(dst + 4 * i));
                break;
              case Encoding::bc1:
              case Encoding::bc3:
                encode_premultiplied_srgb8(c, rgba8_scratch.data() + 4 * i);
                break;
              case Encoding::rgba16f: {
                std::uint16_t hv[4] = {float_to_half(c.r), float_to_half(c.g), float_to_half(c.b),
                                       float_to_half(c.a)};
                std::memcpy(dst + 8 * i, hv, 8);
                break;
              }
              case Encoding::rgba32f:
                std::memcpy(dst + 16 * i, &c, 16);
                break;
            }
          }
        }
        if (!rgba8_scratch.empty())
          squish::CompressImage(rgba8_scratch.data(), w, h, dst,
                                (target == Encoding::bc1 ? squish::kDxt1 : squish::kDxt5) | fit);
      },
      progress);
  return out;
}

std::span<const float> LightField::depth() const {
  if (!depth_) return {};
  return *depth_;
}

std::span<const float> LightField::view_depth(int view) const {
  if (!depth_ || view < 0 || view >= geometry_.view_count()) return {};
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  return std::span<const float>(*depth_).subspan(static_cast<std::size_t>(view) * n, n);
}

void LightField::set_depth(std::vector<float> values, const std::string& source) {
  if (content_ != Content::color)
    throw Error(ErrorKind::data, codes::depth_value, source, "a ray table carries no depth");
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                        static_cast<std::size_t>(geometry_.view_count());
  if (values.size() != n)
    throw Error(ErrorKind::data, codes::depth_size, source,
                std::to_string(values.size()) + " depth values for " + std::to_string(n) + " pixels");
  check_depth_values(source, values);
  depth_ = std::make_shared<const std::vector<float>>(std::move(values));
}

}  // namespace lightshop::lightfield
