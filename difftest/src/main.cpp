// lsdiff: differential testing. Random programs (or saved ones) are compiled for every target
// (glslang validates each; spirv-val the SPIR-V), rendered by llvmpipe through EGL and by the
// reference interpreter, and compared per pixel. Mismatches are reduced to small programs
// (docs/debugging.md, "Differential testing").
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/vocabulary.h"
#include "lightshop/diagnostics/codes.h"
#include "lightshop/difftest/generator.h"
#include "lightshop/difftest/gl_worker.h"
#include "lightshop/difftest/reduce.h"
#include "lightshop/input/command_line.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/temporaries.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/synth.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

namespace fs = std::filesystem;

// lsdiff is the difftest library's own tool: its code lives in the library's namespace, where the
// other libraries' namespaces are named as they are.
namespace lightshop::difftest {
namespace {

constexpr const char* kUsage =
    "usage: lsdiff [--seed S] [--count N] [options]      random programs from seeds S, S+1, ...\n"
    "       lsdiff --replay FILE.lsl...                  saved programs (regression tests)\n"
    "\n"
    "Renders each program with llvmpipe (EGL) and with the reference interpreter and compares\n"
    "them per pixel; compiles it for every target first (glslang; spirv-val for SPIR-V).\n"
    "\n"
    "options:\n"
    "  --size WxH          image size (default 8x8)\n"
    "  --tolerance T       largest difference per channel: T + T * |value| (default 0.002)\n"
    "  --reduce DIR        where each mismatch, reduced to a small program, is saved\n"
    "                      (default lsdiff-reduced in the current folder)\n"
    "  --no-reduce         report mismatches without reducing them\n"
    "  --reduce-trials N   candidates the reducer may try per mismatch (default 3000)\n"
    "  --coverage          print what the programs used (constructs and library functions)\n"
    "  --generate-only     only generate (no compiling or rendering) and print the coverage;\n"
    "                      exit status 1 when some construct or function was never produced\n"
    "  --spirv-env ENV     spirv-val's --target-env (default opengl4.5); `none` skips spirv-val\n"
    "  --print             print each program before running it\n"
    "  -q, --quiet         only the summary\n"
    "\n"
    "exit status: 0 every program agreed, 1 a mismatch or a rejected program, 2 usage\n";

struct Options {
  uint64_t seed = 1;
  int count = 100;
  int width = 8, height = 8;
  double tolerance = 0.002;
  std::string reduce_dir = "lsdiff-reduced";
  int reduce_trials = 3000;
  bool coverage = false;
  std::string spirv_env = "opengl4.5";
  bool print = false;
  bool quiet = false;
  bool generate_only = false;
  std::vector<std::string> replay;
};

// The scene every program sees (generator.h): two cameras, cards, the glass ball's ray table and a
// flat light field with depth.
struct World {
  scene::Scene scene;
  lightfield::LightField cards;
  lightfield::LightField ball;
  lightfield::LightField flat;
};

// The names programs are checked against: camera `view` and `ballcam`, light fields `cards` (a
// colour light field) and `ball` (a ray table).
compiler::SceneSymbols scene_symbols(const scene::Scene& scene) {
  return scene::symbols(scene, [](const scene::LightFieldRef& ref) {
    return ref.id == 1 ? compiler::LightFieldContent::RayTable : compiler::LightFieldContent::Color;
  });
}

World make_world() {
  World w;
  scene::Camera view;
  view.name = "view";
  view.id = 0;
  view.lens_width = 1.0;
  view.lens_height = 1.0;
  view.focal_distance = 1.0;
  scene::Camera ballcam;
  ballcam.name = "ballcam";
  ballcam.id = 1;
  ballcam.position = {0.0, 0.0, 4.0};
  ballcam.lower_left = {-0.1, -0.1, 3.0};
  ballcam.right = {0.2, 0.0, 0.0};
  ballcam.up = {0.0, 0.2, 0.0};
  w.scene.cameras = {view, ballcam};
  scene::LightFieldRef cards;
  cards.name = "cards";
  cards.id = 0;
  scene::LightFieldRef ball;
  ball.name = "ball";
  ball.id = 1;
  // `flat`: synth's plane on the st plane, exact depth everywhere; clamped, so that every ray
  // meets a depth (LiSampleDepth is then continuous in the ray, and tolerances apply).
  scene::LightFieldRef flat;
  flat.name = "flat";
  flat.id = 2;
  flat.wrap = scene::Wrap::clamp;
  w.scene.lightfields = {cards, ball, flat};
  lightfield::SynthOptions so;
  so.cols = so.rows = 4;
  so.width = so.height = 32;
  so.samples = 1;
  w.cards = lightfield::synthesize("refocus", so);
  w.flat = lightfield::synthesize("plane", so);
  lightfield::SphereWarpOptions wo;
  wo.cols = wo.rows = 4;
  wo.width = wo.height = 32;
  w.ball = lightfield::warp_sphere(wo);
  return w;
}

template <typename R>
void set_frame(R& r) {
  r.frame().time = 0.5;
  r.frame().mouse[0] = 3.5f;
  r.frame().mouse[1] = 2.5f;
  r.frame().mouse[2] = 1.0f;
  r.frame().keys[65 / 32] |= 1u << (65 % 32);  // LI_KEY_A is down
}

// The errors of a list (warnings such as "never used" are expected in generated programs).
std::string errors(const lightshop::DiagnosticList& list, const lightshop::SourceManager& sources) {
  std::vector<lightshop::Diagnostic> only;
  for (const auto& d : list.all())
    if (d.severity == lightshop::Severity::Error) only.push_back(d);
  return lightshop::render_human(only, sources, 3, false);
}

struct Verdict {
  enum Kind { Agree, Mismatch, Rejected, DriverCrash, Invalid } kind = Agree;
  std::string detail;
  bool finite = true;  // both images hold finite values only (the generator's programs always do)
};

// A program the driver takes longer than this over is reported as a driver failure: the
// generator's programs render 8x8 pixels in well under a second.
constexpr int kGlTimeoutSeconds = 120;

class Tester {
 public:
  Tester(const Options& o)
      : o_(o), world_(make_world()), gl_([this] { return gl_job(); }, kGlTimeoutSeconds) {
    // Registered (input/temporaries.h) before it is made, so a SIGINT or SIGTERM removes it too.
    scratch_ = std::make_unique<lightshop::input::Temporary>(
        fs::temp_directory_path() / ("lsdiff." + std::to_string(getpid())),
        lightshop::input::TemporaryKind::folder);
    tmp_ = scratch_->path();
    fs::create_directories(tmp_);
    std::string probe = "command -v spirv-val >/dev/null 2>&1";
    have_spirv_val_ = o.spirv_env != "none" && std::system(probe.c_str()) == 0;
  }
  bool have_spirv_val() const { return have_spirv_val_; }

  // `text` as program `name`: compiled for every target (only for GLSL 4.50 with
  // `check_targets` false, as when reducing), then rendered both ways.
  Verdict run(const std::string& name, const std::string& text, bool check_targets = true) {
    std::string spirv_failure;
    lightshop::SourceManager sources;
    lightshop::FileId file = sources.add(name, text);
    compiler::SceneSymbols symbols = program_symbols();
    std::vector<compiler::Target> targets = {compiler::Target::Glsl450};
    if (check_targets)
      targets.insert(targets.end(),
                     {compiler::Target::Glsl330, compiler::Target::GlslEs300, compiler::Target::SpirV});
    auto t0 = Clock::now();
    for (compiler::Target t : targets) {
      compiler::CompileOptions options;
      options.target = t;
      options.scene = &symbols;
      compiler::CompileResult r = compiler::compile(sources, file, options);
      if (!r.ok) {
        bool internal = false;
        for (const auto& d : r.diagnostics.all()) internal = internal || d.code.rfind("E9", 0) == 0;
        return {internal ? Verdict::Rejected : Verdict::Invalid,
                std::string(compiler::target_name(t)) + ": " + errors(r.diagnostics, sources)};
      }
      if (t == compiler::Target::SpirV && have_spirv_val_) {
        auto v0 = Clock::now();
        spirv_failure = validate_spirv(r.spirv);
        times_.spirv_val += seconds_since(v0);
      }
    }
    times_.targets += seconds_since(t0);
    runtime::Image gl, cpu;
    // A loop limit (docs/language.md, "Loops and their limit") is an error after the frame, the
    // same on both: its message names the loop, the pixels and the first of them.
    std::string gl_stop, cpu_stop;
    auto loop_stop = [](const runtime::Error& e, std::string& into) {
      if (e.code() != runtime::codes::loop_limit) return false;
      into = e.what();
      return true;
    };
    try {
      auto c0 = Clock::now();
      runtime::CpuRenderer c;  // cheap, and its sources do not pile up over a long run
      c.set_scene(world_.scene);
      c.set_lightfield(0, world_.cards);
      c.set_lightfield(1, world_.ball);
      c.set_lightfield(2, world_.flat);
      lightshop::DiagnosticList dc;
      if (!c.set_program_source(name, text, dc))
        return {Verdict::Invalid, "interpreter: " + errors(dc, c.sources())};
      set_frame(c);
      try {
        cpu = c.render(o_.width, o_.height, 1);
      } catch (const runtime::Error& e) {
        if (!loop_stop(e, cpu_stop)) throw;
      }
      times_.interpreter += seconds_since(c0);
      auto g0 = Clock::now();
      difftest::GlOutcome g = gl_.run(name, text);
      times_.llvmpipe += seconds_since(g0);
      switch (g.kind) {
        case difftest::GlOutcome::Rendered:
          gl = std::move(g.image);
          break;
        case difftest::GlOutcome::LoopStop:
          gl_stop = g.message;
          break;
        case difftest::GlOutcome::Rejected:
          return {Verdict::Rejected, "GL: " + g.message};
        case difftest::GlOutcome::Crashed:
        case difftest::GlOutcome::TimedOut:
          return {Verdict::DriverCrash, "llvmpipe: " + g.message};
      }
    } catch (const std::exception& e) {
      return {Verdict::Rejected, std::string("render: ") + e.what()};
    }
    if (gl_stop != cpu_stop)
      return {Verdict::Mismatch,
              "loop limits: llvmpipe " + (gl_stop.empty() ? "finished" : "stopped: " + gl_stop) +
                  "; interpreter " + (cpu_stop.empty() ? "finished" : "stopped: " + cpu_stop)};
    if (!gl_stop.empty()) {
      ++loop_stops_;
      return {};  // the same error at the same loop: no image to compare
    }
    Verdict v = compare(gl, cpu);
    if (v.kind == Verdict::Agree && !spirv_failure.empty()) return {Verdict::Rejected, spirv_failure};
    return v;
  }

  // Where the time went, summed over every program run.
  struct Times {
    double targets = 0, spirv_val = 0, llvmpipe = 0, interpreter = 0;
  };
  const Times& times() const { return times_; }
  int loop_stops() const { return loop_stops_; }

  Verdict compare(const runtime::Image& gl, const runtime::Image& cpu) const {
    int bad = 0;
    bool finite = true;
    std::string first;
    for (int y = 0; y < gl.height; ++y)
      for (int x = 0; x < gl.width; ++x) {
        const float* a = gl.pixel(x, y);
        const float* b = cpu.pixel(x, y);
        for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(a[k]) && std::isfinite(b[k]);
        for (int k = 0; k < 4; ++k) {
          const double limit = o_.tolerance + o_.tolerance * std::max(std::fabs(a[k]), std::fabs(b[k]));
          const bool ok = std::fabs(static_cast<double>(a[k]) - b[k]) <= limit;
          if (ok) continue;
          if (bad++ == 0) {
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "pixel (%d, %d) from the lower-left: llvmpipe (%.6g, %.6g, %.6g, %.6g), "
                          "interpreter (%.6g, %.6g, %.6g, %.6g)",
                          x, gl.height - 1 - y, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
            first = buf;
          }
          break;
        }
      }
    if (bad == 0) return {};
    return {Verdict::Mismatch,
            std::to_string(bad) + " of " + std::to_string(gl.width * gl.height) +
                " pixels differ; first: " + first,
            finite};
  }

  // A small program that still mismatches (reduce.h): every candidate is compiled and rendered
  // both ways, and kept when the two renders still differ with finite values only (a candidate
  // that made NaN or infinity has left the programs' defined domain: not the same difference).
  // A driver crash reduces the same way, to a small program that still crashes the driver.
  std::string reduce(const std::string& name, const std::string& text, Verdict::Kind kind,
                     difftest::ReduceStats& stats) {
    compiler::SceneSymbols symbols = program_symbols();
    compiler::CompileOptions options;
    options.scene = &symbols;
    return difftest::reduce_program(
        text, options,
        [&](const std::string& candidate) {
          const Verdict v = run(name, candidate, false);
          return v.kind == kind && v.finite;
        },
        &stats, o_.reduce_trials);
  }

 private:
  using Clock = std::chrono::steady_clock;

  compiler::SceneSymbols program_symbols() const { return scene_symbols(world_.scene); }
  static double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }

  // What the GL worker runs (gl_worker.h), set up in the worker: one renderer for every program,
  // the scene and its light fields set (and uploaded) once, each program replacing the last.
  // The renderer compiles the program from its source, as lsrender does: its errors, and a loop
  // limit's message, then name the program's file and line, as the interpreter's do.
  difftest::GlWorker::Job gl_job() {
    auto context = std::shared_ptr<runtime::Context>(runtime::create_context(runtime::Backend::Egl));
    auto renderer = std::make_shared<runtime::Renderer>(*context);
    // 8-bit colour decoded exactly by the texture unit (GL_SRGB8_ALPHA8), as the reference
    // sampler decodes it: the default linear 8-bit texels trade precision for speed
    // (docs/performance.md), which is not what is being compared.
    renderer->set_texel_format(runtime::TexelFormat::Srgb);
    renderer->set_scene(world_.scene);
    renderer->set_lightfield(0, world_.cards);
    renderer->set_lightfield(1, world_.ball);
    renderer->set_lightfield(2, world_.flat);
    return [this, context, renderer](const std::string& name, const std::string& text) {
      using Outcome = difftest::GlOutcome;
      lightshop::DiagnosticList d;
      if (!renderer->set_program_source(name, text, d))
        return Outcome{Outcome::Rejected, errors(d, renderer->sources()), {}};
      set_frame(*renderer);
      try {
        return Outcome{Outcome::Rendered, {}, renderer->render(o_.width, o_.height)};
      } catch (const runtime::Error& e) {
        if (e.code() != runtime::codes::loop_limit) throw;
        return Outcome{Outcome::LoopStop, e.what(), {}};
      }
    };
  }

  // "" when spirv-val accepts the module, else its findings.
  std::string validate_spirv(const std::vector<uint32_t>& spirv) const {
    const fs::path spv = tmp_ / "program.spv";
    {
      std::ofstream out(spv, std::ios::binary);
      out.write(reinterpret_cast<const char*>(spirv.data()), static_cast<std::streamsize>(spirv.size() * 4));
    }
    const fs::path log = tmp_ / "spirv-val.log";
    std::string cmd =
        "spirv-val --target-env " + o_.spirv_env + " '" + spv.string() + "' > '" + log.string() + "' 2>&1";
    if (std::system(cmd.c_str()) == 0) return "";
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    return "spirv-val (" + o_.spirv_env + "): " + ss.str();
  }

  Options o_;
  World world_;
  Times times_;
  int loop_stops_ = 0;  // programs both stopped with the same loop-limit error
  difftest::GlWorker gl_;
  std::unique_ptr<lightshop::input::Temporary> scratch_;  // the folder spirv-val's files go in
  fs::path tmp_;
  bool have_spirv_val_ = false;
};

bool parse_size(const std::string& v, int& w, int& h) {
  size_t x = v.find('x');
  if (x == std::string::npos) return false;
  try {
    w = std::stoi(v.substr(0, x));
    h = std::stoi(v.substr(x + 1));
  } catch (...) {
    return false;
  }
  return w > 0 && h > 0 && w <= 256 && h <= 256;
}

int usage_error(const std::string& m) {
  std::cerr << "lsdiff: error: " << m << "\nTry 'lsdiff --help' for more information.\n";
  return 2;
}

// The whole of `text` as a number of type T (`1e3` is not a seed, `nan` not a tolerance).
template <typename T>
bool whole_number(const std::string& text, T& out) {
  T v{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(v)) return false;
  out = v;
  return true;
}

}  // namespace

int lsdiff_main(int argc, char** argv) {
  Options o;
  lightshop::input::CommandLine args(argc, argv);
  while (args.next()) {
    const std::string a = args.current();
    auto value = [&](std::string& out) { return args.take_value(out); };
    std::string v;
    try {
      if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--seed") {
        if (!value(v) || !whole_number(v, o.seed)) return usage_error("--seed needs a whole number >= 0");
      } else if (a == "--count") {
        if (!value(v) || !whole_number(v, o.count) || o.count < 1)
          return usage_error("--count needs a positive whole number");
      } else if (a == "--size") {
        if (!value(v) || !parse_size(v, o.width, o.height))
          return usage_error("--size must be WxH, at most 256x256");
      } else if (a == "--tolerance") {
        if (!value(v) || !whole_number(v, o.tolerance) || o.tolerance < 0)
          return usage_error("--tolerance needs a finite number >= 0");
      } else if (a == "--reduce") {
        if (!value(o.reduce_dir)) return usage_error("--reduce needs a folder");
      } else if (a == "--reduce-trials") {
        if (!value(v) || !whole_number(v, o.reduce_trials) || o.reduce_trials < 1)
          return usage_error("--reduce-trials needs a positive whole number");
      } else if (a == "--no-reduce") {
        o.reduce_dir.clear();
      } else if (a == "--coverage") {
        o.coverage = true;
      } else if (a == "--spirv-env") {
        if (!value(o.spirv_env))
          return usage_error("--spirv-env needs an environment (spirv-val --help lists them)");
      } else if (a == "--generate-only") {
        o.generate_only = true;
        o.coverage = true;
      } else if (a == "--print") {
        o.print = true;
      } else if (a == "-q" || a == "--quiet") {
        o.quiet = true;
      } else if (a == "--replay") {
        for (const std::string* next; (next = args.peek()) && next->rfind('-', 0) != 0;)
          args.take_value(o.replay.emplace_back());
        if (o.replay.empty()) return usage_error("--replay needs program files");
      } else {
        return usage_error("unknown argument `" + a + "`" + compiler::option_suggestion(a, kUsage));
      }
    } catch (...) {
      return usage_error("cannot read the value of " + a);
    }
  }

  // The --reduce folder is made when the first mismatch is kept: what is at its path already must
  // be a folder (a file, device or FIFO there is refused now, before any program runs).
  if (!o.reduce_dir.empty()) {
    std::error_code ec;
    const fs::file_status st = fs::status(o.reduce_dir, ec);
    if (fs::exists(st) && !fs::is_directory(st))
      return usage_error("--reduce " + o.reduce_dir + ": is not a folder");
  }

  auto print_coverage = [&](const std::map<std::string, long>& coverage) {
    std::vector<std::string> keys = difftest::construct_names();
    for (const auto& b : compiler::builtin_info())
      if (!b.is_constant) keys.push_back(b.name);
    std::vector<std::string> missing;
    std::cout << "coverage (uses over " << o.count << " programs: " << difftest::construct_names().size()
              << " constructs, then the library's functions):\n";
    for (const std::string& k : keys) {
      auto it = coverage.find(k);
      const long c = it == coverage.end() ? 0 : it->second;
      std::printf("  %-28s %ld\n", k.c_str(), c);
      if (c == 0) missing.push_back(k);
    }
    std::cout << "never produced: " << missing.size();
    for (size_t i = 0; i < missing.size(); ++i) std::cout << (i == 0 ? " (" : ", ") << missing[i];
    std::cout << (missing.empty() ? "\n" : ")\n");
    return static_cast<int>(missing.size());
  };
  // A program past the compiler's limits is generated again (generator.h): a random program
  // can have more loops one after another than a driver compiles in reasonable time.
  const compiler::SceneSymbols symbols = scene_symbols(make_world().scene);
  difftest::GeneratorOptions generator_options;
  generator_options.accept = [&symbols](const std::string& text) {
    SourceManager sources;
    compiler::CompileOptions options;
    options.scene = &symbols;
    options.check_only = true;
    options.validate = false;
    const compiler::CompileResult r = compiler::compile(sources, sources.add("generated.lsl", text), options);
    // The compiler's budgets (E0500 to E0503) are the codes of phase "budgets" in the registry.
    for (const auto& d : r.diagnostics.all())
      for (const codes::CodeInfo& c : codes::kAll)
        if (c.code == d.code && c.phase == "budgets") return false;
    return true;
  };
  if (o.generate_only) {
    std::map<std::string, long> coverage;
    for (int n = 0; n < o.count; ++n)
      for (const auto& [k, c] :
           difftest::generate_program(o.seed + static_cast<uint64_t>(n), generator_options).coverage)
        coverage[k] += c;
    return print_coverage(coverage) > 0 ? 1 : 0;
  }
  try {
    Tester tester(o);
    if (!o.quiet && !tester.have_spirv_val() && o.spirv_env != "none")
      std::cerr << "lsdiff: spirv-val not found: SPIR-V is validated by glslang only\n";
    int agree = 0, failures = 0, invalid = 0;
    std::map<std::string, long> coverage;
    auto t0 = std::chrono::steady_clock::now();
    auto report = [&](const std::string& name, const Verdict& v) {
      if (v.kind == Verdict::Agree) {
        ++agree;
        return;
      }
      if (v.kind == Verdict::Invalid)
        ++invalid;
      else
        ++failures;
      const char* what = v.kind == Verdict::Mismatch      ? "mismatch"
                         : v.kind == Verdict::Rejected    ? "rejected"
                         : v.kind == Verdict::DriverCrash ? "driver crash"
                                                          : "invalid program";
      std::cerr << name << ": " << what << ": " << v.detail << "\n";
    };
    // Every mismatch is reduced and kept (unless --no-reduce): the small program goes to the
    // --reduce folder, ready to be moved to tests/difftest/regressions/.
    int reduced = 0;
    auto keep_reduced = [&](const std::string& name, const std::string& text, const Verdict& v,
                            const std::string& origin) {
      if (o.reduce_dir.empty() || (v.kind != Verdict::Mismatch && v.kind != Verdict::DriverCrash)) return;
      difftest::ReduceStats stats;
      const auto r0 = std::chrono::steady_clock::now();
      std::string small = tester.reduce(name, text, v.kind, stats);
      const double r_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      const Verdict now = tester.run(name, small);  // what the small program shows, every target checked
      std::error_code made;
      fs::create_directories(o.reduce_dir, made);
      if (made || !fs::is_directory(o.reduce_dir, made))
        throw runtime::Error(runtime::codes::image_write, "cannot make the folder " + o.reduce_dir, 2);
      const fs::path out = fs::path(o.reduce_dir) / fs::path(name).filename();
      std::ostringstream f;
      f << "// reduced by lsdiff from " << origin << " (" << std::count(text.begin(), text.end(), '\n')
        << " lines, " << stats.trials << " candidates tried): " << now.detail << "\n"
        << small;
      // The output rule of every tool (input/write_file.h): a temporary file renamed onto it.
      if (std::string problem = lightshop::input::write_file_atomically(out, f.str()); !problem.empty())
        throw runtime::Error(runtime::codes::image_write, out.string() + ": " + problem, 2);
      ++reduced;
      std::cerr << "  reduced to " << std::count(small.begin(), small.end(), '\n') << " lines in "
                << stats.trials << " trials (" << static_cast<int>(r_seconds) << " s): " << out.string()
                << "\n";
    };
    if (!o.replay.empty()) {
      for (const std::string& path : o.replay) {
        // The reader of every tool: a regular file within the program size limit, so /dev/zero
        // or a FIFO is refused at once rather than read for ever.
        lightshop::input::ReadResult in =
            lightshop::input::read_regular_file(path, lightshop::input::kMaxTextFileBytes);
        if (!in) {
          std::cerr << "lsdiff: error: " << path << ": " << in.message << "\n";
          return 2;
        }
        const std::string text = std::move(in.text);
        Verdict v = tester.run(path, text);
        // A mismatch not yet understood is kept as a test with `// expect: mismatch` at the top:
        // it passes while it still mismatches, and fails once it agrees (then drop the line).
        if (text.find("// expect: mismatch") != std::string::npos) {
          if (v.kind == Verdict::Mismatch)
            v = {};
          else if (v.kind == Verdict::Agree)
            v = {Verdict::Rejected, "agrees now: remove its `// expect: mismatch` line"};
        } else {
          keep_reduced(path, text, v, path);
        }
        report(path, v);
      }
    } else {
      for (int n = 0; n < o.count; ++n) {
        const uint64_t seed = o.seed + static_cast<uint64_t>(n);
        difftest::GeneratedProgram p = difftest::generate_program(seed, generator_options);
        for (const auto& [k, c] : p.coverage) coverage[k] += c;
        const std::string name = "seed-" + std::to_string(seed) + ".lsl";
        if (o.print) std::cout << "// " << name << "\n" << p.text << std::flush;  // before a crash
        Verdict v = tester.run(name, p.text);
        report(name, v);
        keep_reduced(name, p.text, v, "seed " + std::to_string(seed));
        if (!o.quiet && (n + 1) % 100 == 0) std::cerr << "lsdiff: " << (n + 1) << " programs\n";
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o.coverage) print_coverage(coverage);
    std::printf(
        "lsdiff: %d programs, %d agree (%d of them stopped by the same loop limit), %d mismatched or "
        "rejected, %d invalid, %.1f s\n",
        agree + failures + invalid, agree, tester.loop_stops(), failures, invalid, seconds);
    if (reduced > 0)
      std::printf(
          "lsdiff: %d mismatches reduced into %s: keep them as tests in tests/difftest/regressions/\n",
          reduced, o.reduce_dir.c_str());
    const auto& t = tester.times();
    std::printf(
        "lsdiff: time in compiling the targets %.1f s (spirv-val %.1f s), llvmpipe %.1f s, interpreter %.1f "
        "s\n",
        t.targets, t.spirv_val, t.llvmpipe, t.interpreter);
    return failures + invalid > 0 ? 1 : 0;
  } catch (const runtime::Error& e) {
    std::cerr << "lsdiff: error[" << e.code() << "]: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace lightshop::difftest

int main(int argc, char** argv) {
  return lightshop::difftest::lsdiff_main(argc, argv);
}
