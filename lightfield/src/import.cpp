#include "lightshop/lightfield/import.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "image_decode.h"
#include "lightshop/input/read_file.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "import_text.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace {

using import_detail::kPi;
using import_detail::num;

// The regular files of a folder, sorted by name; io errors name the folder.
std::vector<fs::path> list_folder(const fs::path& src) {
  std::error_code ec;
  if (!fs::exists(src, ec)) throw Error(ErrorKind::io, codes::io, src.string(), "no such folder");
  if (!fs::is_directory(src, ec)) throw Error(ErrorKind::io, codes::io, src.string(), "is not a folder");
  std::vector<fs::path> out;
  fs::directory_iterator it(src, ec);
  if (ec) throw Error(ErrorKind::io, codes::io, src.string(), "cannot read the folder: " + ec.message());
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) throw Error(ErrorKind::io, codes::io, src.string(), "cannot read the folder: " + ec.message());
    std::error_code ec2;
    if (it->is_regular_file(ec2)) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool is_image_name(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".exr" || e == ".tif" || e == ".tiff";
}

// Least-squares line y = a + b x.
void fit_line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b) {
  double n = static_cast<double>(x.size()), sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  double den = n * sxx - sx * sx;
  b = den != 0 ? (n * sxy - sx * sy) / den : 0;
  a = (sy - b * sx) / n;
}

Geometry default_two_plane(int cols, int rows, int w, int h) {
  Geometry g;
  g.cols = cols;
  g.rows = rows;
  double aspect = static_cast<double>(h) / w;
  g.two_plane.st_min = {-1, -aspect};
  g.two_plane.st_max = {1, aspect};
  return g;
}

// Splits one decoded image into tiles. `tile_origin(i, x, y)` gives tile i's top-left pixel.
template <typename Origin>
LightField split_tiles(const fs::path& src, const Geometry& g, int tw, int th, int count, Origin origin) {
  detail::ImageProbe p = detail::probe_image(src);
  check_limits(src.string(), g.cols, g.rows, tw, th, 1);
  Encoding enc = p.eight_bit ? Encoding::rgba8 : Encoding::rgba32f;
  std::size_t bpp = enc == Encoding::rgba8 ? 4 : 16;
  std::vector<std::byte> whole(static_cast<std::size_t>(p.width) * p.height * bpp);
  detail::decode_image(src, enc, whole.data(), p.width, p.height, std::nullopt, true, "image", "its header says");
  LightField lf(g, Content::color, enc, tw, th);
  auto out = lf.mutable_payload();
  for (int i = 0; i < count; ++i) {
    int x0, y0;
    origin(i, x0, y0);
    std::byte* dst = out.data() + static_cast<std::size_t>(i) * lf.layer_bytes();
    for (int y = 0; y < th; ++y)
      std::memcpy(dst + static_cast<std::size_t>(y) * tw * bpp,
                  whole.data() + (static_cast<std::size_t>(y0 + y) * p.width + x0) * bpp,
                  static_cast<std::size_t>(tw) * bpp);
  }
  return lf;
}

// parameters.cfg of the HCI benchmark: an INI file of a few dozen lines, so a megabyte is far
// more than any holds.
constexpr std::size_t kMaxParametersBytes = 1u << 20;
struct Cfg {
  std::map<std::string, std::pair<std::string, int>> values;  // "section.key" -> (value, line)
  std::string file;
  double number(const std::string& key) const {
    auto it = values.find(key);
    if (it == values.end())
      throw Error(ErrorKind::data, codes::import_parameters, file, "missing key `" + key + "`");
    char* end = nullptr;
    double v = std::strtod(it->second.first.c_str(), &end);
    if (end == it->second.first.c_str() || !std::isfinite(v) || v <= 0)
      throw Error(ErrorKind::data, codes::import_parameters, file,
                  "`" + key + "` must be a positive number", it->second.second, 1);
    return v;
  }
};

Cfg read_cfg(const fs::path& path) {
  // A regular file only, and bounded: a FIFO would hang the import, /dev/zero grow it for ever.
  input::ReadResult read = input::read_regular_file(path, kMaxParametersBytes);
  if (!read) throw Error(ErrorKind::io, codes::io, path.string(), read.message);
  std::istringstream in(std::move(read.text));
  Cfg cfg;
  cfg.file = path.string();
  std::string line, section;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    line = trim(line);
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      if (line.back() != ']')
        throw Error(ErrorKind::data, codes::import_parameters, cfg.file, "bad section header", n, 1);
      section = line.substr(1, line.size() - 2);
      continue;
    }
    auto eq = line.find('=');
    if (eq == std::string::npos)
      throw Error(ErrorKind::data, codes::import_parameters, cfg.file, "expected `key = value`", n, 1);
    cfg.values[section + "." + trim(line.substr(0, eq))] = {trim(line.substr(eq + 1)), n};
  }
  return cfg;
}

// File-name scanning by hand: std::regex is slow and trips g++ 12's -Wmaybe-uninitialized in
// sanitizer builds.
struct Scan {
  const std::string& s;
  std::size_t i = 0;
  bool lit(const char* l) {
    std::size_t n = std::strlen(l);
    if (s.compare(i, n, l) != 0) return false;
    i += n;
    return true;
  }
  bool uint(long long& v) {
    std::size_t start = i;
    v = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && i - start < 9) v = v * 10 + (s[i++] - '0');
    return i > start && !(i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])));
  }
  // -?digits(.digits*)? or .digits
  bool number(double& v) {
    std::size_t start = i;
    if (i < s.size() && s[i] == '-') ++i;
    std::size_t digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    if (i < s.size() && s[i] == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
      ++i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    }
    if (digits == 0) {
      i = start;
      return false;
    }
    v = std::strtod(s.substr(start, i - start).c_str(), nullptr);
    return true;
  }
  bool ext(std::initializer_list<const char*> allowed) {
    if (!lit(".")) return false;
    std::string e = s.substr(i);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const char* a : allowed)
      if (e == a) {
        i = s.size();
        return true;
      }
    return false;
  }
};

struct StanfordName {
  long long rr = 0, cc = 0;
  double y = 0, x = 0;
};
bool parse_stanford_name(const std::string& n, StanfordName& out) {
  Scan sc{n};
  return sc.lit("out_") && sc.uint(out.rr) && sc.lit("_") && sc.uint(out.cc) && sc.lit("_") &&
         sc.number(out.y) && sc.lit("_") && sc.number(out.x) && sc.ext({"png", "jpg", "jpeg"});
}
bool parse_hci_name(const std::string& n, long long& cam) {
  Scan sc{n};
  return sc.lit("input_Cam") && sc.uint(cam) && sc.ext({"png", "exr"});
}
// Finds `_qs{cols}x{rows}a{aspect}` in a file stem.
bool parse_quilt_suffix(const std::string& stem, long long& cols, long long& rows, double& aspect) {
  for (std::size_t p = stem.find("_qs"); p != std::string::npos; p = stem.find("_qs", p + 1)) {
    Scan sc{stem, p + 3};
    if (sc.uint(cols) && sc.lit("x") && sc.uint(rows) && sc.lit("a") && sc.number(aspect) && aspect > 0) return true;
  }
  return false;
}

// The colour views `files` (row-major) loaded into geometry `g`, with the manifest's geometry; the
// importer adds what its source was.
Imported load_views(const std::vector<fs::path>& files, const Geometry& g, const ImportOptions& options,
                    const fs::path& src) {
  LoadOptions lo;
  lo.progress = options.progress;
  lo.threads = options.threads;
  Imported out;
  out.lightfield = detail::load_file_list(files, g, Content::color, std::nullopt, lo, src.string());
  out.manifest.geometry = g;
  return out;
}

// The benchmark's ground truth as depth: `gt_disp_lowres.pfm` is the centre view's disparity
// (camera cols*rows/2, as the benchmark's get_center_cam), `gt_disp_lowres_Cam###.pfm` a view's
// own where present. Disparity becomes depth through the imported geometry (depth.h), which is
// the benchmark's disp2depth. Views without a file get NaN (unknown). Returns what was read,
// for the [source] notes, or "" when nothing was.
std::string hci_depth(LightField& lf, const fs::path& src) {
  const int views = lf.cols() * lf.rows();
  const int centre = views / 2;
  std::vector<std::pair<int, fs::path>> maps;
  std::error_code ec;
  for (int v = 0; v < views; ++v) {
    char b[40];
    std::snprintf(b, sizeof b, "gt_disp_lowres_Cam%03d.pfm", v);
    if (fs::exists(src / b, ec)) maps.emplace_back(v, src / b);
  }
  bool centre_file = false;
  if (std::none_of(maps.begin(), maps.end(), [&](const auto& m) { return m.first == centre; }) &&
      fs::exists(src / "gt_disp_lowres.pfm", ec)) {
    maps.emplace_back(centre, src / "gt_disp_lowres.pfm");
    centre_file = true;
  }
  if (maps.empty()) return "";
  const DisparityGeometry dg = disparity_geometry(lf.geometry(), lf.width(), lf.height());
  const std::size_t n = static_cast<std::size_t>(lf.width()) * static_cast<std::size_t>(lf.height());
  std::vector<float> depth(n * static_cast<std::size_t>(views), std::numeric_limits<float>::quiet_NaN());
  for (const auto& [v, path] : maps) {
    DepthMap d = read_depth_map(path, 1, lf.width(), lf.height());
    for (std::size_t i = 0; i < n; ++i) {
      const float disp = d.values[i];
      if (std::isnan(disp)) continue;
      const double z = depth_from_disparity(dg, disp);
      if (!(z > 0))
        throw Error(ErrorKind::data, codes::depth_value, path.string(),
                    "disparity " + std::to_string(disp) + " at pixel (" + std::to_string(i % lf.width()) + ", " +
                        std::to_string(i / lf.width()) + ") puts the point behind the cameras (the limit is " +
                        std::to_string(-dg.step_over_pixel) + " with this geometry)");
      depth[static_cast<std::size_t>(v) * n + i] = static_cast<float>(z);
    }
  }
  lf.set_depth(std::move(depth), src.string());
  if (centre_file && maps.size() == 1) return "gt_disp_lowres.pfm (centre view " + std::to_string(centre) + ")";
  return std::to_string(maps.size()) + " disparity maps (gt_disp_lowres*.pfm)";
}

}  // namespace

Imported import_stanford(const fs::path& src, const ImportOptions& options) {
  struct Item { int rr, cc; double y, x; fs::path path; };
  std::vector<Item> items;
  int nr = 0, nc = 0;
  for (const fs::path& f : list_folder(src)) {
    StanfordName sn;
    if (!parse_stanford_name(f.filename().string(), sn)) continue;
    if (sn.rr >= kMaxViewsPerSide || sn.cc >= kMaxViewsPerSide)
      throw Error(ErrorKind::data, codes::limit, f.string(), "row or column index beyond the limit");
    Item it{static_cast<int>(sn.rr), static_cast<int>(sn.cc), sn.y, sn.x, f};
    nr = std::max(nr, it.rr + 1);
    nc = std::max(nc, it.cc + 1);
    items.push_back(it);
  }
  if (items.empty())
    throw Error(ErrorKind::data, codes::import_layout, src.string(),
                "no Stanford views (out_RR_CC_Y_X.png|jpg) in this folder");
  std::vector<const Item*> grid(static_cast<std::size_t>(nr) * nc, nullptr);
  for (const Item& it : items) {
    auto& slot = grid[static_cast<std::size_t>(it.rr) * nc + it.cc];
    if (slot)
      throw Error(ErrorKind::data, codes::import_layout, it.path.string(),
                  "duplicate view: " + slot->path.filename().string() + " has the same row and column");
    slot = &it;
  }
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c)
      if (!grid[static_cast<std::size_t>(r) * nc + c]) {
        char b[32];
        std::snprintf(b, sizeof b, "out_%02d_%02d_*", r, c);
        throw Error(ErrorKind::io, codes::image_missing, (src / b).string(),
                    "view (row " + std::to_string(r) + ", column " + std::to_string(c) +
                        ") is missing from the " + std::to_string(nc) + "x" + std::to_string(nr) + " grid");
      }
  // Fit the printed camera positions: X against the column index, Y against the row index.
  std::vector<double> cc, xs, rr, ys;
  for (const Item& it : items) {
    cc.push_back(it.cc);
    xs.push_back(it.x);
    rr.push_back(it.rr);
    ys.push_back(it.y);
  }
  double ax = 0, bx = 0, ay = 0, by = 0;
  if (nc > 1) fit_line(cc, xs, ax, bx);
  if (nr > 1) fit_line(rr, ys, ay, by);
  double ss = 0, worst = 0;
  for (const Item& it : items) {
    double dx = it.x - (ax + bx * it.cc), dy = it.y - (ay + by * it.rr);
    ss += dx * dx + dy * dy;
    worst = std::max(worst, std::sqrt(dx * dx + dy * dy));
  }
  double rms = std::sqrt(ss / static_cast<double>(items.size()));
  // X points right and Y down in the archive's gantry frame (on the Lego Knights, distant content
  // moves with the camera under that reading), so a column order of falling X and a row order of
  // falling Y are mirrored here to put column 0 left and row 0 on top, as docs/lightfield-format.md says.
  const bool flip_cols = bx < 0, flip_rows = by < 0;
  std::vector<fs::path> files(static_cast<std::size_t>(nr) * nc);
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      int sr = flip_rows ? nr - 1 - r : r, sc = flip_cols ? nc - 1 - c : c;
      files[static_cast<std::size_t>(r) * nc + c] = grid[static_cast<std::size_t>(sr) * nc + sc]->path;
    }
  detail::ImageProbe p = detail::probe_image(files[0]);
  Geometry g = default_two_plane(nc, nr, p.width, p.height);
  double sx = std::abs(bx), sy = std::abs(by);
  if (nc > 1 && nr > 1 && sx > 0) {
    double half_v = sy * (nr - 1) / (sx * (nc - 1));
    g.two_plane.uv_min = {-1, -half_v};
    g.two_plane.uv_max = {1, half_v};
  } else if (nc <= 1) {
    g.two_plane.uv_min.x = g.two_plane.uv_max.x = 0;
  } else {
    g.two_plane.uv_min.y = g.two_plane.uv_max.y = 0;
  }
  Imported out = load_views(files, g, options, src);
  out.manifest.source = {{"format", "stanford"},
                         {"spacing_x", num(sx)},
                         {"spacing_y", num(sy)},
                         {"position_rms_residual", num(rms)},
                         {"position_max_residual", num(worst)},
                         {"columns_mirrored", flip_cols ? "true" : "false"},
                         {"rows_mirrored", flip_rows ? "true" : "false"}};
  return out;
}

Imported import_hci(const fs::path& src, const ImportOptions& options) {
  std::map<int, fs::path> cams;
  for (const fs::path& f : list_folder(src)) {
    long long i = 0;
    if (parse_hci_name(f.filename().string(), i)) {
      if (i >= kMaxViews) throw Error(ErrorKind::data, codes::limit, f.string(), "camera index beyond the limit");
      cams[static_cast<int>(i)] = f;
    }
  }
  if (cams.empty())
    throw Error(ErrorKind::data, codes::import_layout, src.string(),
                "no HCI views (input_Cam###.png) in this folder");
  int n = static_cast<int>(cams.size());
  fs::path cfg_path = options.parameters.empty() ? src / "parameters.cfg" : options.parameters;
  std::error_code ec;
  bool have_cfg = !options.parameters.empty() || fs::exists(cfg_path, ec);
  // Defaults: the values most of the benchmark's 12 published scenes share (hci-parameters).
  double focal_mm = 100, sensor_mm = 35, baseline_mm = 30, focus_m = 10;
  int nc = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))), nr = nc;
  if (have_cfg) {
    Cfg cfg = read_cfg(cfg_path);
    focal_mm = cfg.number("intrinsics.focal_length_mm");
    sensor_mm = cfg.number("intrinsics.sensor_size_mm");
    baseline_mm = cfg.number("extrinsics.baseline_mm");
    focus_m = cfg.number("extrinsics.focus_distance_m");
    nc = static_cast<int>(cfg.number("extrinsics.num_cams_x"));
    nr = static_cast<int>(cfg.number("extrinsics.num_cams_y"));
    if (nc * nr != n)
      throw Error(ErrorKind::data, codes::import_parameters, cfg_path.string(),
                  "says " + std::to_string(nc) + "x" + std::to_string(nr) + " cameras but " +
                      src.string() + " holds " + std::to_string(n) + " views");
  } else if (nc * nr != n) {
    throw Error(ErrorKind::data, codes::import_layout, src.string(),
                std::to_string(n) + " views do not form a square grid; give --parameters FILE");
  }
  std::vector<fs::path> files;
  for (int i = 0; i < n; ++i) {
    auto it = cams.find(i);
    if (it == cams.end()) {
      char b[32];
      std::snprintf(b, sizeof b, "input_Cam%03d.png", i);
      throw Error(ErrorKind::io, codes::image_missing, (src / b).string(), "view " + std::to_string(i) + " is missing");
    }
    files.push_back(it->second);
  }
  detail::ImageProbe p = detail::probe_image(files[0]);
  if (have_cfg) {
    Cfg cfg = read_cfg(cfg_path);
    for (auto [key, actual] : {std::pair{"intrinsics.image_resolution_x_px", p.width},
                               std::pair{"intrinsics.image_resolution_y_px", p.height}}) {
      auto it = cfg.values.find(key);
      if (it != cfg.values.end() && std::atoi(it->second.first.c_str()) != actual)
        throw Error(ErrorKind::data, codes::import_parameters, cfg_path.string(),
                    "`" + std::string(key) + "` = " + it->second.first + " but the views are " +
                        std::to_string(p.width) + "x" + std::to_string(p.height),
                    it->second.second, 1);
    }
  }
  Geometry g;
  g.cols = nc;
  g.rows = nr;
  // Metres. The benchmark shifts its sensors so the focus plane has zero disparity: that plane is
  // the st plane, and every view covers the same rectangle there.
  double b = baseline_mm / 1000;
  g.two_plane.uv_min = {-(nc - 1) / 2.0 * b, -(nr - 1) / 2.0 * b};
  g.two_plane.uv_max = {(nc - 1) / 2.0 * b, (nr - 1) / 2.0 * b};
  g.two_plane.uv_z = 0;
  double half_w = focus_m * sensor_mm / (2 * focal_mm);
  double half_h = half_w * p.height / p.width;
  g.two_plane.st_min = {-half_w, -half_h};
  g.two_plane.st_max = {half_w, half_h};
  g.two_plane.st_z = -focus_m;
  Imported out = load_views(files, g, options, src);
  if (!have_cfg)
    out.warnings.push_back(src.string() + ": warning: no parameters.cfg, so the benchmark's usual values are used: " +
                           "focal_length_mm = " + num(focal_mm) + ", sensor_size_mm = " + num(sensor_mm) +
                           ", baseline_mm = " + num(baseline_mm) + ", focus_distance_m = " + num(focus_m) +
                           ", " + std::to_string(nc) + "x" + std::to_string(nr) +
                           " cameras (give --parameters FILE for others)");
  std::string depth_note = hci_depth(out.lightfield, src);
  out.manifest.source = {{"format", "hci"},
                         {"parameters", have_cfg ? cfg_path.string() : std::string("defaults")},
                         {"focal_length_mm", num(focal_mm)},
                         {"sensor_size_mm", num(sensor_mm)},
                         {"baseline_mm", num(baseline_mm)},
                         {"focus_distance_m", num(focus_m)}};
  if (!depth_note.empty()) out.manifest.source["depth"] = depth_note;
  return out;
}

Imported import_quilt(const fs::path& src_in, const ImportOptions& options) {
  fs::path src = src_in;
  std::error_code ec;
  if (fs::is_directory(src, ec)) {
    std::vector<fs::path> images;
    for (const fs::path& f : list_folder(src))
      if (is_image_name(f)) images.push_back(f);
    if (images.size() != 1)
      throw Error(ErrorKind::data, codes::import_layout, src.string(),
                  "a quilt folder must hold exactly one image, found " + std::to_string(images.size()));
    src = images[0];
  }
  int qc = options.grid_cols, qr = options.grid_rows;
  double aspect = 0;
  long long ncols = 0, nrows = 0;
  double naspect = 0;
  if (parse_quilt_suffix(src.stem().string(), ncols, nrows, naspect)) {
    if (!qc) {
      qc = static_cast<int>(std::min<long long>(ncols, kMaxViews + 1));
      qr = static_cast<int>(std::min<long long>(nrows, kMaxViews + 1));
    }
    aspect = naspect;
  }
  if (qc < 1 || qr < 1)
    throw Error(ErrorKind::io, codes::usage, src.string(),
                "the quilt layout is unknown: the name lacks `_qs{cols}x{rows}a{aspect}`; give --grid CxR");
  if (qc > kMaxViewsPerSide || qr > kMaxViewsPerSide || qc * qr > kMaxViewsPerSide)
    throw Error(ErrorKind::data, codes::limit, src.string(), "quilt tile count beyond the limit");
  detail::ImageProbe p = detail::probe_image(src);
  int tw = p.width / qc, th = p.height / qr;
  if (tw < 1 || th < 1)
    throw Error(ErrorKind::data, codes::import_layout, src.string(),
                std::to_string(p.width) + "x" + std::to_string(p.height) + " is too small for " +
                    std::to_string(qc) + "x" + std::to_string(qr) + " tiles");
  if (!(aspect > 0)) aspect = static_cast<double>(tw) / th;
  if (!(options.viewcone_degrees > 0 && options.viewcone_degrees < 180))
    throw Error(ErrorKind::io, codes::usage, src.string(), "the view cone must lie between 0 and 180 degrees");
  const int n = qc * qr;
  Geometry g;
  g.cols = n;
  g.rows = 1;
  std::optional<TwoPlane> recorded;
  if (!p.quilt_geometry.empty()) {
    // A geometry the image records is taken as it is or refused: never replaced by the view
    // cone's in silence, nor written to a light field the manifest rules then refuse.
    recorded = parse_quilt_geometry(p.quilt_geometry);
    std::string why;
    if (!recorded)
      why = "is malformed, not finite or degenerate (want `uv_min=U,V uv_max=U,V uv_z=Z st_min=S,T st_max=S,T "
            "st_z=Z`, finite, st_max above st_min, uv_z apart from st_z)";
    else if (n > 1 && !(recorded->uv_max.x > recorded->uv_min.x))
      why = "puts all " + std::to_string(n) + " cameras at one point (`uv_max` must exceed `uv_min` in x)";
    if (!why.empty())
      throw Error(ErrorKind::data, codes::manifest_value, src.string(),
                  std::string("the geometry recorded in the image (") + kQuiltGeometryAttribute + ") " + why);
  }
  if (recorded) {
    // Written by LightShop: the exact cameras and focus plane it rendered or exported.
    g.two_plane = *recorded;
  } else {
    // Horizontal parallax only: one row of cameras. The st plane at distance 1 spans 2 units of
    // height; the cameras span the view cone seen from its centre.
    g.two_plane.st_min = {-aspect, -1};
    g.two_plane.st_max = {aspect, 1};
    double half_u = std::tan(options.viewcone_degrees / 2 * kPi / 180);
    g.two_plane.uv_min = {-half_u, 0};
    g.two_plane.uv_max = {half_u, 0};
  }
  // Looking Glass order: view 0 at the bottom-left tile, left to right, then upward; view 0 is
  // the leftmost camera. Spare pixels (sizes not divisible by the grid) lie at the top and right.
  Imported out;
  out.lightfield = split_tiles(src, g, tw, th, n, [&](int i, int& x, int& y) {
    x = (i % qc) * tw;
    y = p.height - (i / qc + 1) * th;
  });
  if (options.progress) options.progress(n, n);
  out.manifest.geometry = g;
  out.manifest.source = {{"format", "quilt"},
                         {"quilt", src.filename().string()},
                         {"tiles", std::to_string(qc) + "x" + std::to_string(qr)},
                         {"aspect", num(aspect)}};
  if (recorded)
    out.manifest.source["geometry"] = std::string("recorded in the image (") + kQuiltGeometryAttribute + ")";
  else
    out.manifest.source["viewcone_degrees"] = num(options.viewcone_degrees);
  return out;
}

Imported import_grid(const fs::path& src, const ImportOptions& options) {
  int gc = options.grid_cols, gr = options.grid_rows;
  if (gc < 1 || gr < 1)
    throw Error(ErrorKind::io, codes::usage, src.string(), "a plain grid needs --grid CxR");
  check_limits(src.string(), gc, gr, 1, 1, 1);
  std::error_code ec;
  Imported out;
  if (fs::is_regular_file(src, ec)) {
    // One image holding the views as tiles, row-major from the top-left.
    detail::ImageProbe p = detail::probe_image(src);
    if (p.width % gc != 0 || p.height % gr != 0)
      throw Error(ErrorKind::data, codes::import_layout, src.string(),
                  std::to_string(p.width) + "x" + std::to_string(p.height) + " does not divide into " +
                      std::to_string(gc) + "x" + std::to_string(gr) + " equal tiles");
    int tw = p.width / gc, th = p.height / gr;
    Geometry g = default_two_plane(gc, gr, tw, th);
    out.lightfield = split_tiles(src, g, tw, th, gc * gr, [&](int i, int& x, int& y) {
      x = (i % gc) * tw;
      y = (i / gc) * th;
    });
    out.manifest.geometry = g;
    out.manifest.source = {{"format", "grid"}, {"image", src.filename().string()}};
    return out;
  }
  std::vector<fs::path> files;
  if (!options.pattern.empty()) {
    Manifest pm;
    pm.images = options.pattern;
    pm.geometry.cols = gc;
    pm.geometry.rows = gr;
    for (int r = 0; r < gr; ++r)
      for (int c = 0; c < gc; ++c) {
        fs::path f = src / view_file_name(pm, c, r);
        if (!fs::is_regular_file(f, ec))
          throw Error(ErrorKind::io, codes::image_missing, f.string(),
                      "view (col " + std::to_string(c) + ", row " + std::to_string(r) + ") is missing");
        files.push_back(f);
      }
  } else {
    for (const fs::path& f : list_folder(src))
      if (is_image_name(f)) files.push_back(f);
    if (files.size() != static_cast<std::size_t>(gc) * gr)
      throw Error(ErrorKind::data, codes::import_layout, src.string(),
                  "holds " + std::to_string(files.size()) + " images, but --grid " + std::to_string(gc) +
                      "x" + std::to_string(gr) + " needs " + std::to_string(gc * gr) +
                      " (give --pattern to pick them)");
  }
  detail::ImageProbe p = detail::probe_image(files[0]);
  Geometry g = default_two_plane(gc, gr, p.width, p.height);
  out = load_views(files, g, options, src);
  out.manifest.source = {{"format", "grid"}};
  if (!options.pattern.empty()) out.manifest.source["pattern"] = options.pattern;
  return out;
}

std::string detect_format(const fs::path& src) {
  std::error_code ec;
  if (!fs::is_directory(src, ec)) return "";
  fs::directory_iterator it(src, ec);
  if (ec) return "";
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return "";
    std::string n = it->path().filename().string();
    StanfordName sn;
    long long cam;
    if (parse_stanford_name(n, sn)) return "stanford";
    if (parse_hci_name(n, cam)) return "hci";
  }
  return "";
}

Imported import_any(const std::string& format, const fs::path& src, const ImportOptions& options) {
  if (format == "stanford") return import_stanford(src, options);
  if (format == "hci") return import_hci(src, options);
  if (format == "quilt") return import_quilt(src, options);
  if (format == "grid") return import_grid(src, options);
  if (format == "rgbd") return import_rgbd(src, options);
  throw Error(ErrorKind::io, codes::usage, src.string(),
              "unknown import format `" + format + "` (stanford, hci, quilt, grid or rgbd)");
}

fs::path export_quilt(const LightField& lf, const fs::path& out_in, int qc, int qr) {
  if (lf.content() != Content::color || lf.geometry().parameterization != Parameterization::two_plane)
    throw Error(ErrorKind::data, codes::usage, out_in.string(), "a quilt needs a two-plane colour light field");
  const int n = lf.cols(), row = lf.rows() / 2;
  const int tw = lf.width(), th = lf.height();
  auto fits = [&](int c, int r) {
    return static_cast<long long>(c) * tw <= kMaxImageSide && static_cast<long long>(r) * th <= kMaxImageSide;
  };
  if (qc < 1 || qr < 1) {
    // The most nearly square layout whose tiles are exactly the views (a prime count is one row).
    double best = 1e300;
    for (int c = n; c >= 1; --c) {
      if (n % c != 0 || !fits(c, n / c)) continue;
      double shape = std::abs(std::log(static_cast<double>(c) * tw / (static_cast<double>(n / c) * th)));
      if (shape < best - 1e-12) {
        best = shape;
        qc = c;
        qr = n / c;
      }
    }
    if (qc < 1)
      throw Error(ErrorKind::data, codes::limit, out_in.string(), "no quilt layout of the views fits 16384 pixels a side");
  }
  if (static_cast<long long>(qc) * qr != n)
    throw Error(ErrorKind::io, codes::usage, out_in.string(),
                std::to_string(qc) + "x" + std::to_string(qr) + " tiles are " + std::to_string(qc * qr) +
                    " views, but the middle row has " + std::to_string(n) +
                    " (a quilt's view count is its tile count)");
  if (!fits(qc, qr))
    throw Error(ErrorKind::data, codes::limit, out_in.string(), "the quilt would exceed 16384 pixels a side");
  const fs::path out = quilt_path(out_in, qc, qr, static_cast<double>(tw) / th);
  // The exported row's cameras: one line of views at the row's v.
  const TwoPlane& src = lf.geometry().two_plane;
  TwoPlane recorded = src;
  const double v = lf.rows() > 1 ? src.uv_max.y - row * (src.uv_max.y - src.uv_min.y) / (lf.rows() - 1)
                                 : 0.5 * (src.uv_min.y + src.uv_max.y);
  recorded.uv_min.y = recorded.uv_max.y = v;
  const int W = qc * tw, H = qr * th;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(W) * H * 4, 0);
  for (int i = 0; i < n; ++i) {
    int x0 = (i % qc) * tw, y0 = H - (i / qc + 1) * th;
    int layer = lf.layer_index(i, row);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x)
        encode_straight_srgb8(lf.texel(layer, x, y), px.data() + 4 * (static_cast<std::size_t>(y0 + y) * W + x0 + x));
  }
  // The temporary file keeps the extension (input::temporary_sibling), which picks the writer.
  write_atomically(out, [&](const fs::path& tmp) {
    detail::write_rgba8_image(tmp, W, H, px.data(), {{kQuiltGeometryAttribute, format_quilt_geometry(recorded)}});
  });
  return out;
}

fs::path quilt_path(const fs::path& out, int cols, int rows, double aspect) {
  long long c = 0, r = 0;
  double a = 0;
  if (parse_quilt_suffix(out.stem().string(), c, r, a)) {
    if (c != cols || r != rows || std::abs(a - aspect) > 5e-4 * aspect)
      throw Error(ErrorKind::io, codes::usage, out.string(),
                  "the name says another quilt layout than the " + std::to_string(cols) + "x" + std::to_string(rows) +
                      " tiles of aspect " + num(aspect) + " written (leave the `_qs` suffix out to have it added)");
    return out;
  }
  char b[80];
  std::snprintf(b, sizeof b, "_qs%dx%da%.4g", cols, rows, aspect);
  return out.parent_path() / (out.stem().string() + b + (out.has_extension() ? out.extension().string() : ".png"));
}

std::string format_quilt_geometry(const TwoPlane& g) {
  char b[512];
  std::snprintf(b, sizeof b, "uv_min=%.17g,%.17g uv_max=%.17g,%.17g uv_z=%.17g st_min=%.17g,%.17g st_max=%.17g,%.17g st_z=%.17g",
                g.uv_min.x, g.uv_min.y, g.uv_max.x, g.uv_max.y, g.uv_z, g.st_min.x, g.st_min.y, g.st_max.x, g.st_max.y,
                g.st_z);
  return b;
}

std::optional<TwoPlane> parse_quilt_geometry(std::string_view text) {
  if (text.empty() || text.size() > 1024 || text.back() == ' ') return std::nullopt;
  const std::string s(text);
  std::size_t at = 0;
  // `key=` then `count` comma-separated numbers, then a space or the end.
  auto field = [&](const char* key, int count, double* v) {
    const std::size_t k = std::strlen(key);
    if (s.compare(at, k, key) != 0 || at + k >= s.size() || s[at + k] != '=') return false;
    at += k + 1;
    for (int i = 0; i < count; ++i) {
      if (i > 0) {
        if (at >= s.size() || s[at] != ',') return false;
        ++at;
      }
      if (at >= s.size() || std::isspace(static_cast<unsigned char>(s[at]))) return false;
      char* end = nullptr;
      v[i] = std::strtod(s.c_str() + at, &end);
      if (end == s.c_str() + at || !std::isfinite(v[i])) return false;
      at = static_cast<std::size_t>(end - s.c_str());
    }
    if (at < s.size()) {
      if (s[at] != ' ') return false;
      ++at;
    }
    return true;
  };
  double uv_min[2], uv_max[2], uv_z, st_min[2], st_max[2], st_z;
  if (!field("uv_min", 2, uv_min) || !field("uv_max", 2, uv_max) || !field("uv_z", 1, &uv_z) ||
      !field("st_min", 2, st_min) || !field("st_max", 2, st_max) || !field("st_z", 1, &st_z) || at != s.size())
    return std::nullopt;
  if (uv_min[0] > uv_max[0] || uv_min[1] > uv_max[1] || !(st_min[0] < st_max[0]) || !(st_min[1] < st_max[1]) ||
      uv_z == st_z)
    return std::nullopt;
  TwoPlane g;
  g.uv_min = {uv_min[0], uv_min[1]};
  g.uv_max = {uv_max[0], uv_max[1]};
  g.uv_z = uv_z;
  g.st_min = {st_min[0], st_min[1]};
  g.st_max = {st_max[0], st_max[1]};
  g.st_z = st_z;
  return g;
}

}  // namespace lightshop::lightfield
