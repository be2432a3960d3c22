// `lsfield import rgbd` (docs/depth.md, "RGB-D in"): a photo and its depth map, reprojected into
// a two-plane light field by forward warping, one view at a time.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "image_decode.h"
#include "import_text.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/lightfield/import.h"
#include "parallel.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace {

using import_detail::kPi;
using import_detail::num;

[[noreturn]] void usage(const fs::path& src, const std::string& message) {
  throw Error(ErrorKind::io, codes::usage, src.string(), message);
}

void check_options(const fs::path& src, const RgbdOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.near_depth) || !positive(o.far_depth) || !(o.far_depth > o.near_depth))
    usage(src, "the depth range needs 0 < near < far, both finite (found near " + num(o.near_depth) +
                   ", far " + num(o.far_depth) + ")");
  if (!(o.fov_degrees > 0 && o.fov_degrees < 180))
    usage(src, "the field of view must lie between 0 and 180 degrees");
  if (o.focus && !positive(*o.focus)) usage(src, "the focus distance must be a positive number");
  if (!std::isfinite(o.baseline) || o.baseline < 0 || ((o.cols > 1 || o.rows > 1) && !(o.baseline > 0)))
    usage(src, "the baseline must be a positive number (it may be 0 for a single view only)");
}

// The grey samples of a depth image's first channel, columns [x0, x0 + w) of each row, as
// 0..1 (integer samples over their maximum; float samples as they are, which must lie in 0..1).
std::vector<float> read_grey(const fs::path& path, int x0, int w, int h, int file_w) {
  std::vector<float> grey(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  std::vector<std::uint8_t> raw8;
  std::vector<float> raw32;
  bool eight = false, integer = false;
  codec::Outcome done = codec::read(path, [&](const codec::Header& header) {
    // The probe has checked the size; a file that changed since is refused rather than trusted.
    if (header.width != file_w || header.height != h || header.channels < 1 || header.depth != 1)
      throw Error(ErrorKind::data, codes::image_corrupt, path.string(), "changed while it was read");
    eight = header.sample == codec::Sample::u8;
    integer = eight || header.sample == codec::Sample::u16;
    const std::size_t n = static_cast<std::size_t>(file_w) * static_cast<std::size_t>(h);
    if (eight) {
      raw8.resize(n);
      return codec::Target{1, false, raw8.data()};
    }
    raw32.resize(n);
    return codec::Target{1, true, raw32.data()};
  });
  if (done.status == codec::Status::no_module)
    throw Error(ErrorKind::io, codes::io, path.string(), done.message);
  if (done.status != codec::Status::ok)
    throw Error(ErrorKind::data, codes::image_corrupt, path.string(),
                "cannot decode the depth map" + (done.message.empty() ? std::string() : ": " + done.message));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t from = static_cast<std::size_t>(y) * file_w + x0 + x;
      float g = eight ? raw8[from] / 255.0f : raw32[from];
      // OpenImageIO hands 16-bit samples over as v / 65535; only float files can leave 0..1.
      if (!integer && !(g >= 0 && g <= 1))
        throw Error(ErrorKind::data, codes::depth_value, path.string(),
                    "depth grey " + num(g) + " at pixel (" + std::to_string(x0 + x) + ", " +
                        std::to_string(y) + ") is outside 0..1 (white near, black far)");
      grey[static_cast<std::size_t>(y) * w + x] = std::clamp(g, 0.0f, 1.0f);
    }
  return grey;
}

}  // namespace

bool rgbd_depth_curve_linear(const std::string& name) {
  if (name == "inverse") return false;
  if (name == "linear") return true;
  throw Error(ErrorKind::io, codes::usage, "",
              "the depth curve is `inverse` or `linear`, not `" + name + "`");
}

Imported import_rgbd(const fs::path& src, const ImportOptions& options) {
  const RgbdOptions& o = options.rgbd;
  check_options(src, o);
  const detail::ImageProbe photo = detail::probe_image(src);
  const bool side_by_side = o.depth.empty();
  int w = photo.width, h = photo.height;
  if (side_by_side) {
    if (photo.width % 2 != 0)
      throw Error(
          ErrorKind::data, codes::import_rgbd, src.string(),
          "is " + std::to_string(photo.width) +
              " pixels wide: a side-by-side RGB-D photo has colour on the "
              "left half and depth on the right, so its width is even (or give the depth map with --depth)");
    w = photo.width / 2;
  } else {
    const detail::ImageProbe d = detail::probe_image(o.depth);
    if (d.width != w || d.height != h)
      throw Error(ErrorKind::data, codes::depth_size, o.depth.string(),
                  "the depth map is " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                      ", the photo " + src.string() + " " + std::to_string(w) + "x" + std::to_string(h));
  }
  check_limits(src.string(), o.cols, o.rows, w, h, 1);
  const int views = o.cols * o.rows;
  const Encoding enc = photo.eight_bit ? Encoding::rgba8 : Encoding::rgba32f;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::size_t file_pixels =
      static_cast<std::size_t>(photo.width) * static_cast<std::size_t>(photo.height);
  {
    // The views and their depth, the decoded photo (float RGBA and a grey), one z-buffer a thread.
    const int threads = detail::thread_count(options.threads, views);
    const double total = static_cast<double>(layer_bytes(enc, w, h) + n * 4) * views +
                         static_cast<double>(file_pixels) * 20 + static_cast<double>(n) * 8 +
                         static_cast<double>(n) * 4 * threads;
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 && total > static_cast<double>(pages) * static_cast<double>(page))
      throw Error(ErrorKind::data, codes::limit, src.string(),
                  std::to_string(o.cols) + "x" + std::to_string(o.rows) + " views of " + std::to_string(w) +
                      "x" + std::to_string(h) + " need " +
                      std::to_string(static_cast<long long>(total / (1 << 20))) +
                      " MiB, more than this machine's memory");
  }

  // The photo as linear premultiplied float, and its depth grey.
  std::vector<float> colour(n * 4);
  std::vector<float> grey;
  {
    std::vector<float> whole(file_pixels * 4);
    detail::decode_image(src, Encoding::rgba32f, reinterpret_cast<std::byte*>(whole.data()), photo.width,
                         photo.height, std::nullopt, true, "photo", "its header says");
    for (int y = 0; y < h; ++y)
      std::memcpy(colour.data() + static_cast<std::size_t>(y) * w * 4,
                  whole.data() + static_cast<std::size_t>(y) * photo.width * 4,
                  static_cast<std::size_t>(w) * 16);
    grey = side_by_side ? read_grey(src, w, w, h, photo.width) : read_grey(o.depth, 0, w, h, w);
  }

  // Geometry: the photo's camera at the origin, the middle of the camera rectangle; the st plane
  // at the focus distance, as wide as the field of view.
  const double inv_near = 1 / o.near_depth, inv_far = 1 / o.far_depth;
  auto depth_of = [&](double g) {
    return o.linear ? o.far_depth + g * (o.near_depth - o.far_depth)
                    : 1 / (inv_far + g * (inv_near - inv_far));
  };
  const double focus = o.focus ? *o.focus : depth_of(0.5);
  Geometry g;
  g.cols = o.cols;
  g.rows = o.rows;
  TwoPlane& t = g.two_plane;
  const double half_u = o.cols > 1 ? o.baseline / 2 : 0, half_v = o.rows > 1 ? o.baseline / 2 : 0;
  t.uv_min = {-half_u, -half_v};
  t.uv_max = {half_u, half_v};
  t.uv_z = 0;
  const double half_w = focus * std::tan(o.fov_degrees / 2 * kPi / 180);
  const double half_h = half_w * h / w;
  t.st_min = {-half_w, -half_h};
  t.st_max = {half_w, half_h};
  t.st_z = -focus;
  const double pixel = 2 * half_w / w;  // the st plane's pixel size (square pixels)

  // Per pixel: depth and parallax q = focus / depth - 1 (a pixel moves by -q · Δu / pixel
  // columns and q · Δv / pixel rows for a camera moved by Δu, Δv); q is NaN where alpha is 0.
  std::vector<float> depth(n), q(n);
  for (std::size_t i = 0; i < n; ++i) {
    depth[i] = static_cast<float>(depth_of(grey[i]));
    q[i] = colour[i * 4 + 3] > 0 ? static_cast<float>(focus / depth[i] - 1)
                                 : std::numeric_limits<float>::quiet_NaN();
  }
  grey = {};

  LightField lf(g, Content::color, enc, w, h);
  auto payload = lf.mutable_payload();
  const std::size_t lb = lf.layer_bytes();
  std::vector<float> view_depth(n * static_cast<std::size_t>(views), std::numeric_limits<float>::infinity());
  const float inf = std::numeric_limits<float>::infinity();

  detail::parallel_for(
      views, options.threads,
      [&](int view) {
        const int col = view % o.cols, row = view / o.cols;
        const double u = o.cols > 1 ? t.uv_min.x + col * (t.uv_max.x - t.uv_min.x) / (o.cols - 1) : 0;
        const double v = o.rows > 1 ? t.uv_max.y - row * (t.uv_max.y - t.uv_min.y) / (o.rows - 1) : 0;
        const float ax = static_cast<float>(-u / pixel), by = static_cast<float>(v / pixel);
        // Neighbours whose shifts differ by at most a pixel in this view are one surface: their
        // splats share corners (no cracks); beyond that the gap is a disocclusion, left a hole.
        const float reach = std::max(std::abs(ax), std::abs(by));
        const float tau = reach > 0 ? 1 / reach : inf;
        float* zbuf = view_depth.data() + static_cast<std::size_t>(view) * n;
        std::vector<float> out(n * 4, 0.0f);
        auto qat = [&](int x, int y) { return q[static_cast<std::size_t>(y) * w + x]; };
        auto same = [&](float a, float b) { return !std::isnan(b) && std::abs(a - b) <= tau; };
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const float qs = qat(x, y);
            if (std::isnan(qs)) continue;
            // The four corners' parallax: the mean over the pixels sharing the corner that are
            // this surface.
            float lo_x = inf, hi_x = -inf, lo_y = inf, hi_y = -inf;
            for (int cy = 0; cy < 2; ++cy)
              for (int cx = 0; cx < 2; ++cx) {
                float sum = 0;
                int count = 0;
                for (int ny = y - 1 + cy; ny <= y + cy; ++ny)
                  for (int nx = x - 1 + cx; nx <= x + cx; ++nx) {
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const float qn = qat(nx, ny);
                    if (same(qs, qn)) sum += qn, ++count;
                  }
                const float qc = sum / static_cast<float>(count);  // count >= 1: the pixel itself
                const float X = static_cast<float>(x) - 0.5f + static_cast<float>(cx) + ax * qc;
                const float Y = static_cast<float>(y) - 0.5f + static_cast<float>(cy) + by * qc;
                lo_x = std::min(lo_x, X), hi_x = std::max(hi_x, X);
                lo_y = std::min(lo_y, Y), hi_y = std::max(hi_y, Y);
              }
            // Target pixels whose centres lie in [lo, hi).
            const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x))),
                      x1 = std::min(w, static_cast<int>(std::ceil(hi_x)));
            const int y0 = std::max(0, static_cast<int>(std::ceil(lo_y))),
                      y1 = std::min(h, static_cast<int>(std::ceil(hi_y)));
            const float z = depth[static_cast<std::size_t>(y) * w + x];
            for (int ty = y0; ty < y1; ++ty)
              for (int tx = x0; tx < x1; ++tx) {
                const std::size_t ti = static_cast<std::size_t>(ty) * w + tx;
                if (!(z < zbuf[ti])) continue;  // nearer wins; the first of equals
                zbuf[ti] = z;
                // The colour: the photo at the point this target pixel came from, bilinear over
                // the neighbours that are this surface (never across a depth edge).
                const float sx = static_cast<float>(tx) - ax * qs, sy = static_cast<float>(ty) - by * qs;
                const int bx = static_cast<int>(std::floor(sx)), by0 = static_cast<int>(std::floor(sy));
                const float fx = sx - static_cast<float>(bx), fy = sy - static_cast<float>(by0);
                float acc[4] = {0, 0, 0, 0}, wsum = 0;
                for (int j = 0; j < 2; ++j)
                  for (int i = 0; i < 2; ++i) {
                    const int nx = bx + i, ny = by0 + j;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h || !same(qs, qat(nx, ny))) continue;
                    const float wt = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
                    if (wt <= 0) continue;
                    const float* c = colour.data() + (static_cast<std::size_t>(ny) * w + nx) * 4;
                    for (int k = 0; k < 4; ++k) acc[k] += wt * c[k];
                    wsum += wt;
                  }
                float* dst = out.data() + ti * 4;
                if (wsum > 1e-6f) {
                  for (int k = 0; k < 4; ++k) dst[k] = acc[k] / wsum;
                } else {
                  std::memcpy(dst, colour.data() + (static_cast<std::size_t>(y) * w + x) * 4, 16);
                }
              }
          }
        std::byte* layer = payload.data() + static_cast<std::size_t>(view) * lb;
        if (enc == Encoding::rgba8) {
          auto* bytes = reinterpret_cast<std::uint8_t*>(layer);
          for (std::size_t i = 0; i < n; ++i)
            encode_premultiplied_srgb8({out[i * 4], out[i * 4 + 1], out[i * 4 + 2], out[i * 4 + 3]},
                                       bytes + i * 4);
        } else {
          std::memcpy(layer, out.data(), lb);
        }
      },
      options.progress);

  Imported result;
  result.lightfield = std::move(lf);
  result.lightfield.set_depth(std::move(view_depth), src.string());
  result.manifest.geometry = g;
  result.manifest.source = {
      {"format", "rgbd"},
      {"photo", src.filename().string()},
      {"depth", side_by_side ? std::string("right half of the photo") : o.depth.filename().string()},
      {"near", num(o.near_depth)},
      {"far", num(o.far_depth)},
      {"depth_curve", o.linear ? "linear" : "inverse"},
      {"focus", num(focus)},
      {"fov_degrees", num(o.fov_degrees)},
      {"baseline", num(o.baseline)}};
  return result;
}

}  // namespace lightshop::lightfield
