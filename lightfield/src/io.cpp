#include "lightshop/lightfield/io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include "image_decode.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/temporaries.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/cache.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/lsf.h"
#include "parallel.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace detail {

namespace {
[[noreturn]] void open_failed(const fs::path& path, std::string err) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(ErrorKind::io, codes::image_missing, path.string(), "no such file");
  if (fs::is_directory(path, ec))
    throw Error(ErrorKind::io, codes::io, path.string(), "is a folder, not an image");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(ErrorKind::io, codes::io, path.string(), "cannot open (permission?)");
  }
  if (err.empty()) err = "not an image format OpenImageIO reads";
  std::replace(err.begin(), err.end(), '\n', ' ');
  throw Error(ErrorKind::data, codes::image_corrupt, path.string(), "cannot decode: " + err);
}

// Only regular files are handed to the image decoders: a FIFO would block them, /dev/zero feed
// them for ever.
void require_regular(const fs::path& path) {
  if (input::has_nul(path.native()))
    throw Error(ErrorKind::io, codes::io, path.string(), "the name contains a NUL character");
  std::string problem = input::regular_file_problem(path);
  if (problem.empty()) return;
  if (problem == "no such file") throw Error(ErrorKind::io, codes::image_missing, path.string(), problem);
  throw Error(ErrorKind::io, codes::io, path.string(), problem);
}

// The claimed size against the file's: see kMaxPixelsPerFileByte.
void check_claimed_size(const fs::path& path, int w, int h) {
  std::error_code ec;
  std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec || w < 1 || h < 1) return;  // the caller's own checks report these
  const std::uint64_t pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  if (pixels / kMaxPixelsPerFileByte > bytes)
    throw Error(ErrorKind::data, codes::image_corrupt, path.string(),
                "claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels but has only " +
                    std::to_string(bytes) + " bytes (more than " + std::to_string(kMaxPixelsPerFileByte) +
                    " pixels per byte; no image format compresses that far)");
}
}  // namespace

ImageProbe probe_image(const fs::path& path) {
  require_regular(path);
  ImageProbe p;
  codec::Outcome done = codec::read(path, [&](const codec::Header& h) {
    check_claimed_size(path, h.width, h.height);
    p.width = h.width;
    p.height = h.height;
    p.channels = h.channels;
    p.eight_bit = h.sample == codec::Sample::u8;
    // Bounded: a hostile header cannot make the probe hold more than a line of text (a longer
    // one is kept cut, so that it is refused as malformed rather than taken for none).
    p.quilt_geometry = h.quilt_geometry.substr(0, 4097);
    return codec::Target{};
  });
  if (done.status == codec::Status::no_module) throw Error(ErrorKind::io, codes::io, path.string(), done.message);
  if (done.status != codec::Status::ok) open_failed(path, done.message);
  return p;
}

void decode_image(const fs::path& path, Encoding encoding, std::byte* dst, int expected_w,
                  int expected_h, std::optional<bool> premultiplied, bool color,
                  const std::string& what, const std::string& size_source) {
  require_regular(path);
  int w = 0, h = 0, nch = 0;
  bool float_file = false;
  // The samples as the file holds them, read once the header has passed the checks below.
  std::vector<std::uint8_t> raw8;
  std::vector<float> raw32;
  auto choose = [&](const codec::Header& spec) {
    check_claimed_size(path, spec.width, spec.height);
    w = spec.width, h = spec.height;
    const int file_nch = spec.channels;
    // Only the first four channels are read: an image cannot make us allocate for 64.
    nch = std::min(file_nch, 4);
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide || file_nch < 1 || spec.depth != 1)
      throw Error(ErrorKind::data, codes::image_size, path.string(),
                  what + ": unsupported image size " + std::to_string(w) + "x" + std::to_string(h) +
                      " with " + std::to_string(file_nch) + " channels");
    if ((expected_w && w != expected_w) || (expected_h && h != expected_h))
      throw Error(ErrorKind::data, codes::image_size, path.string(),
                  what + " is " + std::to_string(w) + "x" + std::to_string(h) + ", expected " +
                      std::to_string(expected_w) + "x" + std::to_string(expected_h) + " (as " +
                      size_source + ")");
    float_file = spec.sample == codec::Sample::f32 || spec.sample == codec::Sample::half ||
                 spec.sample == codec::Sample::f64;
    const std::size_t samples = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(nch);
    if (encoding == Encoding::rgba8) {
      if (!color) throw std::logic_error("ray tables are float");
      // RGBA files straight into `dst` (its size is the one just checked), converted in place.
      if (nch == 4 && expected_w && expected_h) return codec::Target{4, false, dst};
      raw8.resize(samples);
      return codec::Target{nch, false, raw8.data()};
    }
    raw32.resize(samples);
    return codec::Target{nch, true, raw32.data()};
  };
  codec::Outcome done = codec::read(path, choose);
  if (done.status == codec::Status::no_module) throw Error(ErrorKind::io, codes::io, path.string(), done.message);
  if (done.status == codec::Status::open_failed) open_failed(path, done.message);
  if (done.status != codec::Status::ok) {
    std::string err = done.message;
    std::replace(err.begin(), err.end(), '\n', ' ');
    throw Error(ErrorKind::data, codes::image_corrupt, path.string(),
                what + ": cannot decode: " + (err.empty() ? "read failed" : err));
  }
  const bool straight = premultiplied ? !*premultiplied : !float_file;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  // Which source channel feeds R, G, B, A (gray and gray+alpha expand; extra channels drop).
  int map[4] = {0, 1, 2, 3};
  if (nch <= 2) map[1] = map[2] = 0, map[3] = nch == 2 ? 1 : -1;
  else if (nch == 3) map[3] = -1;

  if (encoding == Encoding::rgba8 && nch == 3) {
    // Opaque: the stored form of an opaque pixel is its sRGB value, exactly.
    auto* out = reinterpret_cast<std::uint8_t*>(dst);
    for (std::size_t i = 0; i < n; ++i) {
      out[4 * i] = raw8[3 * i];
      out[4 * i + 1] = raw8[3 * i + 1];
      out[4 * i + 2] = raw8[3 * i + 2];
      out[4 * i + 3] = 255;
    }
  } else if (encoding == Encoding::rgba8) {
    auto* out = reinterpret_cast<std::uint8_t*>(dst);
    const std::uint8_t* in = raw8.empty() ? out : raw8.data();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* s = in + i * static_cast<std::size_t>(nch);
      std::uint8_t p[4] = {s[map[0]], s[map[1]], s[map[2]],
                           map[3] < 0 ? std::uint8_t{255} : s[map[3]]};
      std::uint8_t* o = out + 4 * i;
      // Opaque pixels (and stored-form files) need no conversion: the stored form of an
      // opaque pixel is its sRGB value, exactly.
      if (!straight || p[3] == 255) {
        std::memcpy(o, p, 4);
      } else if (p[3] == 0) {
        std::memset(o, 0, 4);
      } else {
        encode_premultiplied_srgb8(decode_straight_srgb8(p), o);
      }
    }
  } else {
    auto* out = reinterpret_cast<float*>(dst);
    for (std::size_t i = 0; i < n; ++i) {
      const float* s = raw32.data() + i * static_cast<std::size_t>(nch);
      float c[4] = {s[map[0]], s[map[1]], s[map[2]], map[3] < 0 ? 1.0f : s[map[3]]};
      if (color) {
        if (!float_file)
          for (int k = 0; k < 3; ++k) c[k] = srgb_to_linear(c[k]);
        if (straight)
          for (int k = 0; k < 3; ++k) c[k] *= c[3];
      }
      std::memcpy(out + 4 * i, c, sizeof c);
    }
  }
}

void write_rgba8_image(const fs::path& path, int w, int h, const std::uint8_t* rgba,
                       const std::vector<std::pair<std::string, std::string>>& attributes) {
  codec::WriteSpec spec;
  spec.width = w;
  spec.height = h;
  spec.channels = 4;
  spec.attributes.emplace_back("oiio:ColorSpace", "sRGB");
  // The pixels are straight alpha already: OpenImageIO must not divide them by alpha again.
  spec.int_attributes.emplace_back("oiio:UnassociatedAlpha", 1);
  spec.attributes.insert(spec.attributes.end(), attributes.begin(), attributes.end());
  spec.alpha_channel = 3;
  codec::Outcome done = codec::write(path, spec, rgba);
  if (done.status == codec::Status::no_writer)
    throw Error(ErrorKind::io, codes::image_write, path.string(), "cannot write this image format: " + done.message);
  if (done.status == codec::Status::no_module) throw Error(ErrorKind::io, codes::image_write, path.string(), done.message);
  if (done.status != codec::Status::ok)
    throw Error(ErrorKind::io, codes::image_write, path.string(), "cannot write: " + done.message);
}

void write_layer_image(const LightField& lf, int layer, const fs::path& path) {
  const int w = lf.width(), h = lf.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (lf.content() == Content::color) {
    std::vector<std::uint8_t> px(n * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        encode_straight_srgb8(lf.texel(layer, x, y), px.data() + 4 * (static_cast<std::size_t>(y) * w + x));
    write_rgba8_image(path, w, h, px.data());
    return;
  }
  std::vector<float> px(n * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgba c = lf.texel(layer, x, y);
      std::memcpy(px.data() + 4 * (static_cast<std::size_t>(y) * w + x), &c, 16);
    }
  codec::WriteSpec spec;
  spec.width = w;
  spec.height = h;
  spec.channels = 4;
  spec.sample = spec.pixels = codec::Sample::f32;
  spec.attributes.emplace_back("compression", "zip");
  codec::Outcome done = codec::write(path, spec, px.data());
  if (done.status == codec::Status::no_writer)
    throw Error(ErrorKind::io, codes::image_write, path.string(), "cannot write EXR");
  if (done.status == codec::Status::no_module) throw Error(ErrorKind::io, codes::image_write, path.string(), done.message);
  if (done.status != codec::Status::ok)
    throw Error(ErrorKind::io, codes::image_write, path.string(), "cannot write: " + done.message);
}

}  // namespace detail

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  std::error_code ec;
  // A folder, FIFO or device of that name would fail only at the rename (or be replaced by it),
  // after all the work; a symlink is followed (input::output_problem).
  if (std::string problem = input::output_problem(path); !problem.empty())
    throw Error(ErrorKind::io, codes::io, path.string(), problem);
  const fs::path destination = input::output_destination(path);
  // Removed on every way out but the rename, a signal's included.
  input::Temporary tmp(input::temporary_sibling(destination), input::TemporaryKind::file);
  write(tmp.path());
  fs::rename(tmp.path(), destination, ec);
  if (ec) throw Error(ErrorKind::io, codes::io, path.string(), "cannot write: " + ec.message());
  tmp.release();
}

ImageHeader read_image_header(const fs::path& path) {
  detail::ImageProbe p = detail::probe_image(path);
  return {p.width, p.height, p.channels, p.eight_bit};
}

std::vector<float> read_image_rgba(const fs::path& path, int& width, int& height,
                                   std::optional<bool> premultiplied, bool color) {
  detail::ImageProbe p = detail::probe_image(path);
  std::vector<float> out(static_cast<std::size_t>(p.width) * p.height * 4);
  detail::decode_image(path, Encoding::rgba32f, reinterpret_cast<std::byte*>(out.data()), p.width,
                       p.height, premultiplied, color, "image", "its header says");
  width = p.width;
  height = p.height;
  return out;
}

namespace detail {
LightField load_file_list(const std::vector<fs::path>& files, const Geometry& g, Content content,
                          std::optional<bool> premultiplied, const LoadOptions& options,
                          const std::string& source_name) {
  const bool color = content == Content::color;
  const int lpv = color ? 1 : 2;
  const int layers = g.view_count() * lpv;
  if (files.size() != static_cast<std::size_t>(layers)) throw std::logic_error("file list size");
  detail::ImageProbe first = detail::probe_image(files[0]);
  check_limits(files[0].string(), g.cols, g.rows, first.width, first.height, lpv);
  Encoding enc = color && first.eight_bit ? Encoding::rgba8 : Encoding::rgba32f;
  std::size_t total = layer_bytes(enc, first.width, first.height) * static_cast<std::size_t>(layers);
  long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0 && total > static_cast<std::size_t>(pages) * static_cast<std::size_t>(page))
    throw Error(ErrorKind::data, codes::limit, source_name,
                "the light field needs " + std::to_string(total >> 20) +
                    " MiB, more than this machine's memory");
  LightField lf(g, content, enc, first.width, first.height);
  auto payload = lf.mutable_payload();
  const std::size_t lb = lf.layer_bytes();
  const std::string size_source = files[0].filename().string() + " is";
  detail::parallel_for(
      layers, options.threads,
      [&](int l) {
        int view = l / lpv;
        std::string what = "view (col " + std::to_string(view % g.cols) + ", row " +
                           std::to_string(view / g.cols) + ")";
        detail::decode_image(files[static_cast<std::size_t>(l)], enc,
                             payload.data() + static_cast<std::size_t>(l) * lb, first.width,
                             first.height, premultiplied, color, what, size_source);
      },
      options.progress);
  return lf;
}
}  // namespace detail

LightField load_views(const fs::path& folder, const Manifest& m, const LoadOptions& options) {
  const Geometry& g = m.geometry;
  const int lpv = m.content == Content::color ? 1 : 2;
  const std::string manifest_name = (folder / "lightfield.toml").string();
  check_limits(manifest_name, g.cols, g.rows, 1, 1, lpv);
  const int layers = g.view_count() * lpv;
  // Every file must exist before anything is decoded or allocated: a manifest that names 10^6
  // views fails on the first missing one, fast.
  std::vector<fs::path> files(static_cast<std::size_t>(layers));
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      for (int s = 0; s < lpv; ++s) {
        fs::path f = folder / view_file_name(m, c, r, s);
        std::string problem = input::regular_file_problem(f);
        if (!problem.empty())
          throw Error(ErrorKind::io, problem == "no such file" ? codes::image_missing : codes::io, f.string(),
                      "view (col " + std::to_string(c) + ", row " + std::to_string(r) + ") " +
                          (problem == "no such file" ? std::string("is missing") : problem) + " (named by " +
                          manifest_name + ")");
        files[static_cast<std::size_t>((r * g.cols + c) * lpv + s)] = f;
      }
  std::vector<fs::path> depth_files;
  if (!m.depth.empty()) {
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c) {
        fs::path f = folder / depth_file_name(m, c, r);
        std::string problem = input::regular_file_problem(f);
        if (!problem.empty())
          throw Error(ErrorKind::io, problem == "no such file" ? codes::image_missing : codes::io, f.string(),
                      "depth map of view (col " + std::to_string(c) + ", row " + std::to_string(r) + ") " +
                          (problem == "no such file" ? std::string("is missing") : problem) + " (named by " +
                          manifest_name + ")");
        depth_files.push_back(f);
      }
  }
  LightField lf = detail::load_file_list(files, g, m.content, m.premultiplied, options, manifest_name);
  if (!depth_files.empty()) {
    const std::size_t n = static_cast<std::size_t>(lf.width()) * static_cast<std::size_t>(lf.height());
    std::vector<float> depth(n * depth_files.size());
    detail::parallel_for(static_cast<int>(depth_files.size()), options.threads, [&](int v) {
      const fs::path& f = depth_files[static_cast<std::size_t>(v)];
      DepthMap dm = read_depth_map(f, m.depth_scale, lf.width(), lf.height());
      check_depth_values(f.string(), dm.values, dm.width);
      std::copy(dm.values.begin(), dm.values.end(), depth.begin() + static_cast<std::ptrdiff_t>(n * v));
    });
    lf.set_depth(std::move(depth), manifest_name);
  }
  return lf;
}

LightField load_folder(const fs::path& folder, const LoadOptions& options) {
  fs::path mf = folder / "lightfield.toml";
  Manifest m = read_manifest(mf.string());
  return load_views(folder, m, options);
}

namespace {

// An import through the import cache: a hit maps the entry; a miss imports, then stores the
// result when the source did not change meanwhile (the key is taken again after the import).
LightField import_cached(const std::string& format, const fs::path& path, const LoadOptions& options) {
  ImportOptions io;
  io.progress = options.progress;
  io.threads = options.threads;
  const CacheSettings settings = options.cache ? cache_settings_from_environment() : CacheSettings{};
  if (settings.dir.empty()) return import_any(format, path, io).lightfield;
  bool settled = false;
  const std::optional<std::string> key = import_cache_key(format, path, settled);
  if (key) {
    if (std::optional<LightField> hit = cache_lookup(settings, *key)) return std::move(*hit);
  }
  LightField lf = import_any(format, path, io).lightfield;
  bool settled_after = false;
  if (key && settled && import_cache_key(format, path, settled_after) == key) cache_store(settings, *key, lf);
  return lf;
}

}  // namespace

LightField load(const fs::path& path, const LoadOptions& options) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw Error(ErrorKind::io, codes::io, path.string(), "no such file or folder");
  if (fs::is_regular_file(st) && is_lsf_path(path)) return load_lsf(path);
  if (!options.format.empty()) return import_cached(options.format, path, options);
  if (fs::is_directory(st)) {
    if (fs::exists(fs::symlink_status(path / "lightfield.toml", ec))) return load_folder(path, options);
    if (std::string detected = detect_format(path); !detected.empty()) return import_cached(detected, path, options);
    // Opening the folder distinguishes "unreadable" from "not a light field".
    fs::directory_iterator it(path, ec);
    if (ec)
      throw Error(ErrorKind::io, codes::io, path.string(), "cannot read the folder: " + ec.message());
    throw Error(ErrorKind::io, codes::io, path.string(),
                "no lightfield.toml here, and the file names are neither Stanford's nor "
                "HCI's; import the folder first (`lsfield import stanford|hci|quilt|grid`) "
                "or give its format");
  }
  if (fs::is_regular_file(st)) return load_lsf(path);  // not named .lsf: the magic decides
  throw Error(ErrorKind::io, codes::io, path.string(), "not a file or folder");
}

Manifest manifest_for(const LightField& lf) {
  Manifest m;
  m.geometry = lf.geometry();
  m.content = lf.content();
  if (lf.content() == Content::color) m.images = "view_{row:02}_{col:02}.png";
  else m.images = "ray_{row:02}_{col:02}_{layer}.exr";
  if (lf.cols() > 100 || lf.rows() > 100) {
    m.images = lf.content() == Content::color ? "view_{row:04}_{col:04}.png"
                                              : "ray_{row:04}_{col:04}_{layer}.exr";
  }
  if (lf.has_depth()) m.depth = lf.cols() > 100 || lf.rows() > 100 ? "depth_{row:04}_{col:04}.pfm" : "depth_{row:02}_{col:02}.pfm";
  return m;
}

void check_writable_geometry(const LightField& lf, const fs::path& path) {
  if (std::optional<GeometryProblem> problem = geometry_problem(lf.geometry()))
    throw Error(ErrorKind::data, codes::manifest_value, path.string(),
                "the light field's geometry cannot be written: " + problem->message);
}

void save_folder(const LightField& lf, const fs::path& folder, Manifest manifest,
                 const Progress& progress) {
  check_writable_geometry(lf, folder);
  Manifest m = manifest_for(lf);
  m.source = manifest.source;
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    bool ours = fs::exists(folder / "lightfield.toml", ec);
    bool empty = fs::is_directory(folder, ec) && fs::is_empty(folder, ec);
    if (!ours && !empty)
      throw Error(ErrorKind::io, codes::io, folder.string(),
                  "exists and is not a light-field folder; refusing to replace it");
  }
  // Hidden and named like a temporary file (input::temporary_sibling), removed on every way out
  // but the replacement, a signal's included.
  input::Temporary temporary(input::temporary_sibling(folder), input::TemporaryKind::folder);
  const fs::path& tmp = temporary.path();
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec) || ec)
    throw Error(ErrorKind::io, codes::io, tmp.string(), "cannot create the folder: " + ec.message());
  {
    detail::parallel_for(
        lf.layer_count(), 0,
        [&](int l) {
          int view = l / lf.layers_per_view();
          detail::write_layer_image(
              lf, l, tmp / view_file_name(m, view % lf.cols(), view / lf.cols(), l % lf.layers_per_view()));
        },
        progress);
    if (lf.has_depth())
      detail::parallel_for(lf.cols() * lf.rows(), 0, [&](int v) {
        write_pfm(tmp / depth_file_name(m, v % lf.cols(), v / lf.cols()), lf.width(), lf.height(), lf.view_depth(v));
      });
    std::ofstream out(tmp / "lightfield.toml", std::ios::binary);
    out << format_manifest(m);
    out.close();
    if (!out) throw Error(ErrorKind::io, codes::io, (tmp / "lightfield.toml").string(), "cannot write");
  }
  // The old folder, if any, is exchanged with the new one in one step: never missing.
  if (std::string failed = input::replace_folder(tmp, folder); !failed.empty())
    throw Error(ErrorKind::io, codes::io, folder.string(), "cannot create: " + failed);
  temporary.release();
}

void save(const LightField& lf, const fs::path& path, const Manifest& manifest,
          const Progress& progress) {
  if (path.extension() == ".lsf") save_lsf(lf, path, lf.encoding(), manifest, progress);
  else save_folder(lf, path, manifest, progress);
}

}  // namespace lightshop::lightfield
