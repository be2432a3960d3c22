// lsfield: the light-field data tool (docs/cli.md). A thin layer over lightshop_lightfield:
// argument parsing, progress on a terminal, and exit codes (0 ok, 1 bad data, 2 usage or I/O).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lightshop/compiler/vocabulary.h"
#include "lightshop/input/progress.h"
#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/depth_estimate.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/synth.h"

namespace fs = std::filesystem;
namespace lf = lightshop::lightfield;

namespace {

bool g_quiet = false;  // -q: no progress and no `wrote FILE`

// The help, laid out as lsc's and lsrender's are; the parser (CLI11) below takes the same options.
constexpr const char* kUsage =
    "usage: lsfield info PATH [--json] [--format F]\n"
    "       lsfield import stanford|hci|quilt|grid SRC -o OUT [options]\n"
    "       lsfield import rgbd PHOTO -o OUT [--depth D] [--views CxR] [options]\n"
    "       lsfield pack SRC -o OUT.lsf [--encoding E] [--format F] [--fast]\n"
    "       lsfield export quilt SRC -o OUT.png [--grid CxR] [--format F]\n"
    "       lsfield synth NAME -o OUT [--views CxR] [--size WxH] [options] | synth --list\n"
    "       lsfield warp sphere -o OUT [--ior N] [--radius R] [--center X,Y,Z] [--coverage K] [options]\n"
    "       lsfield depth SRC -o OUT.lsf|OUT|OUT.pfm [--disparity MIN,MAX] [--step S] [--threads N]\n"
    "\n"
    "Imports, packs, inspects and synthesises light fields (docs/lightfield-format.md).\n"
    "\n"
    "options:\n"
    "  -o, --output OUT       output folder or .lsf (pack: .lsf; export: an image, the _qs\n"
    "                         suffix added)\n"
    "  --json                 info: one JSON document on standard output\n"
    "  --format F             stanford | hci | quilt | grid: how to read a source without a\n"
    "                         manifest (info, pack, export)\n"
    "  --grid CxR             import quilt|grid: the views; export: the quilt's tiles (default:\n"
    "                         nearest to square)\n"
    "  --pattern P            import grid: file names, e.g. img_{row:02}_{col:02}.png\n"
    "  --parameters FILE      import hci: parameters.cfg (default: SRC/parameters.cfg)\n"
    "  --viewcone DEG         import quilt: view cone in degrees (default 35; quilts LightShop\n"
    "                         wrote carry their own geometry)\n"
    "  --depth D              import rgbd: the depth map as its own image (default: the photo's\n"
    "                         right half, white near)\n"
    "  --baseline B           import rgbd: width and height of the camera rectangle (default 0.1)\n"
    "  --fov DEG              import rgbd: the photo's horizontal field of view (default 60)\n"
    "  --focus F              import rgbd: the zero-parallax distance (default: mid grey's depth)\n"
    "  --near N, --far F      import rgbd: the depths white and black map to (default 0.75, 1.5)\n"
    "  --depth-curve C        import rgbd: inverse (grey linear in 1/depth, default) | linear\n"
    "  --encoding E           .lsf output: rgba8 | bc1 | bc3 | rgba16f | rgba32f\n"
    "  --fast                 bc1/bc3: range fit, ~8x faster, ~2.6 dB lower PSNR\n"
    "  --views CxR            synth, import rgbd (default 9x9), warp (default 8x8): the views\n"
    "  --size WxH             synth, warp: each view's size (default 128x128)\n"
    "  --parameterization P   synth: two-plane (default) | sphere-plane\n"
    "  --samples N            synth: samples per pixel side (default 3)\n"
    "  --list                 synth: list the scenes\n"
    "  --ior N                warp: index of refraction (default 1.5)\n"
    "  --radius R             warp: ball radius (default 1)\n"
    "  --center X,Y,Z         warp: ball centre (default 0,0,0)\n"
    "  --coverage K           warp: the table's reach in radii: its st plane, through the\n"
    "                         centre, spans K radii each side, its uv plane 4 radii in front\n"
    "                         1.6 K (default 1.25; from 1 to 16). Raise it for cameras closer\n"
    "                         than about 4 radii, which see the ball cut by straight edges\n"
    "  --disparity MIN,MAX    depth: disparities searched, pixels per view step (default -4,4)\n"
    "  --step S               depth: spacing of the disparities searched (default 0.05)\n"
    "  --threads N            depth: worker threads (default: every core)\n"
    "  -q, --quiet            no progress and no `wrote OUT` line (before or after the command)\n"
    "  -h, --help             show this help\n"
    "  --version              show the version\n"
    "\n"
    "exit status: 0 success, 1 the light field has errors, 2 usage or I/O error\n";

// Progress goes to stderr only when it is a terminal and the run is not quiet, so logs and tests
// stay clean (input/progress.h, the reporter lsrender uses too).
lf::Progress progress_for(const std::string& label) {
  auto progress = std::make_shared<lightshop::input::Progress>("lsfield", label, g_quiet);
  if (!progress->active()) return {};
  return [progress](int done, int total) {
    progress->update(done, total);
    if (done == total) progress->done();
  };
}

void report_written(const fs::path& path) {
  lightshop::input::report_written("lsfield", path, g_quiet);
}

// "17x9": two decimal numbers of at most six digits around `sep`.
bool parse_pair(const std::string& text, char sep, int& a, int& b) {
  auto pos = text.find(sep);
  if (pos == std::string::npos) return false;
  auto digits = [](const std::string& s, int& v) {
    if (s.empty() || s.size() > 6) return false;
    for (char c : s)
      if (c < '0' || c > '9') return false;
    v = std::stoi(s);
    return true;
  };
  return digits(text.substr(0, pos), a) && digits(text.substr(pos + 1), b);
}

// "x,y,z": three numbers, each consumed whole by strtod.
bool parse_vec3(const std::string& text, double v[3]) {
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    std::size_t end = k < 2 ? text.find(',', start) : text.size();
    if (end == std::string::npos) return false;
    std::string part = text.substr(start, end - start);
    char* stop = nullptr;
    v[k] = std::strtod(part.c_str(), &stop);
    if (part.empty() || stop != part.c_str() + part.size() || !std::isfinite(v[k])) return false;
    start = end + 1;
  }
  return true;
}

[[noreturn]] void usage_error(const std::string& msg) {
  throw lf::Error(lf::ErrorKind::io, lf::codes::usage, "lsfield", msg);
}

// An output that names an input (the same file or folder, also through a link) would destroy it.
void refuse_overwriting(const std::string& out, const std::string& in) {
  std::error_code ec;
  if (!out.empty() && !in.empty() && fs::equivalent(out, in, ec) && !ec)
    usage_error("the output `" + out + "` is the input `" + in + "`; refusing to overwrite it");
}

void pair_option(const std::string& text, const char* what, int& a, int& b) {
  if (!text.empty() && !parse_pair(text, 'x', a, b))
    usage_error(std::string("`") + what + "` must look like 17x17, found `" + text + "`");
}

lf::Encoding encoding_option(const std::string& text, lf::Encoding def) {
  if (text.empty()) return def;
  lf::Encoding e;
  if (!lf::parse_encoding(text, e))
    usage_error("unknown encoding `" + text + "` (rgba8, bc1, bc3, rgba16f or rgba32f)");
  return e;
}

lf::Encoding default_encoding(const lf::LightField& field) {
  return field.content() == lf::Content::ray_table ? lf::Encoding::rgba16f : lf::Encoding::rgba8;
}

bool g_fast_bc = false;  // --fast: libsquish's range fit instead of its cluster fit

void write_output(const lf::LightField& field, const fs::path& out, const lf::Manifest& m,
                  const std::string& encoding) {
  if (lf::is_lsf_path(out)) {
    lf::save_lsf(field, out, encoding_option(encoding, default_encoding(field)), m, progress_for("packing"),
                 g_fast_bc);
  } else {
    if (!encoding.empty()) usage_error("--encoding applies to .lsf outputs only");
    lf::save_folder(field, out, m, progress_for("writing"));
  }
  report_written(out);
}

nlohmann::json vec(lf::Vec2 v) {
  return nlohmann::json::array({v.x, v.y});
}
nlohmann::json vec(lf::Vec3 v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

struct Info {
  lf::Manifest manifest;
  int width = 0, height = 0;
  std::string encoding;
  std::uint64_t bytes = 0;
  nlohmann::ordered_json depth;       // null: no depth
  std::vector<std::string> problems;  // views that are missing or bad, each a whole error line
  int exit_code = 0;
};

// What a light field's depth holds: per view known or not, the range of the finite values.
nlohmann::ordered_json depth_summary(const lf::LightField& field, const std::string& stored) {
  double lo = INFINITY, hi = -INFINITY;
  long long unknown = 0, nothing = 0;
  int views_known = 0;
  for (int v = 0; v < field.cols() * field.rows(); ++v) {
    bool known = false;
    for (float d : field.view_depth(v)) {
      if (std::isnan(d)) {
        ++unknown;
        continue;
      }
      known = true;
      if (std::isinf(d)) {
        ++nothing;
        continue;
      }
      lo = std::min(lo, static_cast<double>(d));
      hi = std::max(hi, static_cast<double>(d));
    }
    views_known += known ? 1 : 0;
  }
  nlohmann::ordered_json j;
  j["stored"] = stored;
  j["views_with_depth"] = views_known;
  j["min"] = lo <= hi ? nlohmann::json(lo) : nlohmann::json();
  j["max"] = lo <= hi ? nlohmann::json(hi) : nlohmann::json();
  j["unknown_pixels"] = unknown;
  j["empty_pixels"] = nothing;
  return j;
}

Info describe(const fs::path& path, const std::string& format) {
  Info info;
  std::error_code ec;
  if (fs::is_regular_file(path, ec) && format.empty()) {
    lf::LsfInfo li = lf::read_lsf_info(path);
    info.manifest = li.manifest;
    info.width = li.width;
    info.height = li.height;
    info.encoding = lf::to_string(li.encoding);
    info.bytes = li.payload_size;
    if (li.has_depth) info.depth = depth_summary(lf::load_lsf(path), "plane");
    return info;
  }
  if (format.empty() && fs::is_directory(path, ec) &&
      fs::exists(fs::symlink_status(path / "lightfield.toml", ec))) {
    // The manifest and every view's header (views are not decoded): each view must exist, be a
    // regular file, have an image header and the first view's size. Every problem is reported.
    info.manifest = lf::read_manifest((path / "lightfield.toml").string());
    const lf::Geometry& g = info.manifest.geometry;
    const int lpv = info.manifest.content == lf::Content::ray_table ? 2 : 1;
    std::optional<lf::ImageHeader> first;
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c)
        for (int s = 0; s < lpv; ++s) {
          fs::path view = path / lf::view_file_name(info.manifest, c, r, s);
          try {
            lf::ImageHeader vh = lf::read_image_header(view);
            if (!first) {
              first = vh;
            } else if (vh.width != first->width || vh.height != first->height) {
              throw lf::Error(lf::ErrorKind::data, lf::codes::image_size, view.string(),
                              "view (col " + std::to_string(c) + ", row " + std::to_string(r) + ") is " +
                                  std::to_string(vh.width) + "x" + std::to_string(vh.height) +
                                  ", the first view " + std::to_string(first->width) + "x" +
                                  std::to_string(first->height));
            }
          } catch (const lf::Error& e) {
            info.problems.push_back(e.what());
            info.exit_code = std::max(info.exit_code, e.exit_code());
          }
        }
    if (!first) {
      info.encoding = "unknown";
      return info;
    }
    if (!info.manifest.depth.empty())
      info.depth = {{"stored", info.manifest.depth}, {"scale", info.manifest.depth_scale}};
    lf::ImageHeader h = *first;
    info.width = h.width;
    info.height = h.height;
    lf::Encoding e = info.manifest.content == lf::Content::color && h.eight_bit ? lf::Encoding::rgba8
                                                                                : lf::Encoding::rgba32f;
    info.encoding = lf::to_string(e);
    info.bytes = lf::layer_bytes(e, h.width, h.height) *
                 static_cast<std::uint64_t>(info.manifest.geometry.view_count()) *
                 (info.manifest.content == lf::Content::ray_table ? 2 : 1);
    return info;
  }
  lf::LoadOptions lo;
  lo.format = format;
  lo.progress = progress_for("importing");
  lf::LightField field = lf::load(path, lo);
  info.manifest = lf::manifest_for(field);
  info.width = field.width();
  info.height = field.height();
  info.encoding = lf::to_string(field.encoding());
  info.bytes = field.payload().size();
  if (field.has_depth()) info.depth = depth_summary(field, "imported");
  return info;
}

int cmd_info(const fs::path& path, bool json, const std::string& format) {
  Info info = describe(path, format);
  const lf::Geometry& g = info.manifest.geometry;
  const bool two = g.parameterization == lf::Parameterization::two_plane;
  nlohmann::ordered_json j;
  j["path"] = path.string();
  j["parameterization"] = lf::to_string(g.parameterization);
  j["content"] = lf::to_string(info.manifest.content);
  j["views"] = {g.cols, g.rows};
  j["image_size"] = {info.width, info.height};
  j["uv_min"] = two ? vec(g.two_plane.uv_min) : nlohmann::json();
  j["uv_max"] = two ? vec(g.two_plane.uv_max) : nlohmann::json();
  j["uv_z"] = two ? nlohmann::json(g.two_plane.uv_z) : nlohmann::json();
  j["st_min"] = two ? vec(g.two_plane.st_min) : nlohmann::json();
  j["st_max"] = two ? vec(g.two_plane.st_max) : nlohmann::json();
  j["st_z"] = two ? nlohmann::json(g.two_plane.st_z) : nlohmann::json();
  if (!two) {
    j["center"] = vec(g.sphere.center);
    j["radius"] = g.sphere.radius;
    j["longitude"] = vec(g.sphere.longitude);
    j["latitude"] = vec(g.sphere.latitude);
    j["image_extent"] = vec(g.sphere.image_extent);
  }
  j["encoding"] = info.encoding;
  j["bytes"] = info.bytes;
  j["depth"] = info.depth;
  if (!info.manifest.source.empty()) j["source"] = info.manifest.source;
  // The description is printed even when views are bad: it says what the manifest promises.
  auto report_problems = [&] {
    for (const std::string& p : info.problems) std::fprintf(stderr, "%s\n", p.c_str());
    if (info.problems.size() > 1)
      std::fprintf(stderr, "lsfield: %zu views are missing or bad\n", info.problems.size());
    return info.exit_code;
  };
  if (json) {
    std::cout << j.dump(2) << "\n";
    std::cout.flush();
    return report_problems();
  }
  for (auto& [k, v] : j.items()) {
    if (k == "source") {
      for (auto& [sk, sv] : v.items()) std::cout << "source." << sk << ": " << sv.get<std::string>() << "\n";
      continue;
    }
    if (k == "depth") {
      if (v.is_null()) std::cout << "depth: none\n";
      for (auto& [dk, dv] : v.items())
        std::cout << "depth." << dk << ": " << (dv.is_string() ? dv.get<std::string>() : dv.dump()) << "\n";
      continue;
    }
    if (v.is_null()) continue;
    std::cout << k << ": " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
  }
  std::cout.flush();
  return report_problems();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lsfield: import, pack, inspect and synthesise light fields"};
  app.set_version_flag("--version", std::string("lsfield ") + LIGHTSHOP_VERSION);
  app.require_subcommand(1);
  app.add_flag("-q,--quiet", g_quiet, "no progress and no `wrote FILE` lines");
  app.fallthrough();  // -q after the subcommand too

  std::string src, out, format, grid, pattern, parameters, encoding, views, size, center, parameterization;
  bool json = false, list = false;
  double viewcone = lf::kQuiltViewConeDegrees, ior = 1.5, radius = 1;
  int samples = 3;

  auto* info = app.add_subcommand("info", "describe a light field (folder, .lsf or importable source)");
  info->add_option("PATH", src, "light field")->required();
  info->add_flag("--json", json, "one JSON document on stdout");
  info->add_option("--format", format, "import format for sources without a manifest")
      ->check(CLI::IsMember({"stanford", "hci", "quilt", "grid"}));

  auto* imp = app.add_subcommand("import", "convert a Stanford, HCI, quilt, image-grid or RGB-D source");
  imp->add_option("FORMAT", format, "stanford | hci | quilt | grid | rgbd")
      ->required()
      ->check(CLI::IsMember({"stanford", "hci", "quilt", "grid", "rgbd"}));
  imp->add_option("SRC", src, "source folder or image")->required();
  imp->add_option("-o,--output", out, "output folder or .lsf")->required();
  imp->add_option("--grid", grid, "views as CxR (quilt, grid)");
  imp->add_option("--pattern", pattern, "grid: file names, e.g. img_{row:02}_{col:02}.png");
  imp->add_option("--parameters", parameters, "hci: parameters.cfg (default: SRC/parameters.cfg)");
  imp->add_option(
      "--viewcone", viewcone,
      "quilt: view cone in degrees (default 35; quilts LightShop wrote carry their own geometry)");
  imp->add_flag("--fast", g_fast_bc, "bc1/bc3: range fit, ~8x faster, ~2.6 dB lower PSNR");
  imp->add_option("--encoding", encoding, ".lsf output: rgba8 | bc1 | bc3 | rgba16f | rgba32f");
  // rgbd (docs/depth.md, "RGB-D in"); the defaults are RgbdOptions'.
  const lf::RgbdOptions rgbd_defaults;
  std::string rgbd_depth, depth_curve;
  double baseline = rgbd_defaults.baseline, fov = rgbd_defaults.fov_degrees, focus = 0,
         near_depth = rgbd_defaults.near_depth, far_depth = rgbd_defaults.far_depth;
  imp->add_option("--depth", rgbd_depth,
                  "rgbd: the depth map as its own image (default: the photo's right half)");
  imp->add_option("--views", views, "rgbd: CxR views (default 9x9)");
  imp->add_option("--baseline", baseline, "rgbd: width and height of the camera rectangle (default 0.1)");
  imp->add_option("--fov", fov, "rgbd: the photo's horizontal field of view, degrees (default 60)");
  imp->add_option("--focus", focus,
                  "rgbd: distance of the zero-parallax plane (default: the depth of mid grey)");
  imp->add_option("--near", near_depth, "rgbd: the depth white maps to (default 0.75)");
  imp->add_option("--far", far_depth, "rgbd: the depth black maps to (default 1.5)");
  imp->add_option("--depth-curve", depth_curve, "rgbd: inverse (grey linear in 1/depth, default) | linear");

  auto* pack = app.add_subcommand("pack", "pack a light field into one .lsf file");
  pack->add_option("SRC", src, "light field")->required();
  pack->add_option("-o,--output", out, "output .lsf")->required();
  pack->add_flag("--fast", g_fast_bc, "bc1/bc3: range fit, ~8x faster, ~2.6 dB lower PSNR");
  pack->add_option("--encoding", encoding, "rgba8 (default) | bc1 | bc3 | rgba16f | rgba32f");
  pack->add_option("--format", format, "import format for sources without a manifest")
      ->check(CLI::IsMember({"stanford", "hci", "quilt", "grid"}));

  std::string export_kind;
  auto* exp = app.add_subcommand("export", "export a light field to another format");
  exp->add_option("KIND", export_kind, "quilt")->required()->check(CLI::IsMember({"quilt"}));
  exp->add_option("SRC", src, "light field")->required();
  exp->add_option("-o,--output", out, "output image (the _qs suffix is added)")->required();
  exp->add_option("--grid", grid,
                  "quilt tiles as CxR, C*R = the views of the middle row (default: nearest to square)");
  exp->add_option("--format", format, "import format for sources without a manifest")
      ->check(CLI::IsMember({"stanford", "hci", "quilt", "grid"}));

  std::string scene;
  auto* synth = app.add_subcommand("synth", "render a built-in procedural scene (with alpha)");
  synth->add_option("NAME", scene, "scene name (--list shows them)");
  synth->add_option("-o,--output", out, "output folder or .lsf");
  synth->add_flag("--list", list, "list the scenes");
  synth->add_option("--views", views, "CxR (default 9x9)");
  synth->add_option("--size", size, "WxH (default 128x128)");
  synth->add_option("--parameterization", parameterization, "two-plane (default) | sphere-plane")
      ->check(CLI::IsMember({"two-plane", "sphere-plane"}));
  synth->add_option("--samples", samples, "samples per pixel side (default 3)");
  synth->add_flag("--fast", g_fast_bc, "bc1/bc3: range fit, ~8x faster, ~2.6 dB lower PSNR");
  synth->add_option("--encoding", encoding, ".lsf output encoding");

  std::string disparity_range;
  double depth_step = lf::DepthEstimateOptions{}.step;
  int threads = 0;
  auto* depth = app.add_subcommand(
      "depth", "estimate depth: per-view depth (.lsf, folder) or the centre view's disparity (.pfm)");
  depth->add_option("SRC", src, "light field (two-plane, colour)")->required();
  depth
      ->add_option("-o,--output", out,
                   "output .lsf or folder (with depth), or .pfm (centre disparity, HCI convention)")
      ->required();
  depth->add_option("--disparity", disparity_range, "MIN,MAX pixels per view step searched (default -4,4)");
  depth->add_option("--step", depth_step, "disparity step between labels (default 0.1)");
  depth->add_option("--threads", threads, "worker threads (default: every core)");
  depth->add_option("--format", format, "import format for sources without a manifest")
      ->check(CLI::IsMember({"stanford", "hci", "quilt", "grid"}));
  depth->add_option("--encoding", encoding, ".lsf output encoding");

  std::string warp_kind;
  auto* warp = app.add_subcommand("warp", "build a ray-valued lookup table");
  warp->add_option("KIND", warp_kind, "sphere")->required()->check(CLI::IsMember({"sphere"}));
  warp->add_option("-o,--output", out, "output folder or .lsf")->required();
  warp->add_option("--ior", ior, "index of refraction (default 1.5)");
  warp->add_option("--radius", radius, "ball radius (default 1)");
  warp->add_option("--center", center, "ball centre x,y,z (default 0,0,0)");
  warp->add_option("--views", views, "CxR (default 8x8)");
  warp->add_option("--size", size, "WxH (default 128x128)");
  warp->add_option("--encoding", encoding, ".lsf output: rgba16f (default) | rgba32f");
  double coverage = lf::SphereWarpOptions{}.coverage;
  warp->add_option("--coverage", coverage, "st half-width in radii (default 1.25)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << kUsage;
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << kUsage;
    return 0;
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    // An option no subcommand knows: the closest one the help lists.
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.size() > 1 && a[0] == '-' && msg.find(a) != std::string::npos) {
        msg += lightshop::compiler::option_suggestion(a, kUsage);
        break;
      }
    }
    std::fprintf(stderr, "lsfield: error[%s]: %s\nTry 'lsfield --help' for more information.\n",
                 lf::codes::usage, msg.c_str());
    return 2;
  }

  try {
    refuse_overwriting(out, src);
    if (*info) return cmd_info(src, json, format);
    if (*imp) {
      lf::ImportOptions o;
      pair_option(grid, "--grid", o.grid_cols, o.grid_rows);
      o.pattern = pattern;
      o.parameters = parameters;
      o.viewcone_degrees = viewcone;
      if (format == "rgbd") {
        o.rgbd.depth = rgbd_depth;
        pair_option(views, "--views", o.rgbd.cols, o.rgbd.rows);
        o.rgbd.baseline = baseline;
        o.rgbd.fov_degrees = fov;
        if (imp->count("--focus")) o.rgbd.focus = focus;
        o.rgbd.near_depth = near_depth;
        o.rgbd.far_depth = far_depth;
        if (!depth_curve.empty()) o.rgbd.linear = lf::rgbd_depth_curve_linear(depth_curve);
        refuse_overwriting(out, rgbd_depth);
      } else {
        for (const char* name :
             {"--depth", "--views", "--baseline", "--fov", "--focus", "--near", "--far", "--depth-curve"})
          if (imp->count(name)) usage_error(std::string("`") + name + "` applies to `import rgbd` only");
      }
      o.progress = progress_for("importing");
      lf::Imported r = lf::import_any(format, src, o);
      for (const std::string& w : r.warnings) std::fprintf(stderr, "%s\n", w.c_str());
      write_output(r.lightfield, out, r.manifest, encoding);
      return 0;
    }
    if (*pack) {
      if (!lf::is_lsf_path(out)) usage_error("the output of `pack` must end in .lsf");
      lf::LoadOptions lo;
      lo.format = format;
      lo.progress = progress_for("loading");
      lf::LightField field = lf::load(src, lo);
      lf::Manifest m;
      std::error_code ec;
      if (fs::exists(fs::symlink_status(fs::path(src) / "lightfield.toml", ec)) && format.empty())
        m = lf::read_manifest((fs::path(src) / "lightfield.toml").string());
      lf::save_lsf(field, out, encoding_option(encoding, default_encoding(field)), m, progress_for("packing"),
                   g_fast_bc);
      report_written(out);
      return 0;
    }
    if (*exp) {
      int qc = 0, qr = 0;
      pair_option(grid, "--grid", qc, qr);
      lf::LoadOptions lo;
      lo.format = format;
      lo.progress = progress_for("loading");
      fs::path written = lf::export_quilt(lf::load(src, lo), out, qc, qr);
      std::cout << written.string() << "\n";
      return 0;
    }
    if (*synth) {
      if (list) {
        for (const auto& s : lf::synth_scenes()) std::cout << s.name << "\t" << s.description << "\n";
        return 0;
      }
      if (scene.empty()) usage_error("`synth` needs a scene NAME (see --list)");
      if (out.empty()) usage_error("`synth` needs -o OUT");
      lf::SynthOptions o;
      pair_option(views, "--views", o.cols, o.rows);
      pair_option(size, "--size", o.width, o.height);
      o.samples = samples;
      if (parameterization == "sphere-plane") o.parameterization = lf::Parameterization::sphere_plane;
      o.progress = progress_for("rendering");
      lf::LightField field = lf::synthesize(scene, o);
      lf::Manifest m;
      m.source = {{"format", "synth"}, {"scene", scene}};
      write_output(field, out, m, encoding);
      return 0;
    }
    if (*depth) {
      lf::DepthEstimateOptions o;
      if (!disparity_range.empty()) {
        auto comma = disparity_range.find(',');
        char* e1 = nullptr;
        char* e2 = nullptr;
        std::string a = disparity_range.substr(0, comma),
                    b = comma == std::string::npos ? "" : disparity_range.substr(comma + 1);
        o.disparity_min = std::strtod(a.c_str(), &e1);
        o.disparity_max = std::strtod(b.c_str(), &e2);
        if (comma == std::string::npos || a.empty() || b.empty() || *e1 || *e2)
          usage_error("`--disparity` must look like -4,4, found `" + disparity_range + "`");
      }
      o.step = depth_step;
      o.threads = threads;
      if (threads < 0 || threads > 256) usage_error("`--threads` must be 0..256");
      const bool pfm = fs::path(out).extension() == ".pfm";
      if (!pfm && !encoding.empty() && !lf::is_lsf_path(out))
        usage_error("--encoding applies to .lsf outputs only");
      lf::LoadOptions lo;
      lo.format = format;
      lo.progress = progress_for("loading");
      lf::LightField field = lf::load(src, lo);
      // The estimate reports its stages ("cost", "smooth"); each gets a line of its own.
      auto stage_progress = std::make_shared<std::pair<std::string, lf::Progress>>();
      o.progress = [stage_progress](const std::string& stage, int done, int total) {
        if (stage_progress->first != stage)
          *stage_progress = {stage, progress_for("estimating depth: " + stage)};
        if (stage_progress->second) stage_progress->second(done, total);
      };
      lf::DisparityMap d = lf::estimate_disparity(field, o);
      if (pfm) {
        lf::write_pfm(out, d.width, d.height, d.values);
        report_written(out);
        return 0;
      }
      field.set_depth(lf::depth_from_centre_disparity(field, d), "lsfield depth");
      lf::Manifest m;
      m.source = {{"depth", "estimated (lsfield depth)"}};
      write_output(field, out, m, encoding);
      return 0;
    }
    if (*warp) {
      lf::SphereWarpOptions o;
      pair_option(views, "--views", o.cols, o.rows);
      pair_option(size, "--size", o.width, o.height);
      o.ior = ior;
      o.radius = radius;
      o.coverage = coverage;
      if (!center.empty()) {
        double c[3];
        if (!parse_vec3(center, c)) usage_error("`--center` must look like x,y,z, found `" + center + "`");
        o.center = {c[0], c[1], c[2]};
      }
      o.progress = progress_for("tracing");
      lf::LightField field = lf::warp_sphere(o);
      lf::Manifest m;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.9g", ior);
      m.source = {{"format", "warp sphere"}, {"ior", buf}};
      write_output(field, out, m, encoding);
      return 0;
    }
  } catch (const lf::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "lsfield: error[%s]: out of memory\n", lf::codes::limit);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lsfield: error[%s]: %s\n", lf::codes::io, e.what());
    return 2;
  }
  return 2;
}
