// Parity beyond the paper's loop: LightShop programs of four other shapes against hand-written GLSL
// that does the same work, on the same data, geometry and texels (docs/performance.md, "Other
// program shapes"). The shapes (bench/shapes/NAME.lsl and NAME.toml, the hand-written shader
// NAME.frag beside them, or the refocus shader of bench/hand_written.h):
//
//   int-loop     integer loop bounds from a uniform, lens points computed from the indices
//   over         two light fields, each translated, composited with LiOver at every lens sample
//   warp-matrix  every lens ray turned by a per-pixel matrix (LiWarpRay)
//   ray-table    every lens ray looked up in the glass ball's ray table (LiWarpRayLookup)
//
//   shapes_bench DATA [--shapes a,b] [--samples 1,4,8,16] [--size WxH] [--pairs N] [--frames N]
//                [--check-samples S] [--min-psnr DB] [--dump DIR] [--variant FILE]
//                [--check-only]
//
// DATA holds the examples' data (refocus/data/cards.lsf, toy/data/{statue,flower,glass_ball}.lsf:
// `ctest -R prepare_examples` makes build/tests/runtime/examples; examples/make-data.sh makes
// them beside the examples); the scenes' light-field paths are relative to it. `--samples` takes
// the lens grid's side (1,4,8,16: 1, 16, 64 and 256 lens samples).
//
// First, in this process, each pair renders at one lens sample and at S (default 16) and the
// PSNR of LightShop's image against the hand-written one is printed; under --min-psnr (default
// 50 dB) the shape is reported as not the same image and the bench exits 1 after the rest (the
// smoke test runs only this: --check-only). `--dump DIR` writes the GLSL LightShop compiled for
// each shape as DIR/NAME.glsl; `--variant FILE` draws FILE (such a dump, edited) in its place, with
// the compiled program's interface, for experiments on one shape. Then, per shape, N (default 5) pairs of
// processes, one program each, the pair's order alternating, each drawing every lens count (a warm-up frame,
// then F frames, median): per lens count the median wall and CPU ms a frame of each program and
// the median of the pairs' ratios LightShop / hand-written, with the load average read before
// and after the shape. llvmpipe's threads are left at their default; CPU time is the process's
// (rasteriser threads included), which waiting for a core does not inflate.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hand_written.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

extern char** environ;

namespace rt = lightshop::runtime;
namespace lf = lightshop::lightfield;
namespace sc = lightshop::scene;
namespace compiler = lightshop::compiler;
namespace fs = std::filesystem;
using lightshop::bench::uniform;

namespace {

const char* const kShapes[] = {"int-loop", "over", "warp-matrix", "ray-table"};

fs::path shapes_dir() {
  return fs::path(LIGHTSHOP_SOURCE_DIR) / "bench" / "shapes";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double load_average() {
  double l = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = 0;
    std::fclose(f);
  }
  return l;
}

double psnr(const rt::Image& a, const rt::Image& b) {
  double sq = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    const double e = static_cast<double>(a.rgba[i]) - b.rgba[i];
    sq += e * e;
  }
  const double mse = sq / static_cast<double>(a.rgba.size());
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 999;
}

// One shape's two programs, each on its own renderer, on one context and one copy of the data.
struct Pair {
  std::unique_ptr<rt::Renderer> lightshop, hand;
};

// The scene of `shape`, its light-field paths resolved against `data`.
sc::Scene load_shape_scene(const std::string& shape, const fs::path& data,
                           lightshop::SourceManager& sources) {
  lightshop::DiagnosticList diagnostics;
  const fs::path file = shapes_dir() / (shape + ".toml");
  const lightshop::FileId id = sources.add(file.string(), read_text(file));
  std::optional<sc::Scene> scene = sc::parse_scene(sources, id, data / (shape + ".toml"), diagnostics);
  if (!scene) throw std::runtime_error(lightshop::render_human(diagnostics.all(), sources));
  return *scene;
}

// The hand-written shader's uniforms: the camera and the sampled light field's geometry of
// bench/hand_written.h, and what the shape adds.
compiler::ProgramInterface hand_interface(const std::string& shape, const sc::Scene& scene,
                                          const std::vector<lf::LightField>& fields, int width, int height) {
  const sc::CameraFrame f = sc::camera_frame(scene.cameras.at(0), double(width) / height);
  const lf::LightField& colour = fields.at(0);
  compiler::ProgramInterface bi = lightshop::bench::hand_written_interface(
      colour.geometry().two_plane, f, colour.cols(), colour.rows(), width, height);
  auto offset = [&](int id) {
    const sc::Mat4& m = scene.lightfields.at(id).transform;  // row-major: the translation is column 3
    return std::vector<double>{m[3], m[7], m[11]};
  };
  if (shape == "over") {
    bi.lightfields_used = {0, 1};
    bi.uniforms.push_back(uniform("backOffset", offset(0)));
    bi.uniforms.push_back(uniform("frontOffset", offset(1)));
  } else if (shape == "warp-matrix") {
    bi.uniforms.push_back(uniform("twist", {0.6}));
  } else if (shape == "ray-table") {
    const lf::TwoPlane& t = fields.at(1).geometry().two_plane;
    bi.lightfields_used = {0, 1};
    bi.uniforms.push_back(uniform("tableUvRect", {t.uv_min.x, t.uv_min.y, t.uv_max.x, t.uv_max.y}));
    bi.uniforms.push_back(uniform("tableStRect", {t.st_min.x, t.st_min.y, t.st_max.x, t.st_max.y}));
    bi.uniforms.push_back(uniform("tablePlaneZ", {t.uv_z, t.st_z}));
    bi.uniforms.push_back(uniform("tableGrid", {double(fields[1].cols()), double(fields[1].rows())}, true));
    bi.uniforms.push_back(uniform("tint", {1, 0.5, 0.5, 1}));
  }
  return bi;
}

// Makes the renderers `which` names ("lightshop", "hand" or both) for `shape`.
Pair make_pair(rt::Context& context, const std::string& shape, const fs::path& data, int width, int height,
               const std::string& which, const std::string& variant = "") {
  Pair pair;
  lightshop::SourceManager scene_sources;
  const sc::Scene scene = load_shape_scene(shape, data, scene_sources);
  std::vector<lf::LightField> fields;
  for (const sc::LightFieldRef& ref : scene.lightfields) fields.push_back(lf::load(ref.path));
  lightshop::DiagnosticList diagnostics;
  if (which != "hand") {
    pair.lightshop = std::make_unique<rt::Renderer>(context);
    pair.lightshop->set_scene(scene);
    for (size_t i = 0; i < fields.size(); ++i) pair.lightshop->set_lightfield(int(i), fields[i]);
    const fs::path program = shapes_dir() / (shape + ".lsl");
    if (!pair.lightshop->set_program_source(program.string(), read_text(program), diagnostics))
      throw std::runtime_error(lightshop::render_human(diagnostics.all(), pair.lightshop->sources()));
    // An edited copy of the GLSL the compiler wrote (--dump), drawn in its place (--variant).
    // LIGHTSHOP_BENCH_NO_STATUS=1 then leaves the loop status unattached and unread (for a
    // variant that does not write it), as in refocus_bench.
    if (!variant.empty()) {
      compiler::ProgramInterface li = pair.lightshop->interface();
      if (std::getenv("LIGHTSHOP_BENCH_NO_STATUS")) li.loops.clear();
      if (!pair.lightshop->set_program_glsl(read_text(variant), li, diagnostics))
        throw std::runtime_error(lightshop::render_human(diagnostics.all(), pair.lightshop->sources()));
    }
  }
  if (which != "lightshop") {
    pair.hand = std::make_unique<rt::Renderer>(context);
    // The same texels as LightShop's default (linear 8-bit in a GL_RGBA8 2D array): the pair then
    // draws the same image from the same texture, on the same fast path of the texture unit.
    pair.hand->set_texture_layout(rt::TextureLayout::Array);
    pair.hand->set_texel_format(rt::TexelFormat::Linear);
    pair.hand->set_scene(scene);
    for (size_t i = 0; i < fields.size(); ++i) pair.hand->set_lightfield(int(i), fields[i]);
    const std::string glsl = shape == "int-loop" ? std::string(lightshop::bench::kHandWrittenRefocus)
                                                 : read_text(shapes_dir() / (shape + ".frag"));
    if (!pair.hand->set_program_glsl(glsl, hand_interface(shape, scene, fields, width, height), diagnostics))
      throw std::runtime_error(lightshop::render_human(diagnostics.all(), pair.hand->sources()));
  }
  return pair;
}

void set_side(rt::Renderer& r, int side) {
  r.set_uniform("lensSide", {double(side)});
}

std::vector<int> parse_list(const std::string& v) {
  std::vector<int> out;
  std::stringstream s(v);
  for (std::string item; std::getline(s, item, ',');) out.push_back(std::max(1, std::atoi(item.c_str())));
  return out;
}

std::vector<std::string> parse_names(const std::string& v) {
  std::vector<std::string> out;
  std::stringstream s(v);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

struct Options {
  fs::path data;
  std::vector<std::string> shapes{std::begin(kShapes), std::end(kShapes)};
  std::vector<int> sides{1, 4, 8, 16};
  int width = 512, height = 512, pairs = 5, frames = 3, check_side = 4;
  double min_psnr = 50;
  std::string dump, variant;
  bool check_only = false;
};

// The child: one program of one shape, every lens count; one line per count, "side wall cpu".
int child(const Options& o, const std::string& shape, const std::string& which) {
  auto context = rt::create_context(rt::Backend::Egl);
  Pair pair = make_pair(*context, shape, o.data, o.width, o.height, which, o.variant);
  rt::Renderer& r = which == "hand" ? *pair.hand : *pair.lightshop;
  for (int side : o.sides) {
    set_side(r, side);
    r.draw(o.width, o.height);  // warm-up (and the first frame's compile)
    r.read_back();
    std::vector<double> wall, cpu;
    for (int i = 0; i < o.frames; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_ms();
      r.draw(o.width, o.height);
      r.read_back();  // the frame is finished when its pixels are back
      cpu.push_back(cpu_ms() - c0);
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("%d %.3f %.3f\n", side, median(wall), median(cpu));
  }
  return 0;
}

// Runs this program as a child; its lines by side (wall, cpu), empty on failure.
std::map<int, std::pair<double, double>> spawn_child(const std::string& self, const Options& o,
                                                     const std::string& shape, const std::string& which) {
  std::string sides;
  for (int s : o.sides) sides += (sides.empty() ? "" : ",") + std::to_string(s);
  const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
  const std::string frames = std::to_string(o.frames), data = o.data.string();
  std::vector<std::string> words = {self,  data,     "--child", shape,      which, "--samples",
                                    sides, "--size", size,      "--frames", frames};
  std::vector<char*> args;
  for (std::string& w : words) args.push_back(w.data());
  args.push_back(nullptr);
  int fds[2];
  if (pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  std::string out;
  if (rc == 0) {
    char buffer[512];
    for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, size_t(got));
  }
  close(fds[0]);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  std::map<int, std::pair<double, double>> lines;
  std::stringstream s(out);
  int side = 0;
  double wall = 0, cpu = 0;
  while (s >> side >> wall >> cpu) lines[side] = {wall, cpu};
  return lines;
}

// The in-process check that a pair draws the same image; returns the lower of the two PSNRs.
double check(rt::Context& context, const Options& o, const std::string& shape) {
  Pair pair = make_pair(context, shape, o.data, o.width, o.height, "both", o.variant);
  if (!o.dump.empty()) {
    std::ofstream(fs::path(o.dump) / (shape + ".glsl")) << pair.lightshop->glsl();
  }
  double worst = 999;
  std::printf("%-12s", shape.c_str());
  for (int side : {1, o.check_side}) {
    set_side(*pair.lightshop, side);
    set_side(*pair.hand, side);
    const rt::Image ls = pair.lightshop->render(o.width, o.height);
    const double p = psnr(ls, pair.hand->render(o.width, o.height));
    // Two empty images would agree too: the mean colour shows that there is something to compare.
    double mean = 0;
    for (size_t i = 0; i < ls.rgba.size(); ++i) mean += i % 4 == 3 ? 0 : ls.rgba[i];
    mean /= 0.75 * static_cast<double>(ls.rgba.size());
    std::printf("  %3d lens samples: %6.1f dB (mean %.3f)", side * side, p, mean);
    worst = std::min(worst, mean > 0.01 ? p : 0.0);
  }
  std::printf("%s\n", worst < o.min_psnr ? "  NOT THE SAME IMAGE" : "");
  std::fflush(stdout);
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cerr
        << "usage: shapes_bench DATA [--shapes int-loop,over,warp-matrix,ray-table] [--samples 1,4,8,16] "
           "[--size WxH] [--pairs N] [--frames N] [--check-samples S] [--min-psnr DB] [--dump DIR] "
           "[--check-only]\n";
    return 2;
  }
  Options o;
  o.data = argv[1];
  std::string child_shape, child_which;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--check-only") {
      o.check_only = true;
    } else if (a == "--child" && i + 2 < argc) {
      child_shape = argv[++i];
      child_which = argv[++i];
    } else if (!has_value) {
      std::cerr << "shapes_bench: " << a << " needs a value\n";
      return 2;
    } else {
      const std::string v = argv[++i];
      if (a == "--shapes") {
        o.shapes = parse_names(v);
      } else if (a == "--samples") {
        o.sides = parse_list(v);
      } else if (a == "--size") {
        if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 1 || o.height < 1) {
          std::cerr << "shapes_bench: --size takes WxH\n";
          return 2;
        }
      } else if (a == "--pairs") {
        o.pairs = std::max(1, std::atoi(v.c_str()));
      } else if (a == "--frames") {
        o.frames = std::max(1, std::atoi(v.c_str()));
      } else if (a == "--check-samples") {
        o.check_side = std::max(1, static_cast<int>(std::lround(std::sqrt(std::atof(v.c_str())))));
      } else if (a == "--min-psnr") {
        o.min_psnr = std::atof(v.c_str());
      } else if (a == "--dump") {
        o.dump = v;
      } else if (a == "--variant") {
        o.variant = v;
      } else {
        std::cerr << "shapes_bench: unknown option " << a << "\n";
        return 2;
      }
    }
  }
  for (const std::string& s : o.shapes)
    if (std::find(std::begin(kShapes), std::end(kShapes), s) == std::end(kShapes)) {
      std::cerr << "shapes_bench: unknown shape " << s << "\n";
      return 2;
    }
  try {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    if (!child_shape.empty()) return child(o, child_shape, child_which);

    bool same = true;
    {
      auto context = rt::create_context(rt::Backend::Egl);
      std::printf("renderer: %s\n", context->description().c_str());
      std::printf("%dx%d; PSNR of LightShop's image against the hand-written one (same texels):\n", o.width,
                  o.height);
      for (const std::string& shape : o.shapes) same = check(*context, o, shape) >= o.min_psnr && same;
    }
    if (o.check_only) return same ? 0 : 1;

    const std::string self = fs::read_symlink("/proc/self/exe").string();
    std::printf(
        "\n%d alternating process pairs a shape, %d frames a process after a warm-up; ms a frame "
        "(medians), ratios LightShop / hand-written (median of the pairs' ratios)\n",
        o.pairs, o.frames);
    std::printf("%-12s %5s %9s %9s %8s %9s %9s %8s   %s\n", "shape", "lens", "hand wall", "LS wall", "wall",
                "hand cpu", "LS cpu", "cpu", "load");
    for (const std::string& shape : o.shapes) {
      const double load0 = load_average();
      std::map<int, std::vector<double>> hw, lw, hc, lc, rw, rc;
      for (int p = 0; p < o.pairs; ++p) {
        const bool ls_first = p % 2 == 0;
        auto first = spawn_child(self, o, shape, ls_first ? "lightshop" : "hand");
        auto second = spawn_child(self, o, shape, ls_first ? "hand" : "lightshop");
        auto& ls = ls_first ? first : second;
        auto& hand = ls_first ? second : first;
        for (int side : o.sides) {
          if (!ls.count(side) || !hand.count(side)) continue;
          hw[side].push_back(hand[side].first);
          lw[side].push_back(ls[side].first);
          hc[side].push_back(hand[side].second);
          lc[side].push_back(ls[side].second);
          rw[side].push_back(ls[side].first / hand[side].first);
          rc[side].push_back(ls[side].second / hand[side].second);
        }
      }
      const double load1 = load_average();
      for (int side : o.sides) {
        if (rw[side].empty()) {
          std::printf("%-12s %5d   (no pair finished)\n", shape.c_str(), side * side);
          same = false;
          continue;
        }
        std::printf("%-12s %5d %9.1f %9.1f %8.3f %9.1f %9.1f %8.3f   %.1f-%.1f\n", shape.c_str(), side * side,
                    median(hw[side]), median(lw[side]), median(rw[side]), median(hc[side]), median(lc[side]),
                    median(rc[side]), std::min(load0, load1), std::max(load0, load1));
      }
      std::fflush(stdout);
    }
    return same ? 0 : 1;
  } catch (const rt::Error& e) {
    std::cerr << "shapes_bench: error[" << e.code() << "]: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "shapes_bench: error: " << e.what() << "\n";
    return 1;
  }
}
