#include "lightshop/lightfield/depth.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "lightshop/input/read_file.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/lightfield/io.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace {

[[noreturn]] void decode_failed(const fs::path& path, const std::string& why) {
  throw Error(ErrorKind::data, codes::depth_decode, path.string(), why);
}

void check_size(const fs::path& path, int w, int h, int expected_w, int expected_h) {
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw Error(ErrorKind::data, codes::limit, path.string(),
                "depth map size " + std::to_string(w) + "x" + std::to_string(h) + " outside 1.." +
                    std::to_string(kMaxImageSide));
  if ((expected_w && w != expected_w) || (expected_h && h != expected_h))
    throw Error(ErrorKind::data, codes::depth_size, path.string(),
                "depth map is " + std::to_string(w) + "x" + std::to_string(h) + ", the views are " +
                    std::to_string(expected_w) + "x" + std::to_string(expected_h));
}

// PFM (netpbm.sourceforge.net/doc/pfm.html): "Pf" or "PF", width, height, scale (negative:
// little-endian), each followed by white space; then the rows bottom-up.
DepthMap read_pfm(const fs::path& path, double scale, int expected_w, int expected_h) {
  std::error_code ec;
  const std::uintmax_t file_bytes = fs::file_size(path, ec);
  if (ec) throw Error(ErrorKind::io, codes::io, path.string(), "cannot read: " + ec.message());
  // The header is at most a few dozen bytes; read it first, the samples only once its size agrees
  // with the file's.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::io, codes::io, path.string(), "cannot open");
  char head[256] = {};
  in.read(head, sizeof head);
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  std::size_t i = 0;
  auto token = [&](const char* what) {
    while (i < got && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    // Comments (`#` to the end of the line), as the benchmark's reader skips them.
    while (i < got && head[i] == '#') {
      while (i < got && head[i] != '\n') ++i;
      while (i < got && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    }
    std::size_t start = i;
    while (i < got && !std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    if (i >= got || start == i) decode_failed(path, std::string("PFM header: missing ") + what);
    std::string t(head + start, i - start);
    ++i;  // exactly one white-space character
    return t;
  };
  std::string magic = token("identifier");
  if (magic != "Pf" && magic != "PF")
    decode_failed(path, "not a PFM file (identifier `" + magic.substr(0, 8) + "`)");
  const int channels = magic == "PF" ? 3 : 1;
  auto integer = [&](const char* what) {
    std::string t = token(what);
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string::npos)
      decode_failed(path, std::string("PFM header: bad ") + what + " `" + t.substr(0, 12) + "`");
    return std::atoi(t.c_str());
  };
  const int w = integer("width"), h = integer("height");
  std::string st = token("scale");
  char* end = nullptr;
  const double file_scale = std::strtod(st.c_str(), &end);
  if (end != st.c_str() + st.size() || !std::isfinite(file_scale) || file_scale == 0)
    decode_failed(path, "PFM header: bad scale `" + st.substr(0, 12) + "` (a non-zero number)");
  check_size(path, w, h, expected_w, expected_h);
  const std::uint64_t samples = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) * channels;
  if (file_bytes < i || file_bytes - i < samples * 4)
    decode_failed(path, "truncated: " + std::to_string(w) + "x" + std::to_string(h) + " samples need " +
                            std::to_string(samples * 4) + " bytes after the header, the file has " +
                            std::to_string(file_bytes > i ? file_bytes - i : 0));
  std::vector<float> raw(static_cast<std::size_t>(samples));
  in.clear();
  in.seekg(static_cast<std::streamoff>(i));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(samples * 4));
  if (static_cast<std::uint64_t>(in.gcount()) != samples * 4) decode_failed(path, "truncated while reading");
  if (file_scale > 0)  // big-endian samples
    for (float& f : raw) {
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      u = __builtin_bswap32(u);
      std::memcpy(&f, &u, 4);
    }
  DepthMap m;
  m.width = w;
  m.height = h;
  m.values.resize(static_cast<std::size_t>(w) * h);
  const double k = std::abs(file_scale) * scale;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.values[static_cast<std::size_t>(y) * w + x] =
          static_cast<float>(raw[(static_cast<std::size_t>(h - 1 - y) * w + x) * channels] * k);
  return m;
}

}  // namespace

void check_depth_values(const std::string& source, std::span<const float> values, int width) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    if (!(v < 0)) continue;  // NaN, +inf and non-negative numbers pass
    std::string where = width > 0 ? "pixel (" + std::to_string(i % static_cast<std::size_t>(width)) + ", " +
                                        std::to_string(i / static_cast<std::size_t>(width)) + ")"
                                  : "value " + std::to_string(i);
    throw Error(ErrorKind::data, codes::depth_value, source,
                "depth at " + where + " is " + (std::isinf(v) ? std::string("-inf") : std::to_string(v)) +
                    ": a depth is a distance along the camera's axis (>= 0; NaN unknown, inf nothing there)");
  }
}

DepthMap read_depth_map(const fs::path& path, double scale, int expected_w, int expected_h) {
  if (input::has_nul(path.native()))
    throw Error(ErrorKind::io, codes::io, path.string(), "the name contains a NUL character");
  if (std::string problem = input::regular_file_problem(path); !problem.empty())
    throw Error(ErrorKind::io, problem == "no such file" ? codes::image_missing : codes::io, path.string(),
                problem);
  if (!std::isfinite(scale) || scale <= 0)
    throw Error(ErrorKind::data, codes::depth_value, path.string(),
                "the depth scale must be a positive number");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pfm") return read_pfm(path, scale, expected_w, expected_h);
  DepthMap m;
  bool sixteen = false;
  codec::Outcome done = codec::read(path, [&](const codec::Header& h) {
    check_size(path, h.width, h.height, expected_w, expected_h);
    if (h.depth != 1 || h.channels < 1) decode_failed(path, "not a 2D image");
    if (h.sample == codec::Sample::u8)
      decode_failed(path, "8-bit samples cannot hold a depth map (use PFM, float EXR or 16-bit PNG)");
    if (h.sample != codec::Sample::u16 && h.sample != codec::Sample::half && h.sample != codec::Sample::f32 &&
        h.sample != codec::Sample::f64)
      decode_failed(path, "unsupported sample type for a depth map (PFM, float EXR or 16-bit PNG)");
    sixteen = h.sample == codec::Sample::u16;
    m.width = h.width;
    m.height = h.height;
    m.values.resize(static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.height));
    return codec::Target{1, true, m.values.data()};
  });
  if (done.status == codec::Status::no_module)
    throw Error(ErrorKind::io, codes::io, path.string(), done.message);
  if (done.status != codec::Status::ok) {
    std::string err = done.message;
    std::replace(err.begin(), err.end(), '\n', ' ');
    decode_failed(path, "cannot decode a depth map: " + (err.empty() ? std::string("read failed") : err));
  }
  // 16-bit samples arrive normalised (v / 65535): the map holds the integer times the scale.
  const double k = sixteen ? 65535.0 * scale : scale;
  for (float& v : m.values) v = static_cast<float>(sixteen ? std::round(v * 65535.0) * scale : v * k);
  return m;
}

void write_pfm(const fs::path& path, int width, int height, std::span<const float> values) {
  if (values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::logic_error("write_pfm: size");
  std::string bytes = "Pf\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1\n";
  const std::size_t head = bytes.size();
  bytes.resize(head + values.size() * 4);
  for (int y = 0; y < height; ++y)
    std::memcpy(bytes.data() + head + static_cast<std::size_t>(y) * width * 4,
                values.data() + static_cast<std::size_t>(height - 1 - y) * width,
                static_cast<std::size_t>(width) * 4);
  if (std::string problem = input::write_file_atomically(path, bytes); !problem.empty())
    throw Error(ErrorKind::io, codes::io, path.string(), "cannot write: " + problem);
}

DisparityGeometry disparity_geometry(const Geometry& g, int width, int height) {
  if (g.parameterization != Parameterization::two_plane)
    throw Error(ErrorKind::data, codes::depth_estimate, "",
                "disparity needs a two-plane light field (this one is sphere-plane)");
  if (g.cols < 2 && g.rows < 2)
    throw Error(ErrorKind::data, codes::depth_estimate, "", "disparity needs more than one view");
  const TwoPlane& t = g.two_plane;
  DisparityGeometry dg;
  dg.plane_distance = std::abs(t.uv_z - t.st_z);
  const double px = (t.st_max.x - t.st_min.x) / width, py = (t.st_max.y - t.st_min.y) / height;
  const double du = g.cols > 1 ? (t.uv_max.x - t.uv_min.x) / (g.cols - 1) : 0;
  const double dv = g.rows > 1 ? (t.uv_max.y - t.uv_min.y) / (g.rows - 1) : 0;
  if (g.cols > 1) {
    dg.step_over_pixel = du / px;
    dg.row_ratio = (dv / py) / (du / px);
  } else {
    dg.step_over_pixel = dv / py;
    dg.row_ratio = 1;
  }
  return dg;
}

double depth_from_disparity(const DisparityGeometry& dg, double disparity) {
  const double denom = 1 + disparity / dg.step_over_pixel;
  if (denom == 0) return std::numeric_limits<double>::infinity();
  return dg.plane_distance / denom;
}

double disparity_from_depth(const DisparityGeometry& dg, double depth) {
  if (std::isinf(depth)) return -dg.step_over_pixel;
  return (dg.plane_distance / depth - 1) * dg.step_over_pixel;
}

}  // namespace lightshop::lightfield
