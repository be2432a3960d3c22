#include "outputs.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <type_traits>

#include "lightshop/input/progress.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/camera_depth.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"

namespace lsrender {
namespace fs = std::filesystem;
namespace lf = lightshop::lightfield;
namespace scene = lightshop::scene;

const char* const kOutputUsage =
    "  --depth D              sample depth: 8 | 16 | half | float (default 8, EXR half); PNG holds\n"
    "                         8 or 16, TIFF any, EXR half or float, JPEG 8. Integer depths are\n"
    "                         sRGB with straight alpha, half and float linear premultiplied\n"
    "  --quilt CxR            render a Looking Glass quilt of C x R views from a horizontal sweep\n"
    "                         of the view camera (docs/quilts.md); --size is one view; the name\n"
    "                         gets `_qsCxRaASPECT` before its extension\n"
    "  --viewcone DEG         with --quilt: the angle the cameras span, degrees (default 35); `fit`:\n"
    "                         the widest that keeps them on the sampled light fields' camera planes\n"
    "  --accumulate N         a program that reads LiFrameIndex() is drawn N times (frames 0..N-1)\n"
    "                         and the frames averaged (default 256; 1 to 4096; docs/language.md)\n"
    "  --quality Q            a video's quality, 0 (smallest) to 100 (best; default 65: H.264 CRF 18,\n"
    "                         VP9 CRF 22); GIF has none (docs/animation.md)\n"
    "  --shard I/N            with --frames A-B: render only frames A+I, A+I+N, ... (0 <= I < N)\n"
    "  --shard slurm          I and N from the Slurm array task (docs/farm.md)\n"
    "  --focus-at X,Y         focus the view camera at the depth seen through pixel X,Y (from the\n"
    "                         lower-left, as --trace), then render (docs/depth.md)\n"
    "  --aov depth            -o FILE.exr or FILE.pfm is the depth the camera's rays meet, one\n"
    "                         float channel, +inf where nothing (docs/depth.md)\n"
    "  --rgbd                 -o holds colour and depth side by side (Looking Glass RGB-D: depth\n"
    "                         on the right, nearest white)\n"
    "  --display FILE         the panel image of a Looking Glass from its calibration (visual.json):\n"
    "                         every subpixel's own ray, no quilt (docs/quilts.md); the size is the\n"
    "                         panel's; --viewcone DEG replaces the calibration's viewCone\n";

bool parse_int(const std::string& s, int& out, size_t max_digits) {
  if (s.empty() || s.size() > max_digits) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  out = std::stoi(s);
  return true;
}

namespace {

std::string frame_path(const std::string& pattern, size_t at, size_t length, int width, int frame) {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < width)
    number.insert(0, static_cast<size_t>(width) - number.size(), '0');
  return pattern.substr(0, at) + number + pattern.substr(at + length);
}

// The file an output path names once a quilt's suffix is added.
fs::path final_path(const OutputOptions& o, const std::string& path) {
  if (!o.quilt) return path;
  return lf::quilt_path(path, o.quilt->cols, o.quilt->rows, static_cast<double>(o.width) / o.height);
}

}  // namespace

void warn_alpha_dropped(const runtime::Image& image, const fs::path& path) {
  static bool warned = false;  // once a run: a sequence's frames would all say it
  if (warned) return;
  if (std::string w = runtime::alpha_dropped_warning(image, path); !w.empty()) {
    std::cerr << "lsrender: warning: " << w << "\n";
    warned = true;
  }
}

namespace {

// --focus-at X,Y: the view camera's focal distance set to the depth its ray through the pixel's
// centre meets (docs/depth.md, "Depth out").
template <typename R>
void focus_at(R& renderer, const OutputOptions& o, const runtime::CameraDepth& depth, int camera) {
  const auto [x, y] = *o.focus_at;
  const std::string where = "--focus-at " + std::to_string(x) + "," + std::to_string(y);
  std::vector<scene::Camera> cameras = renderer.scene().cameras;
  if (camera < 0 || camera >= static_cast<int>(cameras.size()))
    throw runtime::Error(runtime::codes::camera, where + ": the scene has no camera to focus");
  const std::optional<runtime::CameraDepth::Focus> focus =
      depth.focus(cameras[size_t(camera)], o.width, o.height, x, y);
  if (!focus)
    throw runtime::Error(runtime::codes::lightfield_depth,
                         where +
                             ": the camera's ray through that pixel meets no depth in the light fields the "
                             "program samples");
  // As a --set of the camera's focus: it holds at every frame, over a track of it (a focus pull).
  const std::string key =
      cameras[size_t(camera)].form == scene::Camera::Form::LookAt ? "focus_distance" : "focal_distance";
  char value[40];
  std::snprintf(value, sizeof value, "%.17g", focus->distance);
  lightshop::DiagnosticList diagnostics;
  if (!renderer.set_text(std::to_string(camera) + "." + key, value, diagnostics)) {
    const lightshop::Diagnostic& d = diagnostics.all().front();
    throw runtime::Error(d.code, where + ": " + d.message);
  }
  if (!o.quiet)
    std::fprintf(stderr, "lsrender: %s: depth %.6g, focal distance %.6g\n", where.c_str(), focus->depth,
                 focus->distance);
}

// One frame's image, or its quilt (with the views' progress on a terminal).
template <typename R>
runtime::Quilt render_one(R& renderer, const OutputOptions& o) {
  if constexpr (std::is_same_v<R, runtime::Renderer>)
    if (o.calibration) return {runtime::render_panel(renderer, *o.calibration, o.accumulate), {}};
  if (!o.quilt) return {runtime::render_accumulated(renderer, o.width, o.height, o.accumulate), {}};
  runtime::QuiltLayout layout = *o.quilt;
  layout.frames = o.accumulate;
  input::Progress progress("lsrender", "quilt view", o.quiet);
  return runtime::render_quilt(renderer, o.width, o.height, layout,
                               [&](int done, int views) { progress.update(done, views); });
}

template <typename R>
void write_one(R& renderer, const OutputOptions& o, const fs::path& path) {
  runtime::Quilt q = render_one(renderer, o);
  const auto attributes =
      o.quilt ? runtime::quilt_attributes(q) : std::vector<std::pair<std::string, std::string>>{};
  runtime::write_image(q.image, path, o.depth, attributes);
  warn_alpha_dropped(q.image, path);
}

// The frames of the range, each rendered and handed to one encoder; the file appears when the
// last is in. A stop (Ctrl-C) abandons it: a video is one file, so half of one is none.
template <typename R>
int write_video(R& renderer, const OutputOptions& o, const fs::path& path,
                const std::function<bool()>& stop) {
  const int first = o.frames->first, last = o.frames->second;
  runtime::VideoOptions v;
  v.width = o.quilt ? o.quilt->cols * o.width : o.width;
  v.height = o.quilt ? o.quilt->rows * o.height : o.height;
  v.fps = o.fps;
  v.quality = o.quality.value_or(runtime::kDefaultVideoQuality);
  runtime::VideoWriter video(path, v);
  input::Progress progress("lsrender", "encoding " + path.string() + ", frame", o.quiet);
  for (int frame = first; frame <= last; ++frame) {
    if (stop()) {
      progress.done();
      std::fprintf(stderr, "lsrender: stopped after %d of %d frames; %s not written\n", video.frames(),
                   last - first + 1, path.string().c_str());
      return 1;
    }
    set_time(renderer, o.time + frame / o.fps);
    progress.done();  // a quilt's views draw their own line
    video.add(render_one(renderer, o).image);
    progress.update(frame - first + 1, last - first + 1);
  }
  video.finish();
  progress.done();
  input::report_written("lsrender", video.destination(), o.quiet);
  return 0;
}

}  // namespace

template <typename R>
void set_time(R& renderer, double t) {
  lightshop::DiagnosticList diagnostics;
  if (renderer.set_time(t, diagnostics) || diagnostics.all().empty()) return;
  const lightshop::Diagnostic& d = diagnostics.all().front();
  std::string location;
  if (d.span.file < renderer.sources().size()) {
    const lightshop::SourceFile& file = renderer.sources().file(d.span.file);
    const auto at = file.position(d.span.begin);
    location = file.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  }
  throw runtime::Error(d.code, location, d.message);
}

template void set_time(runtime::Renderer&, double);
template void set_time(runtime::CpuRenderer&, double);

Parsed parse_output_option(input::CommandLine& args, OutputOptions& o, std::string& error) {
  const std::string a = args.current();
  if (a == "--rgbd") {
    o.rgbd = true;
    return Parsed::Yes;
  }
  if (a == "--focus-at" || a == "--aov") {
    std::string v;
    if (!args.take_value(v)) {
      error = a == "--aov" ? "--aov needs `depth`" : "--focus-at needs X,Y";
      return Parsed::Error;
    }
    if (a == "--aov") {
      if (v != "depth") {
        error = "--aov must be `depth` (got `" + v + "`)";
        return Parsed::Error;
      }
      o.aov_depth = true;
      return Parsed::Yes;
    }
    const size_t comma = v.find(',');
    int x = 0, y = 0;
    if (comma == std::string::npos || !parse_int(v.substr(0, comma), x) ||
        !parse_int(v.substr(comma + 1), y)) {
      error = "--focus-at must be X,Y with pixel coordinates from the lower-left (got `" + v + "`)";
      return Parsed::Error;
    }
    o.focus_at = {x, y};
    return Parsed::Yes;
  }
  if (a != "--depth" && a != "--quilt" && a != "--viewcone" && a != "--shard" && a != "--accumulate" &&
      a != "--quality" && a != "--display")
    return Parsed::NotMine;
  std::string v;
  if (!args.take_value(v)) {
    error = a + (a == "--depth"        ? " needs 8, 16, half or float"
                 : a == "--quilt"      ? " needs CxR, e.g. 8x6"
                 : a == "--viewcone"   ? " needs an angle in degrees"
                 : a == "--accumulate" ? " needs a number of frames, e.g. 256"
                 : a == "--quality"    ? " needs a number from 0 to 100"
                 : a == "--display"    ? " needs a calibration file (a Looking Glass visual.json)"
                                       : " needs I/N or slurm");
    return Parsed::Error;
  }
  if (a == "--display") {
    o.display = v;
  } else if (a == "--depth") {
    auto d = runtime::parse_image_depth(v);
    if (!d) {
      error = "--depth must be 8, 16, half or float (got `" + v + "`)";
      return Parsed::Error;
    }
    o.depth = *d;
  } else if (a == "--quilt") {
    size_t x = v.find('x');
    int c = 0, r = 0;
    if (x == std::string::npos || !parse_int(v.substr(0, x), c, 6) || !parse_int(v.substr(x + 1), r, 6) ||
        c < 1 || r < 1) {
      error = "--quilt must be CxR with positive integers, e.g. 8x6 (got `" + v + "`)";
      return Parsed::Error;
    }
    if (c * static_cast<long long>(r) > lf::kMaxViewsPerSide) {
      error = "--quilt " + v + " has more than " + std::to_string(lf::kMaxViewsPerSide) + " views";
      return Parsed::Error;
    }
    runtime::QuiltLayout layout;
    layout.cols = c;
    layout.rows = r;
    o.quilt = layout;
  } else if (a == "--viewcone" && v == "fit") {
    o.viewcone_fit = true;
    o.viewcone.reset();
  } else if (a == "--viewcone") {
    o.viewcone_fit = false;
    double d = 0;
    try {
      size_t used = 0;
      d = std::stod(v, &used);
      if (used != v.size()) d = 0;
    } catch (...) {
      d = 0;
    }
    if (!(d > 0 && d < 180)) {
      error = "--viewcone must be an angle between 0 and 180 degrees, or `fit` (got `" + v + "`)";
      return Parsed::Error;
    }
    o.viewcone = d;
  } else if (a == "--accumulate") {
    int n = 0;
    if (!parse_int(v, n, 6) || !runtime::frame_count_error(n).empty()) {
      error = "--accumulate needs a number of frames from 1 to " + std::to_string(runtime::kMaxFrameCount) +
              " (got `" + v + "`)";
      return Parsed::Error;
    }
    o.accumulate = n;
  } else if (a == "--quality") {
    int q = 0;
    if (!parse_int(v, q, 3) || q > runtime::kMaxVideoQuality) {
      error = "--quality must be a whole number from 0 to " + std::to_string(runtime::kMaxVideoQuality) +
              " (got `" + v + "`)";
      return Parsed::Error;
    }
    o.quality = q;
  } else {
    o.shard_text = v;
  }
  return Parsed::Yes;
}

bool frame_pattern(const std::string& pattern, size_t& at, size_t& length, int& width) {
  at = std::string::npos;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    size_t j = i + 1;
    int w = 0;
    // `%d` or `%0Nd`: a width without the 0 would mean space padding, which file names never want.
    if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') return false;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && j - i < 4)
      w = w * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || at != std::string::npos) return false;
    at = i;
    length = j + 1 - i;
    width = w;
    i = j;
  }
  return at != std::string::npos;
}

std::optional<runtime::VideoFormat> video_output(const OutputOptions& o) {
  return o.output.empty() ? std::nullopt : runtime::video_format(o.output);
}

namespace {

// The rules a video output adds; "" when fine.
std::string check_video(const OutputOptions& o) {
  const std::optional<runtime::VideoFormat> format = video_output(o);
  if (!format) return o.quality ? "--quality applies to a video output (-o .mp4, .webm or .gif) only" : "";
  if (std::string why = runtime::video_support(); !why.empty()) return why;
  if (!o.frames) return "a video needs --frames A-B (e.g. --frames 1-96 --fps 24)";
  if (o.output.find('%') != std::string::npos)
    return "a video is one file: -o names it without a `%` frame number";
  if (o.shard_text)
    return "--shard splits a sequence of image files between machines; a video is one file. Render the "
           "shards as images (-o 'frames/%04d.png') and join them with scripts/slurm/collect.sh "
           "(docs/farm.md)";
  if (o.overwrite) return "--overwrite applies to image sequences; a video is always written whole";
  if (o.depth != runtime::ImageDepth::Default)
    return "--depth applies to images; a video's frames are 8-bit sRGB";
  const long long count = static_cast<long long>(o.frames->second) - o.frames->first + 1;
  if (count > runtime::kMaxVideoFrames)
    return "--frames " + std::to_string(o.frames->first) + "-" + std::to_string(o.frames->second) + " is " +
           std::to_string(count) + " frames, more than a video's limit of " +
           std::to_string(runtime::kMaxVideoFrames);
  runtime::VideoOptions v;
  v.width = o.quilt ? o.quilt->cols * o.width : o.width;
  v.height = o.quilt ? o.quilt->rows * o.height : o.height;
  v.fps = o.fps;
  v.quality = o.quality.value_or(runtime::kDefaultVideoQuality);
  return runtime::video_options_error(*format, v);
}

}  // namespace

std::string check_outputs(OutputOptions& o, bool interactive) {
  if (!o.display.empty()) {
    if (o.quilt) return "--display renders the panel itself, no quilt: it cannot be combined with --quilt";
    if (interactive) return "--display cannot be combined with --bench";
    if (o.viewcone_fit)
      return "--viewcone fit applies to --quilt only; with --display give the cone in degrees";
    if (o.focus_at || o.aov_depth || o.rgbd)
      return "--display cannot be combined with --focus-at, --aov depth or --rgbd";
  }
  if (o.frames) {
    const long long count = static_cast<long long>(o.frames->second) - o.frames->first + 1;
    if (count > runtime::kMaxSequenceFrames)
      return "--frames " + std::to_string(o.frames->first) + "-" + std::to_string(o.frames->second) + " is " +
             std::to_string(count) + " frames, more than the limit of " +
             std::to_string(runtime::kMaxSequenceFrames) + " for one sequence";
  }
  if ((o.viewcone || o.viewcone_fit) && !o.quilt && o.display.empty())
    return "--viewcone applies to --quilt and --display only";
  if (o.quilt) {
    if (interactive) return "--quilt cannot be combined with --bench or --watch";
    o.quilt->view_cone_degrees = o.viewcone.value_or(lf::kQuiltViewConeDegrees);  // `fit`: set once loaded
    const long long w = static_cast<long long>(o.quilt->cols) * o.width,
                    h = static_cast<long long>(o.quilt->rows) * o.height;
    // Within what `lsfield import quilt` reads back.
    if (w > lf::kMaxImageSide || h > lf::kMaxImageSide)
      return "--quilt " + std::to_string(o.quilt->cols) + "x" + std::to_string(o.quilt->rows) + " of " +
             std::to_string(o.width) + "x" + std::to_string(o.height) + " views is " + std::to_string(w) +
             "x" + std::to_string(h) + " pixels, more than " + std::to_string(lf::kMaxImageSide) + " a side";
  }
  if (o.shard_text) {
    if (!o.frames) return "--shard needs --frames A-B";
    std::string error;
    auto shard = runtime::parse_shard(*o.shard_text, error);
    if (!shard) return error;
    o.shard = *shard;
  }
  if (std::string why = check_video(o); !why.empty()) return why;
  if (o.focus_at || o.aov_depth || o.rgbd) {
    const std::string which = o.focus_at ? "--focus-at" : o.aov_depth ? "--aov depth" : "--rgbd";
    if (interactive) return which + " cannot be combined with --bench or --watch";
    if (o.focus_at && (o.focus_at->first >= o.width || o.focus_at->second >= o.height))
      return "--focus-at " + std::to_string(o.focus_at->first) + "," + std::to_string(o.focus_at->second) +
             " is outside the " + std::to_string(o.width) + "x" + std::to_string(o.height) + " output";
    if ((o.aov_depth || o.rgbd) && (o.frames || o.quilt))
      return std::string(o.aov_depth ? "--aov depth" : "--rgbd") +
             " writes one image: it cannot be combined with --frames or --quilt";
    if (o.aov_depth && o.rgbd) return "--aov depth and --rgbd are two outputs: give one";
    std::string ext = fs::path(o.output).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (o.aov_depth) {
      if (ext != ".exr" && ext != ".pfm") return "--aov depth writes .exr or .pfm (got `" + o.output + "`)";
      if (o.depth != runtime::ImageDepth::Default) return "--aov depth writes float: --depth does not apply";
      return "";
    }
    if (o.rgbd && ext != ".png" && ext != ".tif" && ext != ".tiff")
      return "--rgbd writes .png or .tif (got `" + o.output + "`)";
  }
  if (!o.output.empty()) {
    if (std::string why = runtime::image_depth_error(o.output, o.depth); !why.empty()) return why;
    if (o.quilt) {
      // A name that says another layout is refused before anything renders.
      size_t at = 0, length = 0;
      int width = 0;
      std::string probe = o.frames && !video_output(o) && frame_pattern(o.output, at, length, width)
                              ? frame_path(o.output, at, length, width, 0)
                              : o.output;
      try {
        final_path(o, probe);
      } catch (const lf::Error& e) {
        return e.file() + ": " + e.message();
      }
    }
  } else if (o.depth != runtime::ImageDepth::Default) {
    return "--depth needs -o";
  }
  return "";
}

std::vector<fs::path> output_paths(const OutputOptions& o) {
  if (!o.frames || video_output(o)) return {final_path(o, o.output)};
  size_t at = 0, length = 0;
  int width = 0;
  frame_pattern(o.output, at, length, width);
  std::vector<fs::path> paths;
  for (int frame : runtime::shard_frames(o.frames->first, o.frames->second, o.shard))
    paths.push_back(final_path(o, frame_path(o.output, at, length, width, frame)));
  return paths;
}

namespace {

// A quilt's view cone against the camera planes of the light fields the program samples: the one
// `--viewcone fit` asks for, or a warning when the cone given (or the default) sweeps the lens
// off a plane (docs/quilts.md, "Real captures").
template <typename R>
void check_view_cone(const R& renderer, OutputOptions& o) {
  const std::vector<scene::Camera>& cameras = renderer.scene().cameras;
  const size_t slot = static_cast<size_t>(renderer.view_camera());
  const scene::Camera camera = slot < cameras.size() ? cameras[slot] : scene::Camera{};
  const scene::CameraFrame center = scene::camera_frame(camera, static_cast<double>(o.width) / o.height);
  const std::vector<runtime::ViewConeFit> fits =
      runtime::view_cone_fits(center, renderer.scene(), renderer.sampled_colour_geometries());
  const runtime::ViewConeFit* tightest = nullptr;
  for (const runtime::ViewConeFit& f : fits)
    if (!tightest || f.view_cone_degrees < tightest->view_cone_degrees) tightest = &f;
  auto named = [](const runtime::ViewConeFit& f) {
    return f.name.empty() ? "light field " + std::to_string(f.lightfield) : "light field `" + f.name + "`";
  };
  char numbers[256];
  if (o.viewcone_fit) {
    if (!tightest)
      throw runtime::Error(
          runtime::codes::view_cone,
          "--viewcone fit: the view camera's lens centre lies on the camera plane of no light "
          "field the program samples, so no cone follows from them; give the cone in degrees",
          2);
    if (!(tightest->view_cone_degrees > 1e-6))
      throw runtime::Error(
          runtime::codes::view_cone,
          "--viewcone fit: the view camera sits on the edge of " + named(*tightest) +
              "'s camera plane, so every sweep leaves it; move the camera inside, or give the "
              "cone in degrees",
          2);
    o.quilt->view_cone_degrees = tightest->view_cone_degrees;
    std::snprintf(numbers, sizeof numbers,
                  "%.4g° (±%.4g along the camera's right axis at focus distance %.4g)",
                  tightest->view_cone_degrees, tightest->half_width, center.focal_distance);
    if (!o.quiet)
      std::fprintf(stderr, "lsrender: --viewcone fit: %s, from %s\n", numbers, named(*tightest).c_str());
    return;
  }
  if (!tightest || o.quilt->view_cone_degrees <= tightest->view_cone_degrees * (1 + 1e-9)) return;
  const double reach =
      center.focal_distance * std::tan(o.quilt->view_cone_degrees * 3.14159265358979323846 / 360);
  std::snprintf(
      numbers, sizeof numbers,
      "the quilt's %.4g° view cone moves the lens ±%.4g along the camera's right axis, past the camera "
      "plane of ",
      o.quilt->view_cone_degrees, reach);
  std::string message = numbers + named(*tightest);
  std::snprintf(
      numbers, sizeof numbers,
      " (±%.4g around the view camera): the outer views see beyond the capture; --viewcone %.4g (or "
      "--viewcone fit) keeps the sweep on it",
      tightest->half_width, tightest->view_cone_degrees);
  std::fprintf(stderr, "lsrender: warning[%s]: %s%s\n", runtime::codes::view_cone, message.c_str(), numbers);
}

}  // namespace

template <typename R>
int write_outputs(R& renderer, const OutputOptions& given, const std::function<bool()>& stop) {
  OutputOptions o = given;
  std::optional<runtime::CameraDepth> depth;
  if (o.focus_at || o.aov_depth || o.rgbd) {
    lightshop::DiagnosticList diagnostics;
    depth = runtime::CameraDepth::load(renderer.scene(), renderer.interface().lightfields_used, diagnostics);
    if (!depth) {
      const lightshop::Diagnostic& d = diagnostics.all().front();
      throw runtime::Error(d.code, d.message + (d.notes.empty() ? "" : "; " + d.notes.front().message));
    }
  }
  const int camera = renderer.view_camera();
  set_time(renderer, o.time);  // --focus-at and the view cone see the scene at the first frame's time
  if (o.focus_at) focus_at(renderer, o, *depth, camera);
  if (o.quilt) check_view_cone(renderer, o);
  const std::vector<fs::path> paths = output_paths(o);
  if (video_output(o)) return write_video(renderer, o, paths.front(), stop);
  if (o.aov_depth || o.rgbd) {
    set_time(renderer, o.time);
    const runtime::DepthImage map = depth->image(renderer.scene(), camera, o.width, o.height);
    if (o.aov_depth) {
      runtime::write_depth_image(map, paths.front());
    } else {
      const runtime::Image colour = runtime::render_accumulated(renderer, o.width, o.height, o.accumulate);
      runtime::write_image(runtime::rgbd_image(colour, map), paths.front(), o.depth);
    }
    input::report_written("lsrender", paths.front(), o.quiet);
    return 0;
  }
  if (!o.frames) {
    set_time(renderer, o.time);
    write_one(renderer, o, paths.front());
    input::report_written("lsrender", paths.front(), o.quiet);
    return 0;
  }
  const std::vector<int> frames = runtime::shard_frames(o.frames->first, o.frames->second, o.shard);
  const int total = static_cast<int>(frames.size());
  if (!o.quiet && o.shard.count > 1)
    std::fprintf(stderr, "lsrender: shard %d/%d: %d of frames %d-%d\n", o.shard.index, o.shard.count, total,
                 o.frames->first, o.frames->second);
  int done = 0, skipped = 0;
  auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < frames.size(); ++i) {
    if (stop()) break;
    const int frame = frames[i];
    const fs::path& path = paths[i];
    std::error_code ec;
    // Only a file counts as a frame on disk: a folder or FIFO of its name is refused by
    // write_image (and by lsrender before it renders anything).
    if (!o.overwrite && fs::is_regular_file(path, ec)) {
      ++skipped;
      continue;
    }
    // The sequence's folders are made as needed (`-o 'frames/%04d.png'`).
    if (path.has_parent_path() && !fs::is_directory(path.parent_path(), ec)) {
      fs::create_directories(path.parent_path(), ec);
      std::error_code again;
      if (ec && !fs::is_directory(path.parent_path(), again))  // another task may have made it
        throw runtime::Error(runtime::codes::image_write,
                             path.parent_path().string() + ": cannot make the folder: " + ec.message(), 2);
    }
    set_time(renderer, o.time + frame / o.fps);
    write_one(renderer, o, path);
    ++done;
    if (!o.quiet) {
      double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "lsrender: frame %d (%d/%d) %s, %.2f s/frame\n", frame, done + skipped, total,
                   path.string().c_str(), elapsed / done);
    }
  }
  if (!o.quiet && skipped > 0)
    std::fprintf(stderr, "lsrender: %d frame%s already on disk (use --overwrite to re-render)\n", skipped,
                 skipped == 1 ? "" : "s");
  if (!o.quiet) std::fprintf(stderr, "lsrender: rendered %d frame%s\n", done, done == 1 ? "" : "s");
  return stop() ? 1 : 0;
}

template int write_outputs(runtime::Renderer&, const OutputOptions&, const std::function<bool()>&);
template int write_outputs(runtime::CpuRenderer&, const OutputOptions&, const std::function<bool()>&);

}  // namespace lsrender
