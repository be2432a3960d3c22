// lsrender: renders a scene and a ray-shading program to an image, a sequence, or a window
// (docs/cli.md). All the work is in the runtime library; this file parses the command line.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/import_files.h"
#include "lightshop/compiler/tokens.h"
#include "lightshop/compiler/vocabulary.h"
#include "lightshop/input/command_line.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/write_file.h"
#include "lightshop/live/window.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/gpu.h"
#include "lightshop/runtime/renderer.h"
#include "lightshop/scene/discovery.h"
#include "lightshop/scene/scene.h"
#include "outputs.h"

namespace compiler = lightshop::compiler;
namespace runtime = lightshop::runtime;
namespace live = lightshop::live;
namespace input = lightshop::input;
namespace scene = lightshop::scene;
namespace fs = std::filesystem;
using lsrender::parse_int;

namespace {

constexpr const char* kUsage =
    "usage: lsrender SCENE.toml SHADER.lsl -o OUT.(png|exr|jpg|tif) [options]\n"
    "       lsrender SCENE.toml SHADER.lsl --frames A-B -o OUT.(mp4|webm|gif) [options]\n"
    "       lsrender SHADER.lsl -o OUT... [options]   (the scene the shader names on its first\n"
    "       line, `// lightshop: scene=PATH`, else scene.toml beside it)\n"
    "\n"
    "Renders a LightShop scene with a ray-shading program, headless.\n"
    "\n"
    "options:\n"
    "  -o OUT                 output image; with --frames, a pattern holding %04d, or one video\n"
    "                         file (.mp4 H.264, .webm VP9, .gif; docs/animation.md)\n"
    "  --size WxH             output size in pixels (default 512x512)\n"
    "  --include-dir DIR      look for the shader's imports in DIR too (repeatable; after the\n"
    "                         importing file's folder, before the scene's include_dirs)\n"
    "  --camera NAME          render through this camera (its name or id) instead of the one the\n"
    "                         program reads; OLD=NAME when it reads several\n"
    "  --set NAME=VALUE       set a uniform (repeatable): 0.5, true, 1,0,0 or [1, 0, 0]\n"
    "  --set CAMERA.KEY=VALUE set a camera attribute by its scene-file key (repeatable), e.g.\n"
    "                         camera0.focal_distance=1.2 or camera0.lens_width=0.3\n"
    "  --mouse X,Y[,BUTTONS]  LiMouse() for headless renders: pixels from the lower-left;\n"
    "                         BUTTONS 0-3 (1 left, 2 right, 3 both; default 0)\n"
    "  --key K                hold key K for LiKeyDown() in headless renders (repeatable): an\n"
    "                         LI_KEY_* name without the prefix: A, 7, SPACE, LEFT, SHIFT, ...\n"
    "  --time T               seconds, for LiTime() and the scene's [[track]]s (default 0)\n"
    "  --frames A-B           render frames A..B; frame N has time T + N/fps\n"
    "  --fps F                frames per second for --frames (default 24)\n"
    "  --overwrite            with --frames: re-render frames already on disk\n"
    "  --backend B            egl (default) | osmesa | cpu (the reference interpreter, no GL)\n"
    "  --gpu N                the EGL device to render on: auto (default: the first hardware\n"
    "                         device, else Mesa's surfaceless llvmpipe) or an index of --list-gpus;\n"
    "                         LIGHTSHOP_GPU=N when the option is not given\n"
    "  --list-gpus            list the EGL devices (index, hardware|software, renderer) and exit\n"
    "  --trace X,Y            print what the program does for pixel X,Y (from the lower-left of\n"
    "                         the --size output) statement by statement, instead of rendering\n"
    "  --trace-format F       text (default) | json (for editors)\n"
    "  --bench N              render N timed frames after a warm-up; the last line printed is\n"
    "                         `frame_ms median=M min=A max=B`\n"
    "  --watch                the live window (docs/live.md): the shader and scene in an editor,\n"
    "                         rebuilt as you type or save, parameters, cameras, screenshots\n"
    "                         (needs an X display; -o is then optional: every full frame is written)\n"
    "  --captures DIR         with --watch: the folder for screenshots and recordings (default .)\n"
    "  --monitor N            with --display and --watch: the panel fullscreen on monitor N (0 the\n"
    "                         primary), pixel for pixel, until Escape (docs/quilts.md)\n"
    "  --color WHEN           diagnostics in colour: auto (default) | always | never\n"
    "  -v, --verbose          also print the renderer used (`lsrender: renderer ...`)\n"
    "  -q, --quiet            no progress lines\n"
    "  -h, --help             show this help\n"
    "  --version              show the version\n"
    "\n"
    "exit status: 0 success, 1 errors in the scene, the program or the render, 2 usage or I/O error\n";

int usage_error(const std::string& message) {
  std::cerr << "lsrender: error: " << message << "\n"
            << "Try 'lsrender --help' for more information.\n";
  return 2;
}

struct Options {
  fs::path scene;
  fs::path shader;
  std::string output;
  int width = 512, height = 512;
  bool size_given = false;  // --size (the panel's size is the calibration's)
  int monitor = -1;         // --monitor: with --display --watch, the monitor the panel fills
  std::string camera;
  std::vector<fs::path> include_dirs;  // --include-dir
  std::vector<std::pair<std::string, std::string>> sets;
  double time = 0;
  std::optional<std::pair<int, int>> frames;
  double fps = 24;
  bool overwrite = false;
  runtime::Backend backend = runtime::Backend::Egl;
  bool cpu = false;                       // --backend cpu
  std::optional<runtime::GpuChoice> gpu;  // --gpu; else LIGHTSHOP_GPU
  bool verbose = false;
  std::optional<std::pair<int, int>> trace;
  bool trace_json = false;
  int bench = 0;
  bool watch = false;
  fs::path captures;  // --captures: where the window's screenshots go
  bool quiet = false;
  bool color = false;
  float mouse[4] = {0, 0, 0, 0};
  std::vector<int> keys;            // LI_KEY_* codes held
  lsrender::OutputOptions outputs;  // --depth, --quilt, --viewcone, --shard (outputs.h)
};

bool parse_double(const std::string& s, double& out) {
  try {
    size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

void print_diagnostics(const lightshop::DiagnosticList& diagnostics, const lightshop::SourceManager& sources,
                       bool color) {
  if (!diagnostics.all().empty()) std::cerr << lightshop::render_human(diagnostics.all(), sources, 20, color);
}

// `X,Y[,BUTTONS]`: LiMouse()'s xy, then z (left button) and w (right button) from the bits of BUTTONS.
bool parse_mouse(const std::string& text, float mouse[4]) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (size_t comma; (comma = text.find(',', begin)) != std::string::npos; begin = comma + 1)
    parts.push_back(text.substr(begin, comma - begin));
  parts.push_back(text.substr(begin));
  double x = 0, y = 0;
  int buttons = 0;
  if (parts.size() < 2 || parts.size() > 3 || !parse_double(parts[0], x) || !parse_double(parts[1], y))
    return false;
  if (parts.size() == 3 && (!parse_int(parts[2], buttons) || buttons > 3)) return false;
  mouse[0] = static_cast<float>(x);
  mouse[1] = static_cast<float>(y);
  mouse[2] = buttons & 1 ? 1.0f : 0.0f;
  mouse[3] = buttons & 2 ? 1.0f : 0.0f;
  return true;
}

// Key names are the standard library's LI_KEY_* constants without the prefix.
constexpr std::string_view kKeyPrefix = "LI_KEY_";
std::optional<int> key_code(const std::string& name) {
  for (const compiler::BuiltinInfo& b : compiler::builtin_info())
    if (b.is_constant && b.name.size() > kKeyPrefix.size() && b.name.starts_with(kKeyPrefix) &&
        b.name.substr(kKeyPrefix.size()) == name)
      return static_cast<int>(b.value);
  return std::nullopt;
}
std::string key_names() {
  std::string names;
  for (const compiler::BuiltinInfo& b : compiler::builtin_info())
    if (b.is_constant && b.name.starts_with(kKeyPrefix))
      names += (names.empty() ? "" : " ") + b.name.substr(kKeyPrefix.size());
  return names;
}

// The files the run reads, by identity (device and inode, so that a link or another name of one
// is found too): the scene, the shader, and each light field of the scene (its file, or the files
// in its folder: the views and the manifest of a folder light field, an HCI folder's views and
// parameters.cfg). A scene that does not load gives only the first two; the render reports it.
using FileIdentity = std::pair<dev_t, ino_t>;
std::map<FileIdentity, fs::path> input_files(const Options& o) {
  std::map<FileIdentity, fs::path> files;
  auto add = [&](const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) files.emplace(FileIdentity{st.st_dev, st.st_ino}, path);
  };
  add(o.scene);
  add(o.shader);
  lightshop::SourceManager sources;
  lightshop::DiagnosticList ignored;
  std::optional<lightshop::scene::Scene> scene = lightshop::scene::load_scene(o.scene, sources, ignored);
  // The files the shader imports, found as the render will find them.
  lightshop::input::ReadResult shader =
      lightshop::input::read_regular_file(o.shader, lightshop::input::kMaxTextFileBytes);
  if (shader) {
    std::vector<fs::path> dirs = o.include_dirs;
    if (scene) dirs.insert(dirs.end(), scene->include_dirs.begin(), scene->include_dirs.end());
    compiler::FileImportLoader loader(compiler::import_search_path(dirs));
    compiler::CompileOptions check;
    check.check_only = true;
    check.validate = false;
    check.imports = &loader;
    const lightshop::FileId file = sources.add(o.shader.string(), std::move(shader.text));
    for (lightshop::FileId f : compiler::compile(sources, file, check).files) add(sources.file(f).path());
  }
  if (!scene) return files;
  for (const lightshop::scene::LightFieldRef& lf : scene->lightfields) {
    std::error_code ec;
    if (!fs::is_directory(lf.path, ec)) {
      add(lf.path);
      continue;
    }
    for (fs::directory_iterator it(lf.path, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec)) add(it->path());
  }
  return files;
}

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

// Loads the scene and the program and applies --camera / --set. False: diagnostics printed.
// `R` is runtime::Renderer (GL) or runtime::CpuRenderer.
template <typename R>
bool prepare(R& r, const Options& o, lightshop::DiagnosticList& diagnostics) {
  if (!r.load_scene(o.scene, diagnostics)) return false;
  r.set_include_dirs(o.include_dirs);
  if (!r.load_program(o.shader, diagnostics)) return false;
  // After the program: --camera replaces the camera it reads.
  if (!o.camera.empty() && !r.set_view_camera(o.camera, diagnostics)) return false;
  r.clear_uniform_overrides();
  bool ok = r.set_texts(o.sets, diagnostics);
  diagnostics.append(r.warnings());
  std::copy(std::begin(o.mouse), std::end(o.mouse), r.frame().mouse);
  std::fill(std::begin(r.frame().keys), std::end(r.frame().keys), 0u);
  for (int k : o.keys) r.frame().keys[k / 32] |= 1u << (k % 32);
  return ok;
}

int watch(const Options& o) {
  live::WindowOptions w;
  w.session.scene = o.scene;
  w.session.shader = o.shader;
  w.session.sets = o.sets;
  w.session.camera = o.camera;
  w.session.include_dirs = o.include_dirs;
  w.width = o.width;
  w.height = o.height;
  w.time = o.time;
  w.refine = o.outputs.accumulate;
  w.output = o.output;
  w.depth = o.outputs.depth;
  w.quiet = o.quiet;
  w.gpu = o.gpu;
  if (!o.captures.empty()) w.captures = o.captures;
  if (const char* probe = std::getenv("LIGHTSHOP_LIVE_PROBE")) w.probe = probe;
  return live::run_window(w, g_stop);
}

// Single images, sequences and --bench, on either backend.
template <typename R>
int render(R& renderer, const Options& o, const std::string& description) {
  if constexpr (std::is_same_v<R, runtime::Renderer>)
    if (o.outputs.calibration)  // before the program loads: it is written with display rays
      renderer.set_display(runtime::DisplayRays{
          *o.outputs.calibration, o.outputs.viewcone.value_or(o.outputs.calibration->view_cone_degrees)});
  lightshop::DiagnosticList diagnostics;
  bool ok = prepare(renderer, o, diagnostics);
  print_diagnostics(diagnostics, renderer.sources(), o.color);
  if (!ok) return 1;

  if (o.bench > 0) {
    lsrender::set_time(renderer, o.time);
    renderer.draw(o.width, o.height);  // warm-up: llvmpipe compiles the shader at the first draw
    std::vector<double> ms;
    for (int i = 0; i < o.bench; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      renderer.draw(o.width, o.height);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    if (!o.output.empty()) {
      const runtime::Image image = renderer.read_back();
      runtime::write_image(image, o.output, o.outputs.depth);
      lsrender::warn_alpha_dropped(image, o.output);
    }
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                      : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
    std::printf("renderer %s\n", description.c_str());
    std::printf("frame_ms median=%.3f min=%.3f max=%.3f\n", median, sorted.front(), sorted.back());
    return 0;
  }

  return lsrender::write_outputs(renderer, o.outputs, [] { return g_stop != 0; });
}

// --display --watch: the panel, fullscreen on its monitor, until the window closes, Escape, or a
// signal (docs/quilts.md, "On the display").
int panel_window(const Options& o) {
  const runtime::DisplayCalibration& cal = *o.outputs.calibration;
  const int monitor = std::max(0, o.monitor);
  auto context = runtime::create_fullscreen_context(monitor, "LightShop panel");
  runtime::Renderer renderer(*context);
  renderer.set_display(runtime::DisplayRays{cal, o.outputs.viewcone.value_or(cal.view_cone_degrees)});
  lightshop::DiagnosticList diagnostics;
  bool ok = prepare(renderer, o, diagnostics);
  print_diagnostics(diagnostics, renderer.sources(), o.color);
  if (!ok) return 1;
  int ww = 0, wh = 0;
  context->window_size(ww, wh);
  if (ww != cal.screen_width || wh != cal.screen_height)
    std::fprintf(
        stderr,
        "lsrender: warning: monitor %d is %dx%d, the calibration's panel %dx%d: the panel is scaled to "
        "fit, and its pixels are not the lenticules' (--monitor N picks the display)\n",
        monitor, ww, wh, cal.screen_width, cal.screen_height);
  if (!o.quiet)
    std::fprintf(stderr, "lsrender: the panel on monitor %d (%dx%d); Escape or Ctrl-C ends it\n", monitor, ww,
                 wh);
  renderer.frame().time = o.time;
  const int shown = runtime::show_panel(renderer, *context, cal, [] { return g_stop != 0; });
  if (!o.quiet)
    std::fprintf(stderr, "lsrender: showed %d frame%s of the panel\n", shown, shown == 1 ? "" : "s");
  return 0;
}

int run(const Options& o) {
  if (o.watch && o.outputs.calibration) return panel_window(o);
  if (o.watch) return watch(o);
  if (o.cpu || o.trace) {
    runtime::CpuRenderer renderer;
    if (!o.trace) {
      if (o.verbose) std::cerr << "lsrender: renderer cpu (reference interpreter)\n";
      return render(renderer, o, "cpu (reference interpreter)");
    }
    lightshop::DiagnosticList diagnostics;
    bool ok = prepare(renderer, o, diagnostics);
    print_diagnostics(diagnostics, renderer.sources(), o.color);
    if (!ok) return 1;
    lsrender::set_time(renderer, o.time);
    lightshop::interp::Tracer t = renderer.trace(o.trace->first, o.trace->second, o.width, o.height);
    std::cout << (o.trace_json ? lightshop::interp::trace_json(t, renderer.sources())
                               : lightshop::interp::trace_text(t, renderer.sources(), isatty(STDOUT_FILENO)));
    return 0;
  }
  auto context = runtime::create_context(o.backend, 512, 512, "LightShop", o.gpu);
  if (o.verbose) std::cerr << "lsrender: renderer " << context->description() << "\n";
  runtime::Renderer renderer(*context);
  return render(renderer, o, context->description());
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  std::string color = "auto";
  lightshop::input::CommandLine args(argc, argv);
  while (args.next()) {
    const std::string a = args.current();
    auto value = [&](std::string& out) { return args.take_value(out); };
    std::string v;
    if (auto parsed = lsrender::parse_output_option(args, o.outputs, v);
        parsed != lsrender::Parsed::NotMine) {
      if (parsed == lsrender::Parsed::Error) return usage_error(v);
    } else if (a == "-h" || a == "--help") {
      std::string usage = kUsage;
      usage.insert(usage.find("  --backend B"), lsrender::kOutputUsage);
      std::cout << usage;
      return 0;
    } else if (a == "--version") {
      std::cout << "lsrender " << compiler::version() << "\n";
      return 0;
    } else if (a == "-o") {
      if (!value(o.output)) return usage_error("-o needs a file name");
    } else if (a == "--size") {
      o.size_given = true;
      if (!value(v)) return usage_error("--size needs WxH");
      size_t x = v.find('x');
      if (x == std::string::npos || !parse_int(v.substr(0, x), o.width) ||
          !parse_int(v.substr(x + 1), o.height) || o.width < 1 || o.height < 1)
        return usage_error("--size must be WxH with positive integers, e.g. 512x512 (got `" + v + "`)");
      if (o.width > runtime::kMaxOutputSide || o.height > runtime::kMaxOutputSide)
        return usage_error("--size " + v + " is larger than the limit of " +
                           std::to_string(runtime::kMaxOutputSide) + " pixels a side");
    } else if (a == "--camera") {
      if (!value(o.camera)) return usage_error("--camera needs a camera name");
    } else if (a == "--set") {
      if (!value(v)) return usage_error("--set needs NAME=VALUE");
      size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        return usage_error("--set must be NAME=VALUE (got `" + v + "`)");
      o.sets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--mouse") {
      if (!value(v)) return usage_error("--mouse needs X,Y or X,Y,BUTTONS");
      if (!parse_mouse(v, o.mouse))
        return usage_error(
            "--mouse must be X,Y or X,Y,BUTTONS: pixels from the lower-left and 0-3 (1 left, 2 right), "
            "e.g. 100,50,1 (got `" +
            v + "`)");
    } else if (a == "--key") {
      if (!value(v)) return usage_error("--key needs a key name such as A or SPACE");
      std::optional<int> code = key_code(v);
      if (!code)
        return usage_error("unknown key `" + v + "` (an LI_KEY_* name without the prefix: " + key_names() +
                           ")");
      o.keys.push_back(*code);
    } else if (a == "--include-dir") {
      if (!value(v) || v.empty()) return usage_error("--include-dir needs a folder");
      if (!fs::is_directory(v)) return usage_error("--include-dir `" + v + "` is not a folder");
      o.include_dirs.emplace_back(v);
    } else if (a == "--time") {
      if (!value(v) || !parse_double(v, o.time)) return usage_error("--time needs a number of seconds");
    } else if (a == "--frames") {
      if (!value(v)) return usage_error("--frames needs A-B");
      size_t dash = v.find('-');
      int first = 0, last = 0;
      if (dash == std::string::npos || !parse_int(v.substr(0, dash), first) ||
          !parse_int(v.substr(dash + 1), last) || last < first)
        return usage_error("--frames must be A-B, whole numbers with 0 <= A <= B <= 999999999 (got `" + v +
                           "`)");
      o.frames = {first, last};
    } else if (a == "--fps") {
      if (!value(v) || !parse_double(v, o.fps) || o.fps <= 0)
        return usage_error("--fps needs a positive number");
    } else if (a == "--overwrite") {
      o.overwrite = true;
    } else if (a == "--backend") {
      if (!value(v)) return usage_error("--backend needs egl, osmesa or cpu");
      auto b = runtime::parse_backend(v);
      o.cpu = v == "cpu";
      if (!o.cpu && (!b || *b == runtime::Backend::Window))
        return usage_error("unknown backend `" + v + "` (egl, osmesa or cpu)");
      if (b) o.backend = *b;
    } else if (a == "--gpu") {
      if (!value(v))
        return usage_error("--gpu needs auto or a device index (`lsrender --list-gpus` lists them)");
      std::string why;
      o.gpu = runtime::parse_gpu(v, "--gpu", why);
      if (!o.gpu) {
        std::cerr << "lsrender: error[" << runtime::codes::gpu << "]: " << why << "\n";
        return 2;
      }
    } else if (a == "--list-gpus") {
      try {
        const std::vector<runtime::GpuDevice> devices = runtime::list_gpus();
        std::cout << runtime::describe_gpus(devices);
        if (devices.empty())
          std::cerr
              << "lsrender: EGL lists no devices here (it lacks EGL_EXT_device_enumeration); rendering uses "
                 "Mesa's surfaceless platform\n";
      } catch (const runtime::Error& e) {
        std::cerr << "lsrender: error[" << e.code() << "]: " << e.what() << "\n";
        return e.exit_code();
      }
      return 0;
    } else if (a == "-v" || a == "--verbose") {
      o.verbose = true;
    } else if (a == "--trace") {
      if (!value(v)) return usage_error("--trace needs X,Y");
      size_t comma = v.find(',');
      int x = 0, y = 0;
      if (comma == std::string::npos || !parse_int(v.substr(0, comma), x) ||
          !parse_int(v.substr(comma + 1), y))
        return usage_error("--trace must be X,Y with pixel coordinates from the lower-left (got `" + v +
                           "`)");
      o.trace = {x, y};
    } else if (a == "--trace-format") {
      if (!value(v) || (v != "text" && v != "json"))
        return usage_error("--trace-format must be text or json");
      o.trace_json = v == "json";
    } else if (a == "--bench") {
      if (!value(v) || !parse_int(v, o.bench) || o.bench < 1 || o.bench > 100000)
        return usage_error("--bench needs a frame count from 1 to 100000");
    } else if (a == "--watch") {
      o.watch = true;
    } else if (a == "--monitor") {
      if (!value(v) || !parse_int(v, o.monitor, 3))
        return usage_error("--monitor needs a monitor number (0 the primary)");
    } else if (a == "--captures") {
      if (!value(v)) return usage_error("--captures needs a folder");
      o.captures = v;
    } else if (a == "--color") {
      if (!value(color) || (color != "auto" && color != "always" && color != "never"))
        return usage_error("--color must be auto, always or never");
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (a.size() > 1 && a[0] == '-') {
      return usage_error(
          "unknown option `" + a + "`" +
          lightshop::compiler::option_suggestion(a, std::string(kUsage) + lsrender::kOutputUsage));
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() == 1) {
    // Only the shader: its scene is found as lsc and the language server find it.
    o.shader = positional[0];
    input::ReadResult shader = input::read_regular_file(o.shader, input::kMaxTextFileBytes);
    if (shader.status == input::ReadStatus::too_large) {
      // The program's error, E0005, as lsc and a render with the scene given report it.
      lightshop::SourceManager sources;
      lightshop::DiagnosticList too_large;
      std::error_code ec;
      lightshop::compiler::report_program_too_large(too_large, sources.add(o.shader.string(), ""),
                                                    fs::file_size(o.shader, ec));
      std::cerr << lightshop::render_human(too_large.all(), sources);
      return 1;
    }
    if (!shader) {
      std::cerr << "lsrender: error: " << o.shader.string() << ": " << shader.message << "\n";
      return 2;
    }
    std::optional<scene::SceneLocation> found = scene::find_scene(shader.text, o.shader.string());
    if (!found)
      return usage_error(
          "no scene given, and " + o.shader.string() +
          " names none (`// lightshop: scene=PATH` on its first line) and has no scene.toml beside it");
    o.scene = found->path;
    if (!o.quiet) std::cerr << "lsrender: " << scene::describe(*found) << "\n";
  } else if (positional.size() == 2) {
    o.scene = positional[0];
    o.shader = positional[1];
    // A program where the scene goes (the order swapped) would be read as TOML, and its first
    // line reported as a TOML error.
    if (o.scene.extension() == ".lsl")
      return usage_error("`" + o.scene.string() +
                         "` is a program, where the scene goes: the order is SCENE.toml SHADER.lsl" +
                         (o.shader.extension() == ".toml"
                              ? " (here: " + o.shader.string() + " " + o.scene.string() + ")"
                              : std::string()));
  } else {
    return usage_error("expected SCENE.toml and SHADER.lsl (or only SHADER.lsl)");
  }
  o.color = color == "always" || (color == "auto" && isatty(STDERR_FILENO));
  if (o.trace) {
    if (o.trace->first >= o.width || o.trace->second >= o.height)
      return usage_error("--trace " + std::to_string(o.trace->first) + "," + std::to_string(o.trace->second) +
                         " is outside the " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                         " output");
    if (!o.output.empty() || o.frames || o.bench || o.watch)
      return usage_error(
          "--trace prints one pixel's trace; it cannot be combined with -o, --frames, --bench or --watch");
  }
  if (o.gpu && (o.cpu || o.backend != runtime::Backend::Egl))
    return usage_error("--gpu picks an EGL device; it cannot be combined with --backend osmesa or cpu");
  if (o.gpu && o.trace)
    return usage_error("--trace runs the reference interpreter; it cannot be combined with --gpu");
  if (o.cpu && o.watch)
    return usage_error("--watch needs a window: it cannot be combined with --backend cpu");
  if (o.output.empty() && o.bench == 0 && !o.watch && !o.trace) return usage_error("-o OUT is required");
  const bool video = !o.output.empty() && runtime::video_format(o.output);
  if (!o.output.empty() && !video && !o.outputs.aov_depth && !runtime::is_supported_image_path(o.output))
    return usage_error("cannot tell the image type of `" + o.output +
                       "` (use .png, .jpg, .tif or .exr, or .mp4, .webm or .gif for a video)");
  if (video) {
    if (o.bench || o.watch || o.trace)
      return usage_error("a video output cannot be combined with --bench or --watch");
  } else if (o.frames) {
    size_t at = 0, length = 0;
    int width = 0;
    if (o.output.empty() || !lsrender::frame_pattern(o.output, at, length, width))
      return usage_error("--frames needs -o with one %04d (or %d) where the frame number goes");
    if (o.bench || o.watch) return usage_error("--frames cannot be combined with --bench or --watch");
  } else if (o.output.find('%') != std::string::npos) {
    return usage_error("-o holds a `%` pattern but --frames was not given");
  }
  if (!o.outputs.display.empty()) {
    if (o.size_given)
      return usage_error(
          "--display renders at the panel's size (the calibration's screenW x screenH): --size does not "
          "apply");
    if (o.cpu || o.trace)
      return usage_error(
          "--display needs a GL backend (egl or osmesa): it cannot be combined with --backend cpu or "
          "--trace");
    if (o.watch && !o.output.empty())
      return usage_error(
          "--display --watch shows the panel on its monitor: -o does not apply (render it without --watch)");
    try {
      o.outputs.calibration = runtime::load_display_calibration(o.outputs.display);
    } catch (const runtime::Error& e) {
      std::cerr << (e.location().empty() ? std::string("lsrender") : e.location()) << ": error[" << e.code()
                << "]: " << e.message() << "\n";
      return e.exit_code();
    }
    o.width = o.outputs.calibration->screen_width;
    o.height = o.outputs.calibration->screen_height;
  }
  if (o.monitor >= 0 && (!o.watch || o.outputs.display.empty()))
    return usage_error("--monitor applies to --display with --watch (the panel's window)");
  o.outputs.output = o.output;
  o.outputs.width = o.width;
  o.outputs.height = o.height;
  o.outputs.time = o.time;
  o.outputs.frames = o.frames;
  o.outputs.fps = o.fps;
  o.outputs.overwrite = o.overwrite;
  o.outputs.quiet = o.quiet;
  // The panel's window (--display --watch) is no live window: the outputs' checks see a still render.
  if (std::string why =
          lsrender::check_outputs(o.outputs, o.bench > 0 || (o.watch && o.outputs.display.empty()));
      !why.empty())
    return usage_error(why);
  // A sequence makes its folders as it goes; a single image or a video needs its folder.
  if (!o.output.empty() && (!o.frames || video)) {
    fs::path parent = fs::path(o.output).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec)) {
      std::cerr << "lsrender: error: " << parent.string() << ": no such folder for the output\n";
      return 2;
    }
  }
  for (const fs::path& p : {o.scene, o.shader}) {
    // A FIFO, a device or a symlink loop is refused before anything opens it.
    if (std::string problem = lightshop::input::regular_file_problem(p); !problem.empty()) {
      std::cerr << "lsrender: error: " << p.string() << ": " << problem << "\n";
      return 2;
    }
  }
  if (!o.output.empty()) {
    // Every file the run would write is checked before anything renders: a folder, FIFO or
    // device there, a name too long for its temporary file, or one of the inputs (the scene,
    // the shader, a light field's files) it would replace.
    const std::map<FileIdentity, fs::path> inputs = input_files(o);
    for (const fs::path& out : lsrender::output_paths(o.outputs)) {
      if (std::string why = lightshop::input::output_problem(out); !why.empty()) {
        std::cerr << "lsrender: error[" << runtime::codes::image_write << "]: " << out.string() << ": " << why
                  << "\n";
        return 2;
      }
      struct stat st {};
      if (::stat(out.c_str(), &st) != 0) continue;  // nothing there: no input either
      if (auto in = inputs.find(FileIdentity{st.st_dev, st.st_ino}); in != inputs.end())
        return usage_error("the output `" + out.string() + "` is the input `" + in->second.string() +
                           "`; refusing to overwrite it");
    }
  }

  // A sequence stops after the frame in progress (every finished frame is a whole file) and a
  // window closes cleanly; a single image is simply abandoned, which the atomic write makes safe.
  if (o.frames || o.watch) {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
  }
  try {
    return run(o);
  } catch (const runtime::Error& e) {
    if (!e.location().empty())
      std::cerr << e.location() << ": error[" << e.code() << "]: " << e.message() << "\n";
    else
      std::cerr << "lsrender: error[" << e.code() << "]: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    // Not the allocator's words: what ran out, and how large the output is.
    const long long w = o.outputs.quilt ? static_cast<long long>(o.outputs.quilt->cols) * o.width : o.width,
                    h = o.outputs.quilt ? static_cast<long long>(o.outputs.quilt->rows) * o.height : o.height;
    std::cerr << "lsrender: error[" << runtime::codes::memory
              << "]: out of memory: the process could not get the "
              << "memory this render needs (its " << (o.outputs.quilt ? "quilt" : "image") << " of " << w
              << "x" << h << " pixels is " << (w * h * 16) / (1 << 20) << " MiB as float RGBA)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "lsrender: error: " << e.what() << "\n";
    return 1;
  }
}
